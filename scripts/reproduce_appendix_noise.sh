#!/usr/bin/env bash
# The appendix's deterministic vs noisy demonstrations (configs/paper/deterministic_demos.yaml).
# Usage: scripts/reproduce_appendix_noise.sh [--quick] ...
exec "$(dirname "$0")/reproduce_figure.sh" deterministic_demos "$@"
