#!/usr/bin/env bash
# Proves that ilpo can be extended without editing its sources: installs the current build into a
# temporary prefix, builds examples/custom_method against it with find_package(ilpo), and runs
# the resulting my_ilpo (its environment, expert and method registered out of tree) through
# `envs list`, `methods list`, `run` and `sweep`.
#
# Usage (tests/CMakeLists.txt): custom_method_test.sh CMAKE BUILD_DIR SOURCE_DIR GENERATOR
#                                                     CXX_COMPILER C_COMPILER [EXTRA_FLAGS]
# EXTRA_FLAGS go to the example's compile and link lines (the sanitizers of a sanitized build).
# $ILPO_KEEP_TEST_DIR=1 keeps the temporary folder for inspection.
set -euo pipefail
export OMP_NUM_THREADS=1  # a tiny run: one thread is fastest

cmake=$1 build=$2 src=$3 generator=$4 cxx=$5 cc=$6 extra_flags=${7:-}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/ilpo-custom-method.XXXXXX")
if [ "${ILPO_KEEP_TEST_DIR:-0}" = 1 ]; then
  echo "keeping $tmp"
else
  trap 'rm -rf "$tmp"' EXIT
fi
prefix=$tmp/prefix
start=$SECONDS

fail() {
  echo "FAILED: $*" >&2
  exit 1
}
# Runs a command with its output in $tmp/$1.log, printed only when it fails.
logged() {
  local name=$1
  shift
  "$@" >"$tmp/$name.log" 2>&1 || { cat "$tmp/$name.log" >&2; fail "$name: $*"; }
}

logged install "$cmake" --install "$build" --prefix "$prefix"
echo "installed: $(du -sh "$prefix" | cut -f1) in $prefix ($((SECONDS - start)) s)"
[ -f "$prefix/lib/cmake/ilpo/ilpoConfig.cmake" ] || fail "no ilpoConfig.cmake installed"
[ -f "$prefix/include/ilpo/ilpo/methods/method_registry.h" ] || fail "headers not installed"
# No build settings of ilpo's own (precompiled header, unity batches, source paths) may leak.
! grep -qE "PRECOMPILE|UNITY|$src|$build" "$prefix"/lib/cmake/ilpo/ilpoTargets*.cmake ||
  fail "the exported targets name build-tree settings or paths"

# The Python package, where the build has it: importable from the prefix alone.
if [ -d "$build/python/ilpo" ]; then
  site=$prefix/lib/python3/dist-packages
  ls "$site"/ilpo/_ilpo*.so >/dev/null 2>&1 || fail "the Python package is not installed in $site"
  (cd "$tmp" && PYTHONPATH=$site logged python "${ILPO_PYTHON:-/usr/bin/python3}" -c \
    'import ilpo; env = ilpo.make("CartPole-v1"); env.reset(seed=0); env.step(0)')
  echo "the installed Python package imports from $site"
fi

t=$SECONDS
logged configure "$cmake" -S "$src/examples/custom_method" -B "$tmp/example" -G "$generator" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_C_COMPILER="$cc" \
  -DCMAKE_CXX_FLAGS="$extra_flags" -DCMAKE_EXE_LINKER_FLAGS="$extra_flags"
grep -q "^ilpo_DIR:PATH=$prefix/lib/cmake/ilpo$" "$tmp/example/CMakeCache.txt" ||
  fail "find_package(ilpo) did not find the temporary prefix: $(grep ^ilpo_DIR "$tmp/example/CMakeCache.txt")"
logged build "$cmake" --build "$tmp/example" -j 2
echo "example configured and built in $((SECONDS - t)) s"
# Its headers come from the prefix, not from the source tree.
! grep -qE "(-I|-isystem )$src/(envs|ilpo|experiments)?( |/? |$)" "$tmp/example/build.ninja" \
  2>/dev/null || fail "the example compiled against the source tree's headers"

my_ilpo=$tmp/example/my_ilpo
[ -x "$my_ilpo" ] || fail "no my_ilpo built"

