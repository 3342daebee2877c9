#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The size study's resume path and its figure: a second run of `size_study --fidelity smoke` into the folder of the
# first (ctest example.size_study) must read every run from its cache (no "running" line) and write the same
# size_study.csv byte for byte; then examples/figures/size_study.gp must draw size_study.png from it.
#   check_size_study.sh <size_study executable> <the first run's output folder> <examples/figures/size_study.gp>
set -euo pipefail
exe="$1" dir="$2" script="$3"
[[ -f "$dir/size_study.csv" ]] || { echo "no $dir/size_study.csv: the first run (example.size_study) is missing"; exit 1; }
cp "$dir/size_study.csv" "$dir/first_run.csv"
log=$("$exe" --fidelity smoke --out "$dir" 2>&1) || { echo "$log"; echo "the second run failed"; exit 1; }
if grep -q ': running' <<<"$log"; then
  echo "$log"
  echo "the second run recomputed a run that the first one cached"
  exit 1
fi
cmp "$dir/size_study.csv" "$dir/first_run.csv" || { echo "the cached runs do not give the same table"; exit 1; }
if command -v gnuplot >/dev/null; then
  rm -f "$dir/size_study.png"
  gnuplot -e "outdir='$dir'" "$script"
  [[ -s "$dir/size_study.png" ]] || { echo "gnuplot $script wrote no $dir/size_study.png"; exit 1; }
fi
echo "size_study resumed from its cache with the same table$(command -v gnuplot >/dev/null && echo ', and drew its figure')"
