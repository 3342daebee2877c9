#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The campaign executors as processes, on the smoke state grid (examples/campaign_runner, ~6 s per run):
#   check_executors.sh threads RUNNER WORKDIR          1 thread (the reference), 2 threads, slices 1/3 2/3 3/3
#                                                      (and the two-phase form --prepare-only, then the probes), a run
#                                                      killed by SIGTERM after 3 probes then resumed, a corrupt and a
#                                                      foreign record rejected by name and recomputed, and an
#                                                      ensemble (--seeds 2) whose seed 1 is the reference
#   check_executors.sh mpi RUNNER WORKDIR MPIEXEC      mpiexec -n 2 and -n 3 (oversubscribed) against 1 thread
# Every store must equal the reference byte for byte (files moved aside as *.rejected* excluded).
set -euo pipefail
mode="$1" runner="$2" work="$3"
rm -rf "$work"
mkdir -p "$work"
store() { echo "$work/$1/campaign-smoke-seed1"; }
run() { # run <name> [args...]
  local name="$1"
  shift
  "$runner" --fidelity smoke --out "$work/$name/x" "$@" >"$work/$name.log" 2>&1 || {
    cat "$work/$name.log"
    echo "FAIL: campaign_runner $* ($name) failed"
    exit 1
  }
}
same() { # same <name>: the store equals the reference
  if ! diff -r -x '*.rejected*' "$(store ref)" "$(store "$1")" >"$work/$1.diff"; then
    cat "$work/$1.diff"
    echo "FAIL: the store of '$1' differs from the 1-thread reference"
    exit 1
  fi
  echo "ok: $1 is byte-identical to the 1-thread reference"
}
run ref --threads 1
[[ -n "$(find "$(store ref)" -name 'probe-*.record')" ]] || { echo "FAIL: the reference has no probes"; exit 1; }

if [[ "$mode" == mpi ]]; then
  mpiexec="$4"
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
  for n in 2 3; do
    "$mpiexec" -n "$n" "$runner" --fidelity smoke --out "$work/mpi$n/x" >"$work/mpi$n.log" 2>&1 || {
      cat "$work/mpi$n.log"
      echo "FAIL: mpiexec -n $n campaign_runner failed"
      exit 1
    }
    grep -q "campaign (MPI)" "$work/mpi$n.log" || { cat "$work/mpi$n.log"; echo "FAIL: -n $n did not use the MPI executor"; exit 1; }
    same "mpi$n"
  done
  exit 0
fi

run threads2 --threads 2
same threads2
for k in 1 2 3; do run slices --task "$k/3"; done
same slices
for k in 1 2 3; do run twophase --task "$k/3" --prepare-only; done
[[ -z "$(find "$(store twophase)" -name 'probe-*.record')" ]] || { echo "FAIL: --prepare-only ran probes"; exit 1; }
for k in 1 2 3; do
  run twophase --task "$k/3"
  grep -q ", 0 prepared," "$work/twophase.log" || { cat "$work/twophase.log"; echo "FAIL: probe slice $k/3 prepared a state again"; exit 1; }
done
same twophase

# SIGTERM after 3 completed probes, then resume.
"$runner" --fidelity smoke --out "$work/killed/x" --threads 1 >"$work/killed.log" 2>&1 &
pid=$!
trap 'kill "$pid" 2>/dev/null || true' EXIT # never leave it writing into a store this script deletes
for _ in $(seq 1 6000); do
  n=$( (find "$(store killed)" -name 'probe-*.record' 2>/dev/null || true) | wc -l) # the store may not exist yet
  ((n >= 3)) && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.02
done
kill -TERM "$pid" 2>/dev/null || { echo "FAIL: the run finished before it could be killed"; exit 1; }
wait "$pid" || true
done_before=$(find "$(store killed)" -name 'probe-*.record' | wc -l)
rc=0
"$runner" --fidelity smoke --out "$work/killed/x" --status >"$work/killed-status.log" 2>&1 || rc=$?
((rc == 3)) || { cat "$work/killed-status.log"; echo "FAIL: --status after the kill should report missing tasks (exit 3), got $rc"; exit 1; }
echo "ok: killed with $done_before probe(s) stored; --status reports $(grep -c missing: "$work/killed-status.log") missing task(s)"
run killed --threads 2
same killed

# A corrupt record and a foreign one (another direction's result copied over) are rejected by name and recomputed.
dir="$(store killed)/p160_qp0.40"
printf 'X' | dd of="$dir/probe-001.record" bs=1 seek=200 conv=notrunc status=none
cp "$dir/probe-002.record" "$dir/probe-003.record"
run repaired --threads 1 # another store: run it so that the next line can rerun the killed one
"$runner" --fidelity smoke --out "$work/killed/x" --threads 1 >"$work/repair.log" 2>&1
for f in probe-001 probe-003; do
  grep -q "rejected '$dir/$f.record'" "$work/repair.log" || { cat "$work/repair.log"; echo "FAIL: $f.record was not rejected by name"; exit 1; }
done
grep -q "2 probed" "$work/repair.log" || { cat "$work/repair.log"; echo "FAIL: the two rejected probes were not recomputed"; exit 1; }
same killed
echo "ok: a corrupt and a foreign record were rejected by name and recomputed to the same bytes"

# An ensemble: --seeds 2 fills the stores that `reproduce.sh --seeds 2` reads, <out>/../seeds/seed<k>/; seed 1's is the
# reference's bytes, seed 2's is another sample's. --seeds with --seed is refused.
run ensemble --seeds 2 --threads 2
member() { echo "$work/ensemble/seeds/seed$1/campaign-smoke-seed$1"; }
if ! diff -r -x '*.rejected*' "$(store ref)" "$(member 1)" >"$work/ensemble.diff"; then
  cat "$work/ensemble.diff"
  echo "FAIL: seed 1 of --seeds 2 differs from the reference"
  exit 1
fi
[[ -n "$(find "$(member 2)" -name 'probe-*.record' 2>/dev/null)" ]] || { echo "FAIL: --seeds 2 stored no probes of seed 2"; exit 1; }
cmp -s "$(member 1)/p160_qp0.00/reference.ckpt" "$(member 2)/p160_qp0.00/reference.ckpt" &&
  { echo "FAIL: seeds 1 and 2 prepared the same state"; exit 1; }
rc=0
"$runner" --fidelity smoke --out "$work/ensemble/x" --seeds 2 --seed 3 >"$work/seeds-seed.log" 2>&1 || rc=$?
((rc == 2)) && grep -q "cannot be combined with --seed" "$work/seeds-seed.log" ||
  { cat "$work/seeds-seed.log"; echo "FAIL: --seeds with --seed should be refused (exit 2), got $rc"; exit 1; }
echo "ok: --seeds 2 wrote seed 1's reference bytes and a second sample's store; --seeds with --seed refused"
