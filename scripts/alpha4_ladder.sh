#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The loading-time ladder at the paper's sample size (docs/reproduction.md, "The loading time at 20×20"): rate_check
# at --fidelity full for each q/p, on the α4 list, then one figure (examples/figures/alpha4_ladder.gp) and one
# markdown table of every constant against α4 with the worst change against 2α4.
#   bash scripts/alpha4_ladder.sh [--root DIR] [--qp "0 0.3 0.5"] [--alpha4 25,50,100,200,400,800]
#                                 [--directions 12] [--exe PATH] [--jobs 2] [--fidelity full]
# (--fidelity smoke with a short list is the ctest scripts.alpha4_ladder: the plumbing, in seconds.)
# A q/p whose DIR/qp<X>/summary.json exists is kept (rerun after an interruption: only the missing ones run).
# --jobs runs that many q/p at once, each on one thread. About 25 CPU-minutes per q/p with the defaults.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

root=out/ladder
qps="0 0.3 0.5"
alpha4=25,50,100,200,400,800
directions=12
exe=build/reproduce/examples/rate_check
jobs=2
fidelity=full
while (($#)); do
  case "$1" in
    --root) root="$2"; shift ;;
    --qp) qps="$2"; shift ;;
    --alpha4) alpha4="$2"; shift ;;
    --directions) directions="$2"; shift ;;
    --exe) exe="$2"; shift ;;
    --jobs) jobs="$2"; shift ;;
    --fidelity) fidelity="$2"; shift ;;
    *) echo "alpha4_ladder.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
  shift
done
[[ -x "$exe" ]] || { echo "alpha4_ladder.sh: no rate_check at '$exe' (build the examples: bash scripts/reproduce.sh builds them into build/reproduce/examples)" >&2; exit 2; }

run_one() {
  local qp="$1" dir="$root/qp$1"
  [[ -f "$dir/summary.json" ]] && { echo "alpha4_ladder: q/p = $qp kept from an earlier run ($dir)" >&2; return 0; }
  mkdir -p "$dir"
  echo "alpha4_ladder: q/p = $qp into $dir (log: $dir/log.txt)" >&2
  "$exe" --fidelity "$fidelity" --qp "$qp" --alpha4 "$alpha4" --directions "$directions" --threads 1 --out "$dir" \
    >"$dir/log.txt" 2>&1 || { echo "alpha4_ladder: q/p = $qp FAILED (see $dir/log.txt)" >&2; return 1; }
}

mkdir -p "$root"
rc=0
running=0
for qp in $qps; do
  run_one "$qp" &
  running=$((running + 1))
  if ((running >= jobs)); then
    wait -n || rc=1
    running=$((running - 1))
  fi
done
while ((running > 0)); do
  wait -n || rc=1
  running=$((running - 1))
done
((rc == 0)) || exit 1

runs=""
for qp in $qps; do runs="$runs qp$qp"; done
gnuplot -e "root='$root'; runs='${runs# }'" examples/figures/alpha4_ladder.gp

# The table: per q/p and α4, the constants and the worst normalised change against the next α4 of the list.
{
  echo "| q/p | α4 | E (MPa) | ν | α | φ (°) | ψ (°) | h (MPa) | ε_a end (10⁻³) | CPU s | worst change vs next α4 | passes 5 % |"
  echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
  for qp in $qps; do
    awk -F, -v qp="$qp" '
      FNR == 1 { next }
      FILENAME ~ /rate_changes/ { worst[$1] = sprintf("%.2f %% (%s)", 100 * $12, $13); pass[$1] = ($14 == 1 ? "yes" : "**no**"); next }
      { row[++n] = $0 }
      END {
        for (k = 1; k <= n; ++k) {
          split(row[k], c, ",")
          w = (c[1] in worst) ? worst[c[1]] : "(reference)"; p = (c[1] in pass) ? pass[c[1]] : ""
          e = c[15] * 1e3; if (e == 0) e = 0  # no "-0.0000" at q = 0 (no axial ramp)
          printf "| %s | %g | %.4g | %.4f | %.4f | %.2f | %.2f | %.4g | %.4f | %.0f | %s | %s |\n", \
            qp, c[1], c[2] / 1e6, c[3], c[4], c[8], c[9], c[10] / 1e6, e, c[22], w, p
        }
      }' "$root/qp$qp/rate_changes.csv" "$root/qp$qp/rate_check.csv"
  done
} >"$root/alpha4_ladder.md"
echo "alpha4_ladder: wrote $root/alpha4_ladder.png and $root/alpha4_ladder.md" >&2
