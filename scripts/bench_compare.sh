#!/usr/bin/env bash
# Our step-1 gradient step against the PyTorch-from-Python reference (ref_ilpo_step1.py), run in
# the same invocation with the same thread settings, since absolute times on shared machines
# drift from run to run. The reference runs twice, before and after `ilpo bench train`, and the
# ratio uses the mean of its two figures.
#
#   scripts/bench_compare.sh --reference PATH/TO/ref_ilpo_step1.py [--build DIR] [--two-threads]
#                            [--ref-steps N] [-- EXTRA ilpo bench train ARGUMENTS]
#
# The reference is a PyTorch ILPO step-1 script that this repository does not ship: pass its
# path. --two-threads repeats the comparison with 2 threads for OpenMP, OpenBLAS and LibTorch;
# --ref-steps sets the reference's timed steps (default 3000).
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
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "bench_compare: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done

if [[ -z "$reference" ]]; then
  echo "bench_compare: --reference PATH/TO/ref_ilpo_step1.py is required (the PyTorch reference step is not part of this repository)" >&2
  exit 2
fi
if [[ ! -f "$reference" ]]; then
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
  "$python" "$reference" "$1" "$2" "$ref_steps" 32 | sed -n 's/.*us_per_step=\([0-9.]*\).*/\1/p'
}

for threads in "${thread_counts[@]}"; do
  export OMP_NUM_THREADS="$threads" OPENBLAS_NUM_THREADS="$threads"
  echo "== threads $threads (OMP_NUM_THREADS=$OMP_NUM_THREADS OPENBLAS_NUM_THREADS=$OPENBLAS_NUM_THREADS)"
  ref_cp_before=$(reference_us 4 2)
  ref_ac_before=$(reference_us 6 3)
  ensemble=16
  [[ "$threads" == 1 ]] || ensemble=0  # the ensemble figure is defined single-threaded
  "$ilpo" bench train --threads "$threads" --ensemble "$ensemble" --json "$work/ours_$threads.json" \
    "${extra[@]}"
  ref_cp_after=$(reference_us 4 2)
  ref_ac_after=$(reference_us 6 3)
  "$python" - "$work/ours_$threads.json" "$ref_cp_before" "$ref_cp_after" "$ref_ac_before" \
    "$ref_ac_after" <<'PY'
import json, sys
records = json.load(open(sys.argv[1]))
def value(name, env):
    return next(r["value"] for r in records if r["name"] == name and r["env"] == env)
refs = {"CartPole-v1": (float(sys.argv[2]), float(sys.argv[3])),
        "Acrobot-v1": (float(sys.argv[4]), float(sys.argv[5]))}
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
