#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# scripts/ensemble.sh takes an ensemble's verdict on the mean over the seeds, never on the best seed: runs it on
# fixture trees of three seeds written here, checks the merged rows (mean, SD, verdict, the notes), that
# scripts/report.sh renders and counts them, and that seeds which disagree in their rows are refused by name.
set -euo pipefail
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "check_ensemble: $*" >&2; exit 1; }

# shellcheck source=tests/report/fixture.sh
source "$repo/tests/report/fixture.sh"
# seed <k> <N0> <limit> <holds verdict> <state verdict>: one seed's tree
seed() {
  local v4=0.9
  [[ "$5" == "NOT REACHED" ]] && v4=nan
  { header
    row fabric.N0 measured "N0" "$2" 6.0 "5.9 to 6.1" "$(awk -v v="$2" 'BEGIN { print (v >= 5.9 && v <= 6.1) ? "MATCH" : "MISS" }')" 5.9 6.1 ""
    row a.limit measured "limit" "$3" 0.4 "0.3 to 0.5" "$(awk -v v="$3" 'BEGIN { print (v >= 0.3 && v <= 0.5) ? "MATCH" : "MISS" }')" 0.3 0.5 ""
    row a.rises measured "slope" 0.2 "rises" "> 0" "$4" nan nan ""
    row a.high measured "at 0.7" "$v4" 1 "±0.5" "$5" 0.5 1.5 "did not relax"
  } | example "$work/seeds/$1" fig_a "${6:-quick}"
  { header; row b.diag diagnostic "RMS" 0.1 "small" "< 0.15" MATCH nan nan "residual"; } | example "$work/seeds/$1" fig_b
}
# The best seed (1) matches the limit; the mean does not. The rule holds in 2 of 3; the state is reached in 2 of 3.
seed 1 5.9 0.35 MATCH MATCH
seed 2 6.0 0.10 MISS "NOT REACHED"
seed 3 6.1 0.10 MATCH MATCH
merged="$work/merged"
bash "$repo/scripts/ensemble.sh" "$merged" "$work/seeds/1" "$work/seeds/2" "$work/seeds/3" 2>"$work/err" ||
  { cat "$work/err" >&2; fail "ensemble.sh failed on consistent seeds"; }
field() { awk -F '\t' -v id="$1" -v c="$2" '$1 == id { print $c }' "$merged/fig_a/comparisons.tsv"; }
[[ "$(field fabric.N0 4)" == "6 ± 0.1" ]] || fail "N0: ours '$(field fabric.N0 4)', expected '6 ± 0.1'"
[[ "$(field fabric.N0 7)" == MATCH ]] || fail "N0: the mean 6.0 lies in 5.9 to 6.1 but the verdict is $(field fabric.N0 7)"
[[ "$(field fabric.N0 10)" == *"not decided at this ensemble size"* ]] ||
  fail "N0: mean ± 2 SE crosses both band edges, but the basis does not say so: $(field fabric.N0 10)"
[[ "$(field a.limit 7)" == MISS ]] || fail "a.limit: the mean 0.183 is outside 0.3 to 0.5 (only the best seed matches), verdict $(field a.limit 7)"
[[ "$(field a.rises 7)" == MATCH && "$(field a.rises 10)" == *"holds in 2 of 3 seeds"* ]] ||
  fail "a.rises: a majority rule: $(field a.rises 7), $(field a.rises 10)"
[[ "$(field a.high 7)" == MATCH && "$(field a.high 4)" == "0.9 ± 0" && "$(field a.high 10)" == *"not reached in 1 of 3 seeds"* ]] ||
  fail "a.high: reached in 2 of 3, mean of those: $(field a.high 4), $(field a.high 7), $(field a.high 10)"
grep -q '"values": \[0.35, 0.10, 0.10\]' "$merged/fig_a/summary.json" || fail "summary.json lacks the seeds' values"
grep -q '"ensemble": {"seeds": 3' "$merged/fig_b/summary.json" || fail "fig_b: summary.json does not name the ensemble"
bash "$repo/scripts/report.sh" "$merged" "--seeds 3" >/dev/null 2>"$work/err" || { cat "$work/err" >&2; fail "report.sh failed on the merged tree"; }
grep -q '"measured": {"match": 3, "miss": 1, "not_reached": 0}' "$merged/summary.json" ||
  fail "wrong totals of the merged tree: $(grep '"measured"' "$merged/summary.json")"
