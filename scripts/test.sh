#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's test command: installs what is missing (scripts/setup.sh), then builds polygrain in Release and
# runs the whole ctest suite twice, as C++17 (build/cxx17) and as C++20 (build/cxx20). Stops at the first error.
#
#   bash scripts/test.sh [ctest args]             the two standard builds, e.g. `bash scripts/test.sh -R geometry`
#   bash scripts/test.sh --sanitize [ctest args]  instead: C++17 tests (no examples) under AddressSanitizer,
#                                                 LeakSanitizer and UndefinedBehaviorSanitizer (build/asan), with
#                                                 the sanitizers' default options; any report fails the run
set -euo pipefail

sanitize=0
if [[ "${1:-}" == --sanitize ]]; then
  sanitize=1
  shift
fi

# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
# The tests also read the VTK output back with VTK itself (tests/vtk): Debian's python3-vtk9, a test-only package
# (51.7 MB to download, 250 MB installed, ~13 s to install), so it is added here and not in setup.sh, which
# scripts/reproduce.sh shares.
polygrain_packages+=(python3-vtk9)
# The MPI executor's tests (campaign.mpi: mpiexec -n 2 and -n 3) need Open MPI; without it they are skipped with a
# line in the configure output, and everything else is tested.
polygrain_packages+=(libopenmpi-dev openmpi-bin)
polygrain_setup

start=$SECONDS
summary=()
# run_suite <build dir> <label> <cmake -D options...>: configure, build, run ctest with the caller's arguments.
run_suite() {
  local dir="$1" label="$2"
  shift 2
  polygrain_configure_build "$dir" "$@"
  polygrain_log "running the tests of $dir"
  local log="$dir/ctest.log"
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -j2 "${ctest_args[@]}" 2>&1 | tee "$log" ||
    polygrain_die "tests failed in $label ($dir; log: $log)"
  # ctest's own tally line: "100% tests passed, 0 tests failed out of 57"
  local total
  total="$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$log" | tail -n 1)"
  summary+=("$label ${total:-?}/${total:-?} passed")
}
ctest_args=("$@")

if ((sanitize)); then
  # -O1 keeps the run affordable and the reports readable; assertions stay on (no NDEBUG). Any UB report aborts
  # (-fno-sanitize-recover), AddressSanitizer aborts on its first report and LeakSanitizer runs at exit.
  flags="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined"
  export UBSAN_OPTIONS="print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
  run_suite build/asan "C++17 ASan+UBSan" -DCMAKE_CXX_STANDARD=17 -DPOLYGRAIN_BUILD_EXAMPLES=OFF \
    -DCMAKE_CXX_FLAGS_RELEASE="$flags" -DCMAKE_EXE_LINKER_FLAGS_RELEASE="-fsanitize=address,undefined"
else
  for std in 17 20; do
    run_suite "build/cxx$std" "C++$std" -DCMAKE_CXX_STANDARD="$std"
  done
fi
joined="$(printf '%s, ' "${summary[@]}")"
dirs="build/cxx17, build/cxx20"
((sanitize)) && dirs="build/asan"
polygrain_log "OK: ${joined%, } ($((SECONDS - start)) s; $dirs)"
