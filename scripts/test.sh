#!/usr/bin/env bash
# Builds ilpo and runs the whole test suite through CTest.
# Usage: scripts/test.sh [--slow] [--sanitize]
#   --slow      also run the tests tagged [.slow] (learning checks; several minutes)
#   --sanitize  build the tests with AddressSanitizer + UBSan in build-sanitize/ and run them
set -euo pipefail
cd "$(dirname "$0")/.."

slow=0
build_dir=build
cmake_args=(-G Ninja -DCMAKE_BUILD_TYPE=Release)
for arg in "$@"; do
  case "$arg" in
    --slow) slow=1 ;;
    --sanitize) build_dir=build-sanitize; cmake_args=(-G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DILPO_SANITIZE=ON) ;;
    *) echo "usage: scripts/test.sh [--slow] [--sanitize]" >&2; exit 2 ;;
  esac
done

scripts/setup.sh --check 2>/dev/null || scripts/setup.sh --no-build
cmake -S . -B "$build_dir" "${cmake_args[@]}" >/dev/null
cmake --build "$build_dir" -j "$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)"

export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1  # small networks: one thread per process is fastest
if [ "$build_dir" = build-sanitize ]; then
  # A damaged HDF5 file can make the library ask for terabytes; glibc's malloc returns NULL and
  # HDF5 reports an error, which is what the tests check, so ASan must return NULL too.
  export ASAN_OPTIONS=allocator_may_return_null=1
  export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizers/lsan.supp
  export UBSAN_OPTIONS=print_stacktrace=1
fi
ctest --test-dir "$build_dir" --output-on-failure -j "$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)"
if [ "$slow" = 1 ]; then
  for suite in "$build_dir"/tests/test_*; do
    [ -x "$suite" ] && "$suite" "[.slow]"
  done
fi
