#!/usr/bin/env bash
# Runs one of the paper's sweeps (configs/paper/NAME.yaml) and draws its figure, in one command.
# Usage: scripts/reproduce_figure.sh NAME [--quick] [--jobs N] [--out DIR] [-- extra sweep args]
#   NAME     classic_control (Figure 3), latent_actions (Figure 4), deterministic_demos
#            (appendix), coinrun (Figure 5)
#   --quick  5 seeds instead of the paper's 50 (`--set seeds=5`)
#   --jobs   parallel runs (default: the number of cores)
#   --out    results directory (default runs/paper/NAME)
# Resumable: re-running the same command skips finished runs. Writes DIR/curves.csv,
# DIR/NAME.png (returns), DIR/NAME_score.png (normalised scores) and DIR/table.md.
set -euo pipefail
cd "$(dirname "$0")/.."

[ $# -ge 1 ] || { sed -n '3,11p' "$0" >&2; exit 2; }
name=$1; shift
config=configs/paper/$name.yaml
[ -f "$config" ] || { echo "reproduce_figure.sh: $config does not exist" >&2; exit 2; }
# GNU nproc honours OMP_NUM_THREADS, which users of these scripts often export as 1.
jobs=$(env -u OMP_NUM_THREADS -u OMP_THREAD_LIMIT nproc)
out=
quick=0
sweep_args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --quick) quick=1; sweep_args+=(--set seeds=5) ;;
    --jobs) jobs=$2; shift ;;
    --out) out=$2; shift ;;
    --) shift; sweep_args+=("$@"); break ;;
    *) echo "reproduce_figure.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$out" ] || { [ "$quick" = 1 ] && out=runs/paper/${name}_quick || out=runs/paper/$name; }

scripts/setup.sh --check 2>/dev/null || scripts/setup.sh
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
. scripts/python_env.sh
start=$(date +%s)
build/ilpo sweep "$config" --jobs "$jobs" --out "$out" "${sweep_args[@]}"
"$ILPO_PYTHON" scripts/plot_curves.py "$out/curves.csv" --out "$out/$name.png" --title "$name"
"$ILPO_PYTHON" scripts/plot_curves.py "$out/curves.csv" --out "$out/${name}_score.png" \
  --title "$name (score)" --score || true  # sweeps without random/expert rows have no score
"$ILPO_PYTHON" scripts/results_table.py "$out/curves.csv" > "$out/table.md"
cat "$out/table.md"
echo "reproduce_figure.sh: $name done in $(( $(date +%s) - start )) s; results in $out"
