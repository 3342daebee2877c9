#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# report.sh OUT [ARGS [FAILED...]]: writes OUT/report.md (per example: its figure and the table of every number the
# paper quotes beside ours, from OUT/<name>/comparisons.tsv) and OUT/summary.json (every OUT/<name>/summary.json under
# its name, plus the totals). ARGS is the option string of the run (for the record); FAILED names examples that
# failed.
#
# How rows are counted (docs/reproduction.md): each row has a stable id and a class. Only `measured` rows are
# counted, and each id once (the first example that shows it; later ones say where it is counted). `derived`,
# `diagnostic`, `project rule` and `alternative` rows are listed, not counted. NOT REACHED (the paper's state did not
# relax here, so no number of ours exists) is counted apart from MISS, and both are failures to reproduce.
#
# Exits 1 if an example has no summary.json, if a row has no id or an unknown class or verdict, if one id has two
# verdicts, or if a compared number is not finite (NOT REACHED rows excepted) — unless
# POLYGRAIN_REPORT_ALLOW_NONFINITE=1 (the smoke preset: with 2 states at the main pressure some fits have too few
# points and are NaN by design; they are then counted in the report instead).
set -euo pipefail
root="$1"
run_args="${2:-}"
shift $(($# >= 2 ? 2 : $#))
failed=" $* "
cd "$(dirname "${BASH_SOURCE[0]}")/.."

names=()
for d in "$root"/*/; do
  n="$(basename "$d")"
  [[ "$n" == state-grid-* || "$n" == campaign-* ]] && continue
  [[ -f "$d/summary.json" || "$failed" == *" $n "* ]] && names+=("$n")
done

# A TSV field as a Markdown table cell: a literal | would end the cell, and <cos 2phi> would be read as HTML.
cell() {
  local v="${1//|/\\|}"
  v="${v//</\&lt;}"
  printf '%s' "${v//>/\&gt;}"
}

declare -A counted_in verdict_of listed
for c in derived diagnostic "project rule" alternative; do listed[$c]=0; done
match=0 miss=0 unreached=0 repeats=0 bad=0 malformed=0
body="$(mktemp)"
trap 'rm -f "$body"' EXIT
{
  for n in "${names[@]}"; do
    echo "## $n"
    echo
    if [[ "$failed" == *" $n "* ]]; then
      echo "**FAILED**: see the messages of scripts/reproduce.sh."
      echo
    fi
    [[ -f "$root/$n/$n.png" ]] && { echo "![$n]($n/$n.png)"; echo; }
    if [[ -f "$root/$n/comparisons.tsv" ]]; then
      echo "| id | class | quantity | ours | paper | tolerance | verdict | basis |"
      echo "|---|---|---|---|---|---|---|---|"
      # lo and hi (the band as numbers) serve scripts/ensemble.sh; the table shows the band as the paper's text.
      while IFS=$'\t' read -r id cls q ours paper tol verdict _lo _hi basis; do
        [[ "$id" == id ]] && continue
        # A single run's number has 17 digits in the TSV (for ensemble.sh) and 4 here; an ensemble's is text.
        [[ "$ours" =~ ^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$ ]] && ours="$(printf '%.4g' "$ours")"
        case "$verdict" in MATCH | MISS | "NOT REACHED") ;; *) echo "report.sh: $n: row '$id': unknown verdict '$verdict'" >&2; malformed=$((malformed + 1)) ;; esac
        [[ -n "$id" ]] || { echo "report.sh: $n: a row without an id ('$q')" >&2; malformed=$((malformed + 1)); }
        shown="**$verdict**"
        if [[ "$cls" == measured ]]; then
          if [[ -n "${counted_in[$id]:-}" ]]; then
            shown="$verdict (counted in ${counted_in[$id]})"
            repeats=$((repeats + 1))
            if [[ "${verdict_of[$id]}" != "$verdict" ]]; then
              echo "report.sh: id '$id' is ${verdict_of[$id]} in ${counted_in[$id]} but $verdict in $n" >&2
              malformed=$((malformed + 1))
            fi
          else
            counted_in[$id]="$n"
            verdict_of[$id]="$verdict"
            case "$verdict" in MATCH) match=$((match + 1)) ;; MISS) miss=$((miss + 1)) ;; *) unreached=$((unreached + 1)) ;; esac
          fi
        elif [[ -n "${listed[$cls]+x}" ]]; then
          listed[$cls]=$((listed[$cls] + 1))
          shown="$verdict (not counted)"
        else
          echo "report.sh: $n: row '$id': unknown class '$cls'" >&2
          malformed=$((malformed + 1))
        fi
        echo "| \`$id\` | $cls | $(cell "$q") | $ours | $(cell "$paper") | $(cell "$tol") | $shown | $(cell "$basis") |"
        if [[ "$ours" =~ ^-?(nan|inf) && "$verdict" != "NOT REACHED" ]]; then
          echo "non-finite: $n: $id" >&2
          bad=$((bad + 1))
        fi
      done <"$root/$n/comparisons.tsv"
      echo
    else
      echo "No numbers of the paper to compare with."
      echo
    fi
    [[ -f "$root/$n/summary.json" ]] && { echo "All numbers and the run's parameters: [$n/summary.json]($n/summary.json)"; echo; }
  done
} >"$body"

# An ensemble's merged tree (scripts/ensemble.sh) says how many seeds it holds in each summary.json.
ensemble_seeds=0
for n in "${names[@]}"; do
  if [[ -f "$root/$n/summary.json" ]]; then
    s="$(sed -n 's/.*"ensemble": {"seeds": \([0-9]*\).*/\1/p' "$root/$n/summary.json" | head -n 1)"
    [[ -n "$s" ]] && ensemble_seeds="$s"
  fi
done

# The preset's expected numerical error (docs/tradeoffs.md): the table measured for this fidelity, if there is one.
fidelity=""
for n in "${names[@]}"; do
  [[ -f "$root/$n/summary.json" ]] || continue
  fidelity="$(sed -n 's/.*"fidelity":"\([a-z]*\)".*/\1/p' "$root/$n/summary.json" | head -n 1)"
  [[ -n "$fidelity" ]] && break
done
expected_error=docs/figures/tradeoffs/expected_error-${fidelity:-none}.md

counted=$((match + miss + unreached))
not_counted=$((listed[derived] + listed[diagnostic] + listed["project rule"] + listed[alternative]))
totals="$counted measured numbers of the paper, each counted once: **$match MATCH, $miss MISS, $unreached NOT REACHED**"
totals+=" (a state that did not relax here). Listed, not counted: ${listed[derived]} derived, ${listed[diagnostic]}"
totals+=" diagnostic, ${listed["project rule"]} project-rule and ${listed[alternative]} alternative rows, and"
totals+=" $repeats repeats of a measured row in a second figure."
{
  echo "# polygrain: the paper's figures reproduced"
  echo
  echo "Written by \`bash scripts/reproduce.sh ${run_args}\` on $(date -u '+%Y-%m-%d %H:%M UTC') from commit" \
    "$(git describe --always --dirty 2>/dev/null || echo unknown). Each number the paper quotes is set beside ours" \
    "with the tolerance band of docs/model.md §3; MISS and NOT REACHED are reported, not hidden (docs/reproduction.md" \
    "discusses each, and explains the classes)."
  echo
  if ((ensemble_seeds > 0)); then
    echo "An ensemble of $ensemble_seeds seeds (scripts/ensemble.sh): each number is the mean ± SD over the seeds," \
      "its verdict is taken on the mean with its standard error (docs/reproduction.md, \"Ensembles\"), and the" \
      "figures are the first seed's."
    echo
  fi
  echo "$totals"
  echo
  cat "$body"
  echo "## Expected numerical error of this preset"
  echo
  if [[ -f "$expected_error" ]]; then
    echo "How far each number of this preset may lie from the same number at the most accurate settings measured, knob by" \
      "knob (docs/tradeoffs.md; from $expected_error, measured once for the preset, not in this run):"
    echo
    cat "$expected_error"
  else
    echo "Not measured for the ${fidelity:-unknown} preset (docs/tradeoffs.md)."
  fi
  echo
  echo "## Totals"
  echo
  echo "$totals"
  ((bad == 0)) || echo "$bad compared numbers are not finite (NaN: too few states for a fit)."
} >"$root/report.md"

{
  echo "{"
  echo "  \"run\": \"bash scripts/reproduce.sh ${run_args}\","
  echo "  \"counting\": \"measured rows only, each id once; the other classes are listed, not counted\","
  echo "  \"measured\": {\"match\": $match, \"miss\": $miss, \"not_reached\": $unreached},"
  echo "  \"listed\": {\"derived\": ${listed[derived]}, \"diagnostic\": ${listed[diagnostic]}, \"project_rule\": ${listed["project rule"]}, \"alternative\": ${listed[alternative]}, \"repeats\": $repeats},"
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
echo "report.sh: $root/report.md: measured $match MATCH, $miss MISS, $unreached NOT REACHED; $not_counted rows listed, not counted; ${#names[@]} examples" >&2
if ((bad > 0)) && [[ "${POLYGRAIN_REPORT_ALLOW_NONFINITE:-0}" == 1 ]]; then
  echo "report.sh: $bad non-finite compared numbers, allowed (POLYGRAIN_REPORT_ALLOW_NONFINITE=1)" >&2
  bad=0
fi
((bad == 0 && missing == 0 && malformed == 0))