grep -q 'An ensemble of 3 seeds' "$merged/report.md" || fail "report.md does not say that it shows an ensemble"
# The preset is carried into the merged tree, so that the report states the preset's expected error.
grep -q '"fidelity":"quick"' "$merged/fig_a/summary.json" || fail "fig_a: the merged summary.json does not name the preset"
grep -q 'from docs/figures/tradeoffs/expected_error-quick.md' "$merged/report.md" ||
  fail "report.md of the ensemble does not state the quick preset's expected error"

# A state reached in fewer than half of the seeds is NOT REACHED.
seed 3 6.1 0.10 MATCH "NOT REACHED"
bash "$repo/scripts/ensemble.sh" "$merged" "$work/seeds/1" "$work/seeds/2" "$work/seeds/3" 2>/dev/null || fail "second merge failed"
[[ "$(field a.high 7)" == "NOT REACHED" && "$(field a.high 10)" == *"reached in 1 of 3 seeds"* ]] ||
  fail "a.high reached in 1 of 3: $(field a.high 7), $(field a.high 10)"

# A row absent from a seed (a per-state diagnostic of a state that seed did not analyse) is merged over the others.
seed 3 6.1 0.10 MATCH MATCH
sed -i '/^a.rises\t/d' "$work/seeds/2/fig_a/comparisons.tsv"
bash "$repo/scripts/ensemble.sh" "$merged" "$work/seeds/1" "$work/seeds/2" "$work/seeds/3" 2>"$work/err" ||
  { cat "$work/err" >&2; fail "a row absent from one seed stopped the merge"; }
[[ "$(field a.rises 7)" == MATCH && "$(field a.rises 10)" == *"holds in 2 of 2 seeds; absent from 1 of 3 seeds"* ]] ||
  fail "a.rises absent from seed 2: $(field a.rises 7), $(field a.rises 10)"
grep -q '"id": "a.rises", "class": "measured", "values": \[0.2, null, 0.2\]' "$merged/fig_a/summary.json" ||
  fail "summary.json does not mark the absent value: $(grep a.rises "$merged/fig_a/summary.json")"
seed 2 6.0 0.10 MISS "NOT REACHED"

# Seeds that disagree in a row's band are refused, naming the row; so is a seed without an example.
seed 3 6.1 0.10 MATCH MATCH
sed -i 's/\t5.9\t6.1\t/\t5.8\t6.2\t/' "$work/seeds/3/fig_a/comparisons.tsv"
if bash "$repo/scripts/ensemble.sh" "$merged" "$work/seeds/1" "$work/seeds/2" "$work/seeds/3" 2>"$work/err"; then
  fail "seeds with different bands were merged"
fi
grep -q "row fabric.N0 differs from seed 1" "$work/err" || fail "no message naming the row: $(cat "$work/err")"
seed 3 6.1 0.10 MATCH MATCH
rm -r "$work/seeds/2/fig_b"
if bash "$repo/scripts/ensemble.sh" "$merged" "$work/seeds/1" "$work/seeds/2" "$work/seeds/3" 2>"$work/err"; then
  fail "a seed without fig_b was merged"
fi
grep -q "seeds/2/fig_b/summary.json is missing" "$work/err" || fail "no message naming the missing file: $(cat "$work/err")"
# Seeds of different presets are not one ensemble.
seed 2 6.0 0.10 MISS "NOT REACHED"
seed 3 6.1 0.10 MATCH MATCH full
if bash "$repo/scripts/ensemble.sh" "$merged" "$work/seeds/1" "$work/seeds/2" "$work/seeds/3" 2>"$work/err"; then
  fail "seeds of the quick and the full preset were merged"
fi
grep -q "seeds/3/fig_a/summary.json is of the full preset" "$work/err" || fail "no message naming the preset: $(cat "$work/err")"
echo "check_ensemble: all 6 cases behave"
