#!/usr/bin/env bash
# The CoinRun tables of issue 29 on the original 2018 game's rules
# (configs/paper/coinrun_original_cpu.yaml), with each step-1 model trained once and reused by
# every ILPO row and both evaluation protocols.
#
#   scripts/coinrun_original_tables.sh run OUT [--models N] [--streams 1|2] [--jobs J]
#                                      [--ilpo BINARY] [--set KEY=VALUE ...]
#   scripts/coinrun_original_tables.sh table OUT
#
# run: (1) step 1 only, seeds 0..N-1 on both levels (configs/paper/coinrun_original_step1_cpu.yaml,
# OUT/step1); (2) for each level L (2: easy, 2973: hard), model K and step-2 stream S (S = K, and
# with --streams 2 also the held-out S = K + N), the rows sweep of
# configs/paper/coinrun_original_cpu.yaml with --set seeds=[S] and ilpo.step1_checkpoint set to
# model K, once under the paper's evaluation (OUT/paper/L/sS) and once under greedy evaluation
# (schedule.eval_epsilon=0, schedule.eval_max_steps=0: OUT/greedy/L/sS). BCO, the planner and
# random actions run with the same seeds S. Every sweep resumes: run the same command again after
# an interruption. The --set overrides go to every run (e.g. a tiny pipeline check:
# --set demos.generate.steps=600 --set ilpo.epochs=1 --set schedule.interactions=20).
# table: prints scripts/coinrun_original_table.py OUT (mean ± std of the final return per level,
# protocol and row).
# Defaults: --models 10 --streams 1 --jobs 2 --ilpo build/ilpo.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
[ $# -ge 2 ] || usage
mode=$1 out=$2
shift 2
case $mode in
  table) [ $# -eq 0 ] || usage; exec python3 scripts/coinrun_original_table.py "$out" ;;
  run) ;;
  *) usage ;;
esac
models=10 streams=1 jobs=2 ilpo=build/ilpo
sets=()
while [ $# -gt 0 ]; do
  case $1 in
    --models) models=$2; shift 2 ;;
    --streams) streams=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --ilpo) ilpo=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    *) usage ;;
  esac
done
[[ $models =~ ^[1-9][0-9]*$ ]] || { echo "--models: expected a count >= 1" >&2; exit 2; }
[[ $streams =~ ^[12]$ ]] || { echo "--streams: expected 1 or 2" >&2; exit 2; }
levels=(2 2973)
mkdir -p "$out"
out=$(cd "$out" && pwd)

echo "== step 1: $models models per level"
# The user's overrides first, then interactions 0: the step-1 models only.
"$ilpo" sweep configs/paper/coinrun_original_step1_cpu.yaml --set "seeds=$models" ${sets[@]+"${sets[@]}"} \
  --set schedule.interactions=0 --jobs "$jobs" --out "$out/step1"

for level in "${levels[@]}"; do
  for ((k = 0; k < models; k++)); do
    model="$out/step1/runs/CoinRun__ilpo__start_level-${level}__s$k/seed_$k/ilpo_step1.pt"
    [ -f "$model" ] || { echo "$model: missing after step 1" >&2; exit 1; }
    for ((stream = 0; stream < streams; stream++)); do
      s=$((k + stream * models))
      for protocol in paper greedy; do
        extra=()
        [ "$protocol" = greedy ] && extra=(--set schedule.eval_epsilon=0 --set schedule.eval_max_steps=0)
        echo "== level $level, model $k, step-2 seed $s, $protocol evaluation"
        "$ilpo" sweep configs/paper/coinrun_original_cpu.yaml ${sets[@]+"${sets[@]}"} \
          --set "seeds=[$s]" --set "env.params.start_level=$level" \
          --set "ilpo.step1_checkpoint=$model" ${extra[@]+"${extra[@]}"} \
          --jobs "$jobs" --out "$out/$protocol/$level/s$s"
      done
    done
  done
done
python3 scripts/coinrun_original_table.py "$out"
