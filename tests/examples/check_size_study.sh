#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The size study's cache and its figure, on the output of a first `size_study --fidelity smoke` (ctest
# example.size_study, runs 4:2,5:1):
#   1. a second run reads every run from the cache (no "running" line) and writes the same size_study.csv byte for byte;
#   2. a damaged cache file is reported by name and only that run is recomputed, to the same numbers (all but CPU s);
#   3. a call with one more seed runs only that one;
#   4. examples/figures/size_study.gp draws size_study.png (when gnuplot is installed).
#   check_size_study.sh <size_study executable> <the first run's output folder> <examples/figures/size_study.gp>
set -euo pipefail
exe="$1" dir="$2" script="$3"
fail() { echo "check_size_study: $*" >&2; exit 1; }
[[ -f "$dir/size_study.csv" ]] || fail "no $dir/size_study.csv: the first run (example.size_study) is missing"
# run <expected number of recomputed runs> <args...>: the log of a run into $dir
run() {
  local want="$1" log n
  shift
  log=$("$exe" --fidelity smoke --out "$dir" "$@" 2>&1) || { echo "$log" >&2; fail "size_study $* failed"; }
  n=$(grep -c ': running' <<<"$log" || true)
  [[ "$n" == "$want" ]] || { echo "$log" >&2; fail "size_study $* recomputed $n runs, expected $want"; }
  printf '%s\n' "$log"
}
without_cpu() { cut -d, -f5 --complement "$1"; }  # column 5 is cpu_s

cp "$dir/size_study.csv" "$dir/first_run.csv"
run 0 >/dev/null
cmp "$dir/size_study.csv" "$dir/first_run.csv" || fail "the cached runs do not give the same table"

echo "not a cache file" >"$dir/runs/L4_s1.txt"
log=$(run 1)
grep -q "ignoring the damaged or foreign cache file '.*L4_s1.txt'" <<<"$log" || { echo "$log" >&2; fail "the damaged file was not named"; }
cmp <(without_cpu "$dir/size_study.csv") <(without_cpu "$dir/first_run.csv") ||
  fail "the recomputed run differs from the first one"

run 1 --runs 4:3,5:1 >/dev/null
[[ $(grep -c '^4,3,' "$dir/size_study.csv") == 1 ]] || fail "the added seed is not in size_study.csv"

if command -v gnuplot >/dev/null; then
  rm -f "$dir/size_study.png"
  gnuplot -e "outdir='$dir'" "$script"
  [[ -s "$dir/size_study.png" ]] || fail "gnuplot $script wrote no $dir/size_study.png"
  echo "check_size_study: cache reused, damaged file recomputed, added seed run, figure drawn"
else
  echo "check_size_study: cache reused, damaged file recomputed, added seed run (gnuplot missing: no figure)"
fi
