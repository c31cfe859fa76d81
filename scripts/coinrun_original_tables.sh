#!/usr/bin/env bash
# The CoinRun tables of issue 29 on the original 2018 game's rules
# (configs/paper/coinrun_original_cpu.yaml), with each step-1 model trained once and reused by
# every ILPO row and both evaluation protocols.
#
#   scripts/coinrun_original_tables.sh run OUT [--models N] [--first K] [--until M]
#                                      [--streams 1|2|held-out] [--step1-from DIR]
#                                      [--rows-config FILE] [--jobs J] [--ilpo BINARY]
#                                      [--set KEY=VALUE ...]
#   scripts/coinrun_original_tables.sh oracle OUT [--ilpo BINARY]
#   scripts/coinrun_original_tables.sh table OUT [OUT ...] [--plot FIG.png]
#   scripts/coinrun_original_tables.sh keep OUT DEST
#
# run: for each model K = first..N-1: (1) its step 1 on both levels, seed K
# (configs/paper/coinrun_original_step1_cpu.yaml, OUT/step1/mK); (2) for each level L (2: easy,
# 2973: hard) and step-2 stream S (S = K, and with --streams 2 also the held-out S = K + N), the
# rows sweep of configs/paper/coinrun_original_cpu.yaml with --set seeds=[S] and
# ilpo.step1_checkpoint set to model K (OUT/rows/L/sS); between the two, step 1's ceiling on
# both levels (oracle, below). Each of its runs evaluates under both
# protocols: the paper's (return_mean) and greedy (schedule.greedy_eval_episodes:
# greedy_return_mean). BCO, the planner and random actions run with the same seeds S. Both
# levels of model K come before model K + 1, so a stopped run leaves whole models; --first K
# goes on from model K in a new OUT once `keep` has saved the earlier ones, and --until M stops
# before model M (default N), so that two machines or processes can share a table. Every sweep
# resumes: run the same command again after an interruption. The --set overrides go to every run
# (e.g. a tiny pipeline check: --set demos.generate.steps=600 --set ilpo.epochs=1
# --set schedule.interactions=20). --streams held-out runs only the held-out S = K + N;
# --step1-from DIR takes the step-1 models from an earlier run's OUT (DIR/step1/mK) instead of
# training them, and plays no oracle; --rows-config FILE replaces the rows sweep's config (default
# configs/paper/coinrun_original_cpu.yaml; configs/paper/coinrun_original_heldout_cpu.yaml is
# the paper's step 2 alone). Together: a second step-2 stream for one row from the same models.
# oracle: scripts/coinrun_original_oracle.py OUT: for every step-1 model below OUT without one,
# `ilpo labels --oracle` with both rules on its level, at most 200 steps, into OUT/oracle/L/mK.txt
# (what step 2 would reach if it knew every action's outcome).
# table: prints scripts/coinrun_original_table.py OUT... (mean ± std of the final return per
# level, protocol and row, over every finished sweep below the OUTs, and the oracles; --plot also
# draws the figure).
# keep: copies each finished rows sweep's merged curves.csv from OUT to DEST/rows/L/sS, each
# step-1 sweep's to DEST/step1/mK, and the oracle files to DEST/oracle/L (the repository keeps
# its measured ones in docs/results/coinrun_original), refusing to overwrite a different one.
# Defaults: --models 10 --first 0 --streams 1 --jobs 2 --ilpo build/ilpo, step 1 trained in OUT.
set -euo pipefail
cd "$(dirname "$0")/.."
usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1 { sub(/^# ?/, ""); print }' "$0" >&2; exit 2; }
[ $# -ge 2 ] || usage
mode=$1
. scripts/python_env.sh  # ILPO_PYTHON: an interpreter with matplotlib and yaml
case $mode in
  table) shift; exec "$ILPO_PYTHON" scripts/coinrun_original_table.py "$@" ;;
  keep) [ $# -eq 3 ] || usage; exec "$ILPO_PYTHON" scripts/coinrun_original_table.py --keep "$2" "$3" ;;
  run | oracle) out=$2; shift 2 ;;
  *) usage ;;
