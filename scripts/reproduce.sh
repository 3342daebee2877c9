#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's main command, the reproduction runner: installs what is missing (scripts/setup.sh), builds the
# examples in Release the way a user's project uses polygrain (polygrain installed into the prefix
# build/reproduce/stage, then examples/ built as a project of its own against it with find_package, in
# build/reproduce/examples), runs every figure and table example (examples/fig*.cpp, table*.cpp) and the two protocol
# examples the paper quotes numbers from (biaxial_calibration, rate_check) into out/<name>/, renders
# examples/figures/<name>.gp with gnuplot, and writes out/report.md and out/summary.json (scripts/report.sh).
#
# The figure examples of Figs. 4–14 share one run of the stress-state grid, a campaign stored in out/campaign-*/: the
# first example computes it, the others load it, and a run interrupted midway resumes losing only the tasks in flight.
#
# Options (everything else goes to every example, e.g. --fidelity paper (hours), --seed 7):
#   --resume            skip examples whose summary.json and figure exist from an earlier run
#   --examples-dir DIR  use the example executables in DIR instead of building (the ctest smoke test)
#   --out-root DIR      write into DIR instead of out/
#   --seeds N           an ensemble: the whole run on seeds 1..N, each into <out-root>/seeds/seed<k>/ (with its own
#                       report.md), merged by scripts/ensemble.sh into <out-root>/ (mean ± SD per number, the
#                       verdict on the mean; docs/reproduction.md, "Ensembles"), and reported there
# --threads defaults to the number of cores. POLYGRAIN_NATIVE=ON in the environment builds the examples with
# -march=native (docs/performance.md).
set -euo pipefail

# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
resume=0
exe_dir=""
root=out
args=()
threads_given=0
seeds=0
seed_given=0
while (($# > 0)); do
  case "$1" in
    --resume) resume=1 ;;
    --seeds)
      [[ "${2:-}" =~ ^[0-9]+$ && "$2" -ge 2 ]] || polygrain_die "--seeds expects a number of seeds of at least 2, got '${2:-}'"
      seeds="$2"; shift ;;
    --seed) seed_given=1; args+=("$1" "${2:-}"); shift ;;
    --examples-dir) exe_dir="$2"; shift ;;
    --out-root) root="$2"; shift ;;
    --out|--out=*) polygrain_die "--out is set per example (<out-root>/<name>); use --out-root" ;;
    --threads) threads_given=1; args+=("$1" "$2"); shift ;;
    *) args+=("$1") ;;
  esac
  shift
done
((threads_given)) || args+=(--threads "$(nproc 2>/dev/null || echo 1)")
((seeds > 0 && seed_given)) && polygrain_die "--seeds N runs seeds 1..N; it cannot be combined with --seed"