"$my_ilpo" envs list >"$tmp/envs.txt" || fail "my_ilpo envs list"
grep -q "LineWalk-v0" "$tmp/envs.txt" || { cat "$tmp/envs.txt"; fail "envs list lacks LineWalk-v0"; }
grep -q "CartPole-v1" "$tmp/envs.txt" || { cat "$tmp/envs.txt"; fail "envs list lacks the built-ins"; }
"$my_ilpo" methods list >"$tmp/methods.txt" || fail "my_ilpo methods list"
grep -q "lookahead" "$tmp/methods.txt" || { cat "$tmp/methods.txt"; fail "methods list lacks lookahead"; }
grep -q "ilpo" "$tmp/methods.txt" || { cat "$tmp/methods.txt"; fail "methods list lacks the built-ins"; }

# Run from the temporary folder: generated demonstrations are cached under ./demos.
t=$SECONDS
(cd "$tmp" && logged run "$my_ilpo" run "$src/examples/custom_method/line_walk.yaml" \
  --out "$tmp/out")
echo "my_ilpo run took $((SECONDS - t)) s"
curves=$tmp/out/curves.csv
[ -f "$curves" ] || fail "no $curves"
# Two seeds, evaluated at interactions 0, 50 and 100; the lookahead walks straight to the goal
# (about 15 steps from an average start, return about -15; random actions score about -49,
# mostly the 50-step limit), so every evaluation's mean return must beat -20, the solved mark.
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         $col["env"] == "LineWalk-v0" && $col["method"] == "lookahead" {
           ++rows; if ($col["return_mean"] <= -20) bad = bad " " $col["return_mean"] }
         END { if (rows != 6) { print "expected 6 lookahead rows, found " rows; exit 1 }
               if (bad != "") { print "mean returns at or below -20:" bad; exit 1 } }' \
  "$curves" || { cat "$curves"; fail "curves.csv"; }
echo "curves.csv: $(($(wc -l <"$curves") - 1)) rows of LineWalk-v0 / lookahead"

# The built-in methods run on the out-of-tree environment too: ILPO and BCO from the same
# state-only demonstrations, each to a finished curve (no score asked of them here).
for method in ilpo bco; do
  t=$SECONDS
  (cd "$tmp" && logged "$method" "$my_ilpo" run "$src/examples/custom_method/line_walk.yaml" \
    --set method=$method --set seeds=1 --set ilpo.epochs=3 --set bco.inverse_updates=100 \
    --set bco.policy_updates=100 --out "$tmp/$method")
  echo "my_ilpo run --set method=$method took $((SECONDS - t)) s"
  grep -q '"status": "finished"' "$tmp/$method/run.json" || fail "$method: run.json not finished"
  awk -F, -v m="$method" 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
           $col["env"] == "LineWalk-v0" && $col["method"] == m && $col["return_mean"] + 0 < 0 { ++rows }
           END { if (rows != 3) { print "expected 3 " m " rows with a negative return, found " rows; exit 1 } }' \
    "$tmp/$method/curves.csv" || { cat "$tmp/$method/curves.csv"; fail "$method: curves.csv"; }
done

# A sweep's runs are processes of the same binary (/proc/self/exe): they see the registrations.
cat >"$tmp/sweep.yaml" <<YAML
base: $src/examples/custom_method/line_walk.yaml
sweep:
  seeds: 1
  grid:
    lookahead.neighbours: [1, 20]
YAML
t=$SECONDS
(cd "$tmp" && logged sweep "$my_ilpo" sweep "$tmp/sweep.yaml" --jobs 2 --out "$tmp/sweep")
echo "my_ilpo sweep took $((SECONDS - t)) s"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         $col["method"] == "lookahead" { seen[$col["lookahead.neighbours"]]++ }
         END { if (seen[1] != 3 || seen[20] != 3) { print "expected 3 rows each of neighbours 1 and 20"; exit 1 } }' \
  "$tmp/sweep/curves.csv" || { cat "$tmp/sweep/curves.csv"; fail "the sweep's curves.csv"; }
echo "passed in $((SECONDS - start)) s"
