# SPDX-License-Identifier: MIT
# Sourced by the tests of scripts/report.sh and scripts/ensemble.sh: writers of fixture example trees.
# row FIELD...          one line of comparisons.tsv (10 tab-separated fields: id class quantity ours paper tolerance
#                       verdict lo hi basis)
# header                the header line
# example ROOT NAME [FIDELITY]
#                       ROOT/NAME/summary.json (naming the preset when given), and ROOT/NAME/comparisons.tsv from stdin
row() { printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$@"; }
header() { row id class quantity ours paper tolerance verdict lo hi basis; }
example() {
  mkdir -p "$1/$2"
  echo '{"example": "'"$2"'"'"${3:+, \"fidelity\":\"$3\"}"'}' >"$1/$2/summary.json"
  cat >"$1/$2/comparisons.tsv"
}