# build_examples_against_stage: install polygrain (header-only: configuring is all its build does) into the stage
# prefix, then configure and build examples/ against it. Incremental: cmake --install copies only the headers that
# changed and keeps their time stamps, so an unchanged tree rebuilds no example.
build_examples_against_stage() {
  local lib_build=build/reproduce/polygrain examples_build=build/reproduce/examples
  local stage="$polygrain_root/build/reproduce/stage" started=$SECONDS
  polygrain_configure_build "$lib_build" -DPOLYGRAIN_BUILD_EXAMPLES=OFF -DPOLYGRAIN_BUILD_TESTS=OFF
  polygrain_log "installing polygrain into $stage"
  cmake --install "$lib_build" --prefix "$stage" >"$lib_build/install.log" ||
    polygrain_die "cmake --install $lib_build failed (see $lib_build/install.log)"
  # A header deleted or renamed in the tree must not linger in the stage, where it would hide a broken include.
  local stale
  mapfile -t stale < <(comm -23 <(find "$stage" -type f | LC_ALL=C sort) \
                                <(LC_ALL=C sort "$lib_build/install_manifest.txt"))
  if ((${#stale[@]} > 0)); then
    polygrain_log "removing ${#stale[@]} file(s) of an earlier install from the stage: ${stale[*]}"
    rm -f -- "${stale[@]}"
  fi
  polygrain_log "configuring $examples_build (examples/ against the stage, with find_package)"
  cmake -S examples -B "$examples_build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$stage" \
    -DPOLYGRAIN_NATIVE="${POLYGRAIN_NATIVE:-OFF}" ||
    polygrain_die "cmake configure of $examples_build failed"
  polygrain_log "building $examples_build with $polygrain_jobs jobs"
  cmake --build "$examples_build" -j"$polygrain_jobs" || polygrain_die "build of $examples_build failed"
  polygrain_log "polygrain installed and the examples built in $((SECONDS - started)) s"
  exe_dir="$examples_build"
}

if [[ -z "$exe_dir" ]]; then
  polygrain_setup
  build_examples_against_stage
fi

shopt -s nullglob
names=()
for src in examples/fig*.cpp examples/table*.cpp examples/biaxial_calibration.cpp examples/rate_check.cpp; do
  names+=("$(basename "$src" .cpp)")
done
shopt -u nullglob

# run_examples <root> <example args...>: every example into <root>/<name>/, its figure, then <root>/report.md.
# Appends what failed (<root>/<name>, or <root>/report.md) to the global `failed`.
run_examples() {
  local root="$1"
  shift
  local run_args=("$@") k=0 name exe outdir t0 rc script
  local started=$SECONDS failed_here=()
  mkdir -p "$root"
  for name in "${names[@]}"; do
    k=$((k + 1))
    exe="$exe_dir/$name"
    outdir="$root/$name"
    if [[ ! -x "$exe" ]]; then
      polygrain_log "error: $name: no executable $exe after the build"
      failed_here+=("$name")
      continue
    fi
    if ((resume)) && [[ -f "$outdir/summary.json" && -f "$outdir/$name.png" ]]; then
      polygrain_log "[$k/${#names[@]}] $name: kept from an earlier run (--resume)"
      continue
    fi
    polygrain_log "[$k/${#names[@]}] running $name ${run_args[*]} (into $outdir; $((SECONDS - started)) s so far)"
    t0=$SECONDS
    # What the report shows must come from this run, not from an earlier one (the campaign store stays).
    rm -f "$outdir/$name.png" "$outdir/summary.json" "$outdir/comparisons.tsv"
    # The defaults come first, so that the caller's --fidelity wins (the last occurrence of an option counts).
    rc=0
    "$exe" --fidelity quick --out "$outdir" "${run_args[@]}" </dev/null || rc=$?
    if ((rc != 0)); then
      polygrain_log "error: $name failed (exit code $rc); its partial output is in $outdir"
      failed_here+=("$name")
      continue
    fi
    script="examples/figures/$name.gp"
    if [[ -f "$script" ]]; then
      if ! gnuplot -e "outdir='$outdir'" "$script" </dev/null; then
        polygrain_log "error: $name: gnuplot $script failed"
        failed_here+=("$name")
        continue
      fi
      if [[ ! -f "$outdir/$name.png" ]]; then
        polygrain_log "error: $name: gnuplot $script wrote no $outdir/$name.png"
        failed_here+=("$name")
        continue
      fi
    fi
    polygrain_log "$name done in $((SECONDS - t0)) s"
  done
  # In an ensemble a seed's NaN (a fit with too few points in that sample) is its own MISS, and ensemble.sh leaves it
  # out of the mean and says so; the merged report still fails on a NaN mean.
  local allow="${POLYGRAIN_REPORT_ALLOW_NONFINITE:-0}"
  ((seeds > 0)) && allow=1
  POLYGRAIN_REPORT_ALLOW_NONFINITE="$allow" bash scripts/report.sh "$root" "${run_args[*]}" "${failed_here[@]}" ||
    failed_here+=("report.md")
  local f
  for f in "${failed_here[@]}"; do failed+=("$root/$f"); done
}

start=$SECONDS
failed=()
if ((seeds == 0)); then
  run_examples "$root" "${args[@]}"
else
  seed_roots=()
  for ((s = 1; s <= seeds; ++s)); do
    polygrain_log "seed $s of $seeds: into $root/seeds/seed$s ($((SECONDS - start)) s so far)"
    run_examples "$root/seeds/seed$s" "${args[@]}" --seed "$s"
    seed_roots+=("$root/seeds/seed$s")
  done
  if ((${#failed[@]} == 0)); then
    bash scripts/ensemble.sh "$root" "${seed_roots[@]}" || polygrain_die "the seeds could not be merged"
    bash scripts/report.sh "$root" "--seeds $seeds ${args[*]}" || polygrain_die "the ensemble report failed"
  fi
fi

if ((${#failed[@]} > 0)); then
  polygrain_die "${#failed[@]} failure(s): ${failed[*]} (see the messages above and each run's report.md)"
fi
polygrain_log "OK: ${#names[@]} examples in $((SECONDS - start)) s; see $root/report.md"
