#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/report.sh counts what docs/reproduction.md says it counts: measured rows only, each id once, NOT REACHED
# apart from MISS, and it fails on one id with two verdicts, an unknown class, or a non-finite number. Runs
# report.sh on small fixture trees written here and checks the totals of summary.json and the exit codes.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "check_report_counting: $*" >&2; exit 1; }

# shellcheck source=tests/report/fixture.sh
source "$repo/tests/report/fixture.sh"

# 1. A consistent tree: N0 shown twice (counted once), one NOT REACHED, one MISS, rows of every other class.
good="$work/good"
{ header
  row fabric.N0 measured "N0" 5.95 6.0 "5.9 to 6.1" MATCH nan nan ""
  row a.limit measured "limit | with a bar" 0.28 0.4 "0.3 to 0.5" MISS nan nan ""
  row a.rule "project rule" "a1 within 2 SE" 0.1 "a1 = 0" "< 2" MATCH nan nan "ours"
  row a.derived derived "from the limit" 0.1 "x" "y" MISS nan nan "a.limit"
} | example "$good" fig_a
{ header
  row fabric.N0 measured "N0 again" 5.95 6.0 "5.9 to 6.1" MATCH nan nan ""
  row b.high measured "at 0.7" nan "> 0" "> 0" "NOT REACHED" nan nan "did not relax"
  row b.diag diagnostic "RMS" 0.1 "small" "< 0.15" MATCH nan nan "residual"
  row b.alt alternative "other fit" 2.0 "80" "40 to 160" MISS nan nan "beside x"
} | example "$good" fig_b
bash "$repo/scripts/report.sh" "$good" "fixture" >/dev/null 2>"$work/good.err" || { cat "$work/good.err" >&2; fail "report.sh failed on a consistent tree"; }
grep -q '"measured": {"match": 1, "miss": 1, "not_reached": 1}' "$good/summary.json" ||
  fail "wrong measured totals: $(grep '"measured"' "$good/summary.json")"
grep -q '"listed": {"derived": 1, "diagnostic": 1, "project_rule": 1, "alternative": 1, "repeats": 1}' "$good/summary.json" ||
  fail "wrong listed totals: $(grep '"listed"' "$good/summary.json")"
grep -q 'MATCH (counted in fig_a)' "$good/report.md" || fail "the repeat of fabric.N0 does not say where it is counted"
grep -q 'limit \\| with a bar' "$good/report.md" || fail "a | inside a quantity is not escaped in the Markdown table"
grep -q '3 measured numbers of the paper, each counted once: \*\*1 MATCH, 1 MISS, 1 NOT REACHED\*\*' "$good/report.md" ||
  fail "report.md totals line is wrong"
# The summaries name no preset: the expected-error section says it has no table rather than showing another's.
grep -q '^## Expected numerical error of this preset$' "$good/report.md" || fail "report.md has no expected-error section"
grep -q 'Not measured for the unknown preset' "$good/report.md" || fail "an unknown preset got an expected-error table"

# 2. One id with two verdicts must fail.
bad="$work/two_verdicts"
{ header; row x.n measured "n" 1 1 "±0" MATCH nan nan ""; } | example "$bad" fig_a
{ header; row x.n measured "n" 2 1 "±0" MISS nan nan ""; } | example "$bad" fig_b
if bash "$repo/scripts/report.sh" "$bad" "fixture" >/dev/null 2>"$work/bad.err"; then fail "two verdicts for one id passed"; fi
grep -q "id 'x.n' is MATCH in fig_a but MISS in fig_b" "$work/bad.err" || fail "no message naming the id: $(cat "$work/bad.err")"

# 3. An unknown class must fail.
bad="$work/unknown_class"
{ header; row x.n headline "n" 1 1 "±0" MATCH nan nan ""; } | example "$bad" fig_a
if bash "$repo/scripts/report.sh" "$bad" "fixture" >/dev/null 2>"$work/bad.err"; then fail "an unknown class passed"; fi
grep -q "unknown class 'headline'" "$work/bad.err" || fail "no message naming the class: $(cat "$work/bad.err")"

# 4. A NaN that is not NOT REACHED fails, unless allowed (smoke); a NaN under NOT REACHED never fails.
bad="$work/nan"
{ header; row x.n measured "n" nan 1 "±0" MISS nan nan ""; } | example "$bad" fig_a
if bash "$repo/scripts/report.sh" "$bad" "fixture" >/dev/null 2>&1; then fail "a NaN compared number passed"; fi
POLYGRAIN_REPORT_ALLOW_NONFINITE=1 bash "$repo/scripts/report.sh" "$bad" "fixture" >/dev/null 2>&1 ||
  fail "POLYGRAIN_REPORT_ALLOW_NONFINITE=1 did not allow the NaN"
echo "check_report_counting: all 4 cases behave"
