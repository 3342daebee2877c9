#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's test command: installs what is missing (scripts/setup.sh), then builds polygrain in Release and
# runs the whole ctest suite twice, as C++17 (build/cxx17) and as C++20 (build/cxx20). Stops at the first error.
# Extra arguments go to ctest, e.g. `bash scripts/test.sh -R geometry`.
set -euo pipefail

# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
polygrain_setup

start=$SECONDS
summary=()
for std in 17 20; do
  dir="build/cxx$std"
  polygrain_configure_build "$dir" -DCMAKE_CXX_STANDARD="$std"
  polygrain_log "running the tests of $dir"
  log="$dir/ctest.log"
  ctest --test-dir "$dir" --output-on-failure --no-tests=error -j2 "$@" 2>&1 | tee "$log" ||
    polygrain_die "tests failed in C++$std ($dir; log: $log)"
  # ctest's own tally line: "100% tests passed, 0 tests failed out of 57"
  total="$(sed -n 's/.*tests failed out of \([0-9]*\).*/\1/p' "$log" | tail -n 1)"
  summary+=("C++$std ${total:-?}/${total:-?} passed")
done
joined="$(printf '%s, ' "${summary[@]}")"
polygrain_log "OK: ${joined%, } ($((SECONDS - start)) s; build/cxx17, build/cxx20)"
