#!/usr/bin/env bash
# Installs everything ilpo needs on a fresh Debian 12 machine and builds it in Release.
# Idempotent: packages already present are skipped by apt, the build is incremental.
# Usage: scripts/setup.sh [--no-build | --check]
#   --check     only report whether every package is installed (exit 1 if not)
#   --no-build  install packages but do not build
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
  build-essential cmake ninja-build pkg-config git clang-format
  libtorch-dev                  # LibTorch 1.13 C++ frontend (CPU)
  libopenblas0 libopenblas-dev  # without it libtorch uses the reference BLAS: 4-5x slower
  libopencv-dev libyaml-cpp-dev libspdlog-dev libfmt-dev libhdf5-dev libcli11-dev
  nlohmann-json3-dev catch2 zlib1g-dev
  python3 python3-numpy python3-h5py python3-matplotlib  # interop tests and plots
  python3-torch python3-yaml    # the PyTorch references and figure bound of scripts/bench_*.sh
  python3-dev pybind11-dev python3-pybind11  # the Python module `ilpo` (python/)
  slurm-wlm munge               # a local single-node Slurm for `ilpo sweep --slurm` (tests)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${1:-}" = "--check" ]; then
  [ ${#missing[@]} -eq 0 ] && exit 0
  echo "setup: missing packages: ${missing[*]}" >&2
  exit 1
fi
if [ ${#missing[@]} -gt 0 ]; then
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  echo "setup: installing ${missing[*]}"
  $sudo_cmd apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# libtorch links libblas.so.3; make sure the alternative points at OpenBLAS.
if command -v update-alternatives >/dev/null; then
  blas=$(update-alternatives --list libblas.so.3-x86_64-linux-gnu 2>/dev/null | grep -m1 openblas || true)
  if [ -n "$blas" ]; then
    ${sudo_cmd:-} update-alternatives --set libblas.so.3-x86_64-linux-gnu "$blas" >/dev/null
  fi
fi

if [ "${1:-}" != "--no-build" ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
  cmake --build build -j "$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)"
fi
