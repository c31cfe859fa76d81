#!/usr/bin/env bash
# `ilpo bench train` against PyTorch from Python, run in the same invocation with the same thread
# settings, since absolute times on shared machines drift from run to run. Each reference runs
# twice, before and after `ilpo bench train`, and the ratio uses the mean of its two figures.
#  - BC's and BCO's updates and BCO's relabelling against scripts/bench/ref_classifiers.py (this
#    repository's PyTorch version of the same networks), whenever the bench includes the
#    `classifiers` group (the default);
#  - ILPO's step-1 gradient step against a PyTorch step-1 script given with --reference.
#
#   scripts/bench_compare.sh [--reference PATH/TO/ref_ilpo_step1.py] [--build DIR] [--two-threads]
#                            [--ref-steps N] [-- EXTRA ilpo bench train ARGUMENTS]
#
# --two-threads repeats the comparison with 2 threads for OpenMP, OpenBLAS and LibTorch;
# --ref-steps sets the step-1 reference's timed steps (default 3000).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
reference=""
build="$repo/build"
thread_counts=(1)
ref_steps=3000
extra=()

while [[ $# -gt 0 ]]; do
  case "$1" in
    --reference) reference="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --two-threads) thread_counts=(1 2); shift ;;
    --ref-steps) ref_steps="$2"; shift 2 ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "bench_compare: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

if [[ -n "$reference" && ! -f "$reference" ]]; then
  echo "bench_compare: reference script not found at $reference (pass --reference PATH/TO/ref_ilpo_step1.py)" >&2
  exit 2
fi
. "$(dirname "$0")/python_env.sh"
python=$ILPO_PYTHON  # Debian's by default, which has python3-torch
if ! "$python" -c 'import torch' 2>/dev/null; then
  echo "bench_compare: $python cannot import torch (Debian package python3-torch)" >&2
  exit 2
fi
ilpo="$build/ilpo"
if [[ ! -x "$ilpo" ]]; then
  echo "bench_compare: $ilpo not found; build it first (cmake --build $build --target ilpo)" >&2
  exit 2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

# ref_ilpo_step1.py prints "... us_per_step=1234.5".
reference_us() {  # dims latents
  [[ -n "$reference" ]] || { echo 0; return; }
  "$python" "$reference" "$1" "$2" "$ref_steps" 32 | sed -n 's/.*us_per_step=\([0-9.]*\).*/\1/p'
}
classifier_reference="$repo/scripts/bench/ref_classifiers.py"
classifier_references() {  # output file: "env name us" lines for the three environments' sizes
  for sizes in "CartPole-v1 4 2" "Acrobot-v1 6 3" "MountainCar-v0 2 3"; do
    set -- $sizes
    "$python" "$classifier_reference" "$2" "$3" 300 | sed -n "s/^name=\(.*\) us=\(.*\)$/$1 \1 \2/p"
  done > "$1"
}

for threads in "${thread_counts[@]}"; do
  export OMP_NUM_THREADS="$threads" OPENBLAS_NUM_THREADS="$threads"
  echo "== threads $threads (OMP_NUM_THREADS=$OMP_NUM_THREADS OPENBLAS_NUM_THREADS=$OPENBLAS_NUM_THREADS)"
  ref_cp_before=$(reference_us 4 2)
  ref_ac_before=$(reference_us 6 3)
  classifier_references "$work/classifiers_before_$threads.txt"
  ensemble=16
  [[ "$threads" == 1 ]] || ensemble=0  # the ensemble figure is defined single-threaded
  "$ilpo" bench train --threads "$threads" --ensemble "$ensemble" --json "$work/ours_$threads.json" \
    "${extra[@]}"
  ref_cp_after=$(reference_us 4 2)
  ref_ac_after=$(reference_us 6 3)
  classifier_references "$work/classifiers_after_$threads.txt"
  "$python" - "$work/ours_$threads.json" "$ref_cp_before" "$ref_cp_after" "$ref_ac_before" \
    "$ref_ac_after" "$work/classifiers_before_$threads.txt" \
    "$work/classifiers_after_$threads.txt" <<'PY'
import json, sys
records = json.load(open(sys.argv[1]))
def value(name, env):
    return next(r["value"] for r in records if r["name"] == name and r["env"] == env)
def has(name, env):
    return any(r["name"] == name and r["env"] == env for r in records)
def reference_table(path):
    table = {}
    for line in open(path):
        env, name, us = line.split()
        table[(env, name)] = float(us)
    return table
before, after = reference_table(sys.argv[6]), reference_table(sys.argv[7])
if has("bc_update", "CartPole-v1"):
    print()
    print(f"{'network':<19} {'env':<15} {'ours us':>10} {'reference us':>26} {'speed-up':>9} "
          f"{'bound us':>10} {'x bound':>8}")
    for (env, name), b in before.items():
        ours, ref = value(name, env), (b + after[(env, name)]) / 2
        bound = value(name + "_arithmetic_bound", env)
        print(f"{name:<19} {env:<15} {ours:10.1f} {ref:10.1f} ({b:.0f}/{after[(env, name)]:.0f})"
              f" {ref / ours:8.2f}x {bound:10.1f} {ours / bound:7.2f}x")
    print("(updates: us per batch-32 Adam step; bco_relabel: us to label 45,000 transitions; "
          "reference: scripts/bench/ref_classifiers.py)")
refs = {"CartPole-v1": (float(sys.argv[2]), float(sys.argv[3])),
        "Acrobot-v1": (float(sys.argv[4]), float(sys.argv[5]))}
if refs["CartPole-v1"][0] == 0 or not has("step1_gradient_step", "CartPole-v1"):
    sys.exit(0)  # no step-1 reference given, or no step-1 figures asked for
print()
print(f"{'env':<14} {'ours us':>9} {'reference us':>22} {'speed-up':>9} "
      f"{'bound us':>9} {'x bound':>8} {'paper bound':>12} {'x paper bound':>14}")
for env, (before, after) in refs.items():
    ours = value("step1_gradient_step", env)
    ref = (before + after) / 2
    bound = value("step1_arithmetic_bound", env)
    paper = value("step1_arithmetic_bound_paper_layout", env)
    print(f"{env:<14} {ours:9.1f} {ref:9.1f} ({before:.0f}/{after:.0f}) {ref / ours:8.2f}x "
          f"{bound:9.1f} {ours / bound:7.2f}x {paper:12.1f} {ours / paper:13.2f}x")
print("(bound: the step's matrix products at the measured 1024^3 sgemm rate; 'paper' counts the "
      "concatenated first decoder layer of ref_ilpo_step1.py)")
PY
  echo
done
