#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# report.sh OUT [ARGS [FAILED...]]: writes OUT/report.md (per example: its figure and the table of every number the
# paper quotes beside ours, with the tolerance and MATCH / MISS, from OUT/<name>/comparisons.tsv) and OUT/summary.json
# (every OUT/<name>/summary.json under its name, plus the totals). ARGS is the option string of the run (for the
# record); FAILED names examples that failed. Exits 1 if an example has no summary.json, or if a compared number is
# not finite — unless POLYGRAIN_REPORT_ALLOW_NONFINITE=1 (the smoke preset: with 2 states at the main pressure some
# fits have too few points and are NaN by design; they are then counted in the report instead).
set -euo pipefail
root="$1"
run_args="${2:-}"
shift $(($# >= 2 ? 2 : $#))
failed=" $* "
cd "$(dirname "${BASH_SOURCE[0]}")/.."

names=()
for d in "$root"/*/; do
  n="$(basename "$d")"
  [[ "$n" == state-grid-* ]] && continue
  [[ -f "$d/summary.json" || "$failed" == *" $n "* ]] && names+=("$n")
done

matches=0
misses=0
bad=0
{
  echo "# polygrain: the paper's figures reproduced"
  echo
  echo "Written by \`bash scripts/reproduce.sh ${run_args}\` on $(date -u '+%Y-%m-%d %H:%M UTC') from commit" \
    "$(git describe --always --dirty 2>/dev/null || echo unknown). Each number the paper quotes is set beside ours" \
    "with the tolerance of the reproduction targets (§3); MISS is reported, not hidden (docs/reproduction.md" \
    "discusses each)."
  echo
  for n in "${names[@]}"; do
    echo "## $n"
    echo
    if [[ "$failed" == *" $n "* ]]; then
      echo "**FAILED**: see the messages of scripts/reproduce.sh."
      echo
    fi
    [[ -f "$root/$n/$n.png" ]] && { echo "![$n]($n/$n.png)"; echo; }
    if [[ -f "$root/$n/comparisons.tsv" ]]; then
      echo "| quantity | ours | paper | tolerance | verdict |"
      echo "|---|---|---|---|---|"
      while IFS=$'\t' read -r q ours paper tol verdict; do
        [[ "$q" == quantity ]] && continue
        echo "| $q | $ours | $paper | $tol | **$verdict** |"
        if [[ "$verdict" == MATCH ]]; then matches=$((matches + 1)); else misses=$((misses + 1)); fi
        [[ "$ours" =~ ^-?(nan|inf) ]] && echo "non-finite: $n: $q" >&2 && bad=$((bad + 1))
      done <"$root/$n/comparisons.tsv"
      echo
    else
      echo "No numbers of the paper to compare with."
      echo
    fi
    [[ -f "$root/$n/summary.json" ]] && { echo "All numbers and the run's parameters: [$n/summary.json]($n/summary.json)"; echo; }
  done
  echo "## Totals"
  echo
  echo "$matches MATCH, $misses MISS over ${#names[@]} examples."
  ((bad == 0)) || echo "$bad compared numbers are not finite (NaN: too few states for a fit)."
} >"$root/report.md"

{
  echo "{"
  echo "  \"run\": \"bash scripts/reproduce.sh ${run_args}\","
  echo "  \"matches\": $matches,"
  echo "  \"misses\": $misses,"
  echo "  \"examples\": {"
  sep=""
  for n in "${names[@]}"; do
    [[ -f "$root/$n/summary.json" ]] || continue
    printf '%s    "%s": ' "$sep" "$n"
    cat "$root/$n/summary.json"
    sep=","
  done
  echo "  }"
  echo "}"
} >"$root/summary.json"

missing=0
for n in "${names[@]}"; do
  [[ -f "$root/$n/summary.json" ]] || { echo "report.sh: $n wrote no summary.json" >&2; missing=$((missing + 1)); }
done
echo "report.sh: $root/report.md: $matches MATCH, $misses MISS, ${#names[@]} examples" >&2
if ((bad > 0)) && [[ "${POLYGRAIN_REPORT_ALLOW_NONFINITE:-0}" == 1 ]]; then
  echo "report.sh: $bad non-finite compared numbers, allowed (POLYGRAIN_REPORT_ALLOW_NONFINITE=1)" >&2
  bad=0
fi
((bad == 0 && missing == 0))
