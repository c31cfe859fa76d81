#!/usr/bin/env bash
# One command from a fresh Debian 12 machine to a learning curve: installs every dependency,
# builds ilpo in Release, and runs ILPO on CartPole-v1 with the built-in defaults of
# configs/cartpole_ilpo.yaml (demonstrations are generated on the first run and cached in demos/).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
build/ilpo run configs/cartpole_ilpo.yaml "$@"
