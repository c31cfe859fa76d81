#!/usr/bin/env bash
# Writes the expected learning curves of tests/data/curves/cases.txt with the given `ilpo`
# binary (default build/ilpo): tests/data/curves/NAME.csv, without the wall_seconds column.
# Usage: scripts/make_curve_goldens.sh [ILPO_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
ilpo=${1:-build/ilpo}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
grep -v '^#' tests/data/curves/cases.txt | while IFS= read -r line; do
  [ -n "$line" ] || continue
  name=${line%%:*}
  args=${line#*: }
  # shellcheck disable=SC2086
  "$ilpo" run $args --set demos.cache_dir="$work/demos" --out "$work/$name" >"$work/$name.log" 2>&1 ||
    { cat "$work/$name.log"; echo "$name: ilpo run failed" >&2; exit 1; }
  # Every column but wall_seconds, which no two runs share.
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_seconds") skip = i }
           { line = ""; for (i = 1; i <= NF; i++) if (i != skip) line = line (line == "" ? "" : ",") $i
             print line }' "$work/$name/curves.csv" > "tests/data/curves/$name.csv"
  echo "$name: $(($(wc -l < "tests/data/curves/$name.csv") - 1)) rows"
done