esac
models=10 first=0 until="" streams=1 jobs=2 ilpo=build/ilpo step1_from=""
rows_config=configs/paper/coinrun_original_cpu.yaml
sets=()
while [ $# -gt 0 ]; do
  case $1 in
    --models) models=$2; shift 2 ;;
    --first) first=$2; shift 2 ;;
    --until) until=$2; shift 2 ;;
    --streams) streams=$2; shift 2 ;;
    --step1-from) step1_from=$2; shift 2 ;;
    --rows-config) rows_config=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --ilpo) ilpo=$2; shift 2 ;;
    --set) sets+=(--set "$2"); shift 2 ;;
    *) usage ;;
  esac
done
if [ "$mode" = oracle ]; then
  exec "$ILPO_PYTHON" scripts/coinrun_original_oracle.py "$out" --ilpo "$ilpo"
fi
[[ $models =~ ^[1-9][0-9]*$ ]] || { echo "--models: expected a count >= 1" >&2; exit 2; }
[[ $first =~ ^[0-9]+$ ]] && [ "$first" -lt "$models" ] ||
  { echo "--first: expected a model index below --models" >&2; exit 2; }
until=${until:-$models}
[[ $until =~ ^[0-9]+$ ]] && [ "$until" -gt "$first" ] && [ "$until" -le "$models" ] ||
  { echo "--until: expected a model index above --first, at most --models" >&2; exit 2; }
case $streams in  # the step-2 streams S = K + stream * N to run
  1) stream_first=0 stream_last=0 ;;
  2) stream_first=0 stream_last=1 ;;
  held-out) stream_first=1 stream_last=1 ;;
  *) echo "--streams: expected 1, 2 or held-out" >&2; exit 2 ;;
esac
[ -f "$rows_config" ] || { echo "--rows-config $rows_config: no such file" >&2; exit 2; }
if [ -n "$step1_from" ]; then
  [ -d "$step1_from/step1" ] ||
    { echo "--step1-from $step1_from: expected an earlier run's OUT (no step1/ in it)" >&2; exit 2; }
  step1_from=$(cd "$step1_from" && pwd)
fi
levels=(2 2973)
mkdir -p "$out"
out=$(cd "$out" && pwd)
step1_out=${step1_from:-$out}

model_of() {  # model_of K LEVEL: model K's step-1 checkpoint for LEVEL
  echo "$step1_out/step1/m$1/runs/CoinRun__ilpo__start_level-$2__s$1/seed_$1/ilpo_step1.pt"
}

for ((k = first; k < until; k++)); do
  if [ -z "$step1_from" ]; then
    echo "== step 1: model $k on both levels"
    # The user's overrides first, then interactions 0: the step-1 models only.
    "$ilpo" sweep configs/paper/coinrun_original_step1_cpu.yaml --set "seeds=[$k]" \
      ${sets[@]+"${sets[@]}"} --set schedule.interactions=0 --jobs "$jobs" --out "$out/step1/m$k"
  fi
  for level in "${levels[@]}"; do
    [ -f "$(model_of "$k" "$level")" ] ||
      { echo "$(model_of "$k" "$level"): no step-1 model there" >&2; exit 1; }
  done
  if [ -z "$step1_from" ]; then
    echo "== step 1's ceiling: model $k on both levels"
    "$ILPO_PYTHON" scripts/coinrun_original_oracle.py "$out" --ilpo "$ilpo"
  fi
  for level in "${levels[@]}"; do
    model=$(model_of "$k" "$level")
    for ((stream = stream_first; stream <= stream_last; stream++)); do
      s=$((k + stream * models))
      echo "== level $level, model $k, step-2 seed $s, both evaluation protocols"
      "$ilpo" sweep "$rows_config" ${sets[@]+"${sets[@]}"} \
        --set "seeds=[$s]" --set "env.params.start_level=$level" \
        --set "ilpo.step1_checkpoint=$model" --jobs "$jobs" --out "$out/rows/$level/s$s"
    done
  done
done
"$ILPO_PYTHON" scripts/coinrun_original_table.py "$out"
