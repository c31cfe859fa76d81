#!/usr/bin/env bash
# The time of a whole figure as a benchmark: a fixed slice of Figure 3's sweep (seeds 0-1 of
# every case and method: 30 runs) with --jobs 2, its wall time, where that time went by phase,
# and the slice's arithmetic bound (the matrix products of its training at the sgemm rate
# measured in the same invocation), so that a regression shows in one command.
#
#   scripts/bench_figure.sh [--build DIR] [--seeds N] [--jobs N] [--keep DIR]
#
# --seeds sets the slice (default 2); --keep writes the sweep there and keeps it (default: a
# temporary directory, removed afterwards).
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$repo/build"
seeds=2
jobs=2
keep=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --seeds) seeds="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "bench_figure: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
ilpo="$build/ilpo"
[[ -x "$ilpo" ]] || { echo "bench_figure: $ilpo not found; build it first" >&2; exit 2; }
. "$repo/scripts/python_env.sh"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
out="${keep:-$work/sweep}"
[[ -z "$keep" || ! -e "$keep" ]] || { echo "bench_figure: --keep $keep already exists" >&2; exit 2; }
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 MKL_NUM_THREADS=1

cd "$repo"  # the figure's demonstrations cache (demos/) is the repository's, as for the figure
# Demonstrations first, untimed: they are generated once per machine, not once per figure.
"$ilpo" sweep configs/paper/classic_control.yaml --set seeds="$seeds" --prepare-only \
  --out "$work/prepare" >/dev/null
start=$(date +%s.%N)
"$ilpo" sweep configs/paper/classic_control.yaml --set seeds="$seeds" --jobs "$jobs" \
  --out "$out" > "$work/sweep.log"
end=$(date +%s.%N)
wall=$("$ILPO_PYTHON" -c "print(round($end - $start, 1))")
"$ilpo" bench train --only step1,classifiers --reps 3 --json "$work/bench.json" >/dev/null
echo "== Figure 3 slice: seeds 0-$((seeds - 1)), $(ls "$out/runs" | wc -l) runs, --jobs $jobs: ${wall} s"
echo
"$ILPO_PYTHON" "$repo/scripts/profile_runs.py" "$out"
echo
"$ILPO_PYTHON" "$repo/scripts/bench/figure_bound.py" "$out" "$work/bench.json" "$wall" "$jobs"
