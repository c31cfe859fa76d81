#!/usr/bin/env bash
# `ilpo bench train` against PyTorch from Python, run in the same invocation with the same thread
# settings, since absolute times on shared machines drift from run to run. Each reference runs
# twice, before and after `ilpo bench train`, and the ratio uses the mean of its two figures.
#  - BC's and BCO's updates and BCO's relabelling against scripts/bench/ref_classifiers.py (this
#    repository's PyTorch version of the same networks), whenever the bench includes the
#    `classifiers` group (the default);
#  - ILPO's step-1 gradient step against a PyTorch step-1 script given with --reference;
#  - the image step-1 step (64x64 and 128x128) against scripts/bench/ref_conv_step1.py whenever
#    the bench includes the `conv` group (`-- --only conv`; not in the default run, which would
#    take several minutes more). That reference runs twice more, with glibc's allocator set as
#    `ilpo` sets its own (common::keep_freed_memory_mapped), so that both the speed a PyTorch
#    user gets and the same networks under the same allocation policy are shown.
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
    -h|--help) sed -n '2,19p' "$0"; exit 0 ;;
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

conv_reference="$repo/scripts/bench/ref_conv_step1.py"
wants_conv=0
for ((i = 0; i < ${#extra[@]}; i++)); do
  [[ "${extra[$i]}" == --only && "${extra[$((i + 1))]:-}" == *conv* ]] && wants_conv=1
done
conv_references() {  # output file: "size policy us" lines
  [[ $wants_conv == 1 ]] || { : > "$1"; return; }
  for size in 64 128; do
    us=$("$python" "$conv_reference" "$size" 7 | sed -n 's/.* us=\([0-9.]*\)$/\1/p')
    echo "${size}x$size default $us"
    us=$(MALLOC_MMAP_MAX_=0 MALLOC_TRIM_THRESHOLD_=1073741824 MALLOC_TOP_PAD_=67108864 \
      "$python" "$conv_reference" "$size" 7 | sed -n 's/.* us=\([0-9.]*\)$/\1/p')
    echo "${size}x$size kept $us"
  done > "$1"
}

for threads in "${thread_counts[@]}"; do
  export OMP_NUM_THREADS="$threads" OPENBLAS_NUM_THREADS="$threads"
  echo "== threads $threads (OMP_NUM_THREADS=$OMP_NUM_THREADS OPENBLAS_NUM_THREADS=$OPENBLAS_NUM_THREADS)"
  ref_cp_before=$(reference_us 4 2)
  ref_ac_before=$(reference_us 6 3)
  classifier_references "$work/classifiers_before_$threads.txt"
  conv_references "$work/conv_before_$threads.txt"
  ensemble=16
  [[ "$threads" == 1 ]] || ensemble=0  # the ensemble figure is defined single-threaded
  "$ilpo" bench train --threads "$threads" --ensemble "$ensemble" --json "$work/ours_$threads.json" \
    "${extra[@]}"
  ref_cp_after=$(reference_us 4 2)
  ref_ac_after=$(reference_us 6 3)
  classifier_references "$work/classifiers_after_$threads.txt"
  conv_references "$work/conv_after_$threads.txt"
  "$python" - "$work/ours_$threads.json" "$ref_cp_before" "$ref_cp_after" "$ref_ac_before" \
    "$ref_ac_after" "$work/classifiers_before_$threads.txt" \
    "$work/classifiers_after_$threads.txt" "$work/conv_before_$threads.txt" \
    "$work/conv_after_$threads.txt" <<'PY'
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
def conv_table(path):
    return {(size, policy): float(us) for size, policy, us in (l.split() for l in open(path))}
conv_before, conv_after = conv_table(sys.argv[8]), conv_table(sys.argv[9])
if conv_before and has("step1_gradient_step_conv", "64x64"):
    print()
    print(f"{'conv step 1':<12} {'ours us':>11} {'bound us':>11} {'x bound':>8} "
          f"{'PyTorch us':>26} {'speed-up':>9} {'PyTorch, kept us':>28} {'speed-up':>9}")
    for size in ("64x64", "128x128"):
        if not has("step1_gradient_step_conv", size):
            continue
        ours = value("step1_gradient_step_conv", size)
        bound = value("step1_conv_arithmetic_bound", size)
        row = f"{size:<12} {ours:11.0f} {bound:11.0f} {ours / bound:7.2f}x"
        for policy in ("default", "kept"):
            b, a = conv_before[(size, policy)], conv_after[(size, policy)]
            ref = (b + a) / 2
            row += f" {ref:11.0f} ({b:.0f}/{a:.0f}) {ref / ours:8.2f}x"
        print(row)
    print("(batch 100, |Z| 7, G back-propagated over the winners only; bound: the step's "
          "(de)convolution FLOPs at the 1024^3 sgemm rate; PyTorch: "
          "scripts/bench/ref_conv_step1.py, 'kept' with glibc's allocator set as ilpo sets it)")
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
