#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# ensemble.sh OUT SEED_ROOT... : merges the runs of one preset on several seeds (each SEED_ROOT a tree written by
# scripts/reproduce.sh: SEED_ROOT/<example>/{summary.json,comparisons.tsv,<example>.png}) into OUT/<example>/, which
# scripts/report.sh then renders like a single run. Every compared number becomes mean ± SD over the seeds, and its
# verdict is taken on the mean with its standard error (docs/reproduction.md, "Ensembles"):
#
#   - a row with a numeric band (lo, hi): MATCH iff lo <= mean <= hi; the basis says whether the band holds the
#     whole of mean ± 2 SE, or an edge lies within 2 SE of the mean (not decided at this ensemble size);
#   - a qualitative row (a rule the band columns cannot express): MATCH iff it held in a majority of the seeds;
#   - a row NOT REACHED in a seed (its state did not relax), or absent from it (a per-state diagnostic of a state
#     that seed did not analyse), is left out of that row's mean; the row is NOT REACHED when fewer than half of
#     the seeds reached it. A NaN number in a reached seed (a fit without enough points) is
#     left out and said; fewer than half finite makes the mean NaN (MISS).
#
# The figure shown is the first seed's. OUT/<example>/summary.json holds, per row, every seed's number, the mean,
# SD, SE and the verdict. Exits 1, naming the file and the row, when the seeds do not hold the same examples, when
# one row differs between seeds in its class, paper value or band, or when a file is missing.
set -euo pipefail
die() { echo "ensemble.sh: $*" >&2; exit 1; }
(($# >= 3)) || die "usage: ensemble.sh OUT SEED_ROOT SEED_ROOT... (at least two seeds)"
out="$1"
shift
roots=("$@")
n=${#roots[@]}

names=()
for d in "${roots[0]}"/*/; do
  name="$(basename "$d")"
  [[ "$name" == campaign-* || "$name" == state-grid-* ]] && continue
  [[ -f "$d/summary.json" ]] && names+=("$name")
done
((${#names[@]} > 0)) || die "${roots[0]} holds no example output (no */summary.json)"
for r in "${roots[@]:1}"; do
  for name in "${names[@]}"; do
    [[ -f "$r/$name/summary.json" ]] || die "$r/$name/summary.json is missing (the first seed, ${roots[0]}, has it)"
  done
done

for name in "${names[@]}"; do
  dest="$out/$name"
  mkdir -p "$dest"
  [[ -f "${roots[0]}/$name/$name.png" ]] && cp "${roots[0]}/$name/$name.png" "$dest/$name.png"
  rm -f "$dest/comparisons.tsv"
  members=""
  for r in "${roots[@]}"; do members+="${members:+, }\"$r/$name/summary.json\""; done
  # The preset, carried over so that scripts/report.sh finds the expected-error table of this fidelity; the seeds of
  # one ensemble must share it.
  fidelity=""
  for r in "${roots[@]}"; do
    f="$(sed -n 's/.*"fidelity":"\([a-z]*\)".*/\1/p' "$r/$name/summary.json" | head -n 1)"
    [[ -z "$fidelity" || -z "$f" || "$f" == "$fidelity" ]] ||
      die "$r/$name/summary.json is of the $f preset, an earlier seed's of $fidelity: one ensemble, one preset"
    [[ -n "$f" ]] && fidelity="$f"
  done
  header="\"example\": \"$name\", ${fidelity:+\"fidelity\":\"$fidelity\", }\"ensemble\": {\"seeds\": $n, \"members\": [$members]}"
  if [[ ! -f "${roots[0]}/$name/comparisons.tsv" ]]; then
    printf '{%s}\n' "$header" >"$dest/summary.json"
    continue
  fi
  tsvs=()
  for r in "${roots[@]}"; do
    [[ -f "$r/$name/comparisons.tsv" ]] || die "$r/$name/comparisons.tsv is missing (the first seed has it)"
    tsvs+=("$r/$name/comparisons.tsv")
  done
  # One pass over the seeds' tables, in seed order; rows are keyed by id and kept in the order they first appear.
  awk -F '\t' -v OFS='\t' -v n="$n" -v tsv_out="$dest/comparisons.tsv" -v json_out="$dest/summary.json" \
      -v name="$name" -v header="$header" '
    function fail(msg) { print "ensemble.sh: " FILENAME ": " msg > "/dev/stderr"; failed = 1; exit 1 }
    function isnum(v) { return v ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
    function jnum(v) { return isnum(v) ? v : "null" }
    function jval(v) { return v == "nan" ? "null" : sprintf("%.17g", v) }
    function jstr(s) { gsub(/\\/, "\\\\", s); gsub(/"/, "\\\"", s); return "\"" s "\"" }
    FNR == 1 {
      seed++
      if ($1 != "id" || NF != 10) fail("not a comparisons table of this version (header: " $0 ")")
      next
    }
    {
      id = $1
      if (NF != 10) fail("row " id ": " NF " fields, expected 10")
      if (!(id in cls)) {  # first seen (rows keep the order in which they first appear)
        order[++rows] = id
        cls[id] = $2; qty[id] = $3; paper[id] = $5; tol[id] = $6; lo[id] = $8; hi[id] = $9; first_seed[id] = seed
      } else if ($2 != cls[id] || $5 != paper[id] || $6 != tol[id] || $8 != lo[id] || $9 != hi[id]) {
        fail("row " id " differs from seed " first_seed[id] " in its class, paper value or band")
      }
      if (seen[id, seed]++) fail("row " id " appears twice")
      value[id, seed] = $4
      verdict[id, seed] = $7
      # The basis shown is that of the first seed that reached the state (a NOT REACHED row says why not).
      if (!(id in basis) || (basis_unreached[id] && $7 != "NOT REACHED")) {
        basis[id] = $10
        basis_unreached[id] = ($7 == "NOT REACHED")
      }
    }
    END {
      if (failed) exit 1
      if (seed != n) { print "ensemble.sh: " name ": read " seed " tables, expected " n > "/dev/stderr"; exit 1 }
      printf "id\tclass\tquantity\tours\tpaper\ttolerance\tverdict\tlo\thi\tbasis\n" > tsv_out
      printf "{%s,\n \"comparisons\": [", header > json_out
      for (k = 1; k <= rows; ++k) {
        id = order[k]
        reached = 0; finite = 0; held = 0; sum = 0; values = ""; absent = 0
        for (s = 1; s <= n; ++s) {
          if (!((id, s) in seen)) {  # e.g. a per-state diagnostic of a state that this seed did not analyse
            absent++
            values = values (s > 1 ? ", " : "") "null"
            continue
          }
          v = value[id, s]
          values = values (s > 1 ? ", " : "") jnum(v)
          if (verdict[id, s] == "NOT REACHED") continue
          reached++
          if (verdict[id, s] == "MATCH") held++
          if (isnum(v)) { x[++finite] = v + 0; sum += v }
        }
        numeric = isnum(lo[id]) && isnum(hi[id])
        mean = "nan"; sd = "nan"; se = "nan"
        if (2 * finite >= n && finite > 0) {
          mean = sum / finite
          ss = 0
          for (i = 1; i <= finite; ++i) ss += (x[i] - mean) ^ 2
          sd = finite > 1 ? sqrt(ss / (finite - 1)) : "nan"
          se = finite > 1 ? sd / sqrt(finite) : "nan"
        }
        note = ""
        if (2 * reached < n) {
          result = "NOT REACHED"
          ours = "nan"
          note = "reached in " reached " of " n " seeds" (absent > 0 ? " (absent from " absent ")" : "")
        } else {
          ours = (mean == "nan") ? "nan" : sprintf("%.4g ± %.2g", mean, sd)
          if (numeric) {
            result = (mean != "nan" && mean >= lo[id] + 0 && mean <= hi[id] + 0) ? "MATCH" : "MISS"
            if (mean != "nan" && se != "nan") {
              decided = (mean - 2 * se > hi[id] + 0 || mean + 2 * se < lo[id] + 0 || (mean - 2 * se >= lo[id] + 0 && mean + 2 * se <= hi[id] + 0))
              note = "mean of " finite " seeds, SE " sprintf("%.2g", se) (decided ? "" : "; a band edge lies within 2 SE of the mean: not decided at this ensemble size")
            } else note = "mean of " finite " seeds"
          } else {
            result = (2 * held > reached) ? "MATCH" : "MISS"
            note = "holds in " held " of " reached " seeds"
          }
          if (reached + absent < n) note = note "; not reached in " (n - reached - absent) " of " n " seeds"
          if (absent > 0) note = note "; absent from " absent " of " n " seeds"
          if (finite < reached) note = note "; no number in " (reached - finite) " seeds"
        }
        b = basis[id] == "" ? note : basis[id] "; " note
        print id, cls[id], qty[id], ours, paper[id], tol[id], result, lo[id], hi[id], b > tsv_out
        printf "%s\n  {\"id\": %s, \"class\": %s, \"values\": [%s], \"mean\": %s, \"sd\": %s, \"se\": %s, \"verdict\": %s, \"basis\": %s}", \
          (k > 1 ? "," : ""), jstr(id), jstr(cls[id]), values, jval(mean), jval(sd), jval(se), jstr(result), jstr(b) > json_out
      }
      printf "]}\n" > json_out
    }' "${tsvs[@]}" || die "$name: the seeds' tables cannot be merged (see above)"
done
echo "ensemble.sh: ${#names[@]} examples merged over $n seeds into $out" >&2
