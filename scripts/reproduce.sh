#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The README's main command: installs what is missing (scripts/setup.sh), builds the examples in Release
# (build/release), runs every figure and table example (examples/fig*.cpp, examples/table*.cpp) into
# out/<name>/, renders examples/figures/<name>.gp with gnuplot where it exists, and writes out/index.md.
# Extra arguments go to every example, e.g. `bash scripts/reproduce.sh --fidelity paper` (hours) or `--seed 7`
# (not --out: the outputs must stay where gnuplot and out/index.md look for them).
set -euo pipefail

# shellcheck source=scripts/setup.sh
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
for arg in "$@"; do
  [[ "$arg" != --out* ]] || polygrain_die "--out is set per example (out/<name>); pass --fidelity or --seed only"
done
polygrain_setup

build=build/release
polygrain_configure_build "$build" -DPOLYGRAIN_BUILD_EXAMPLES=ON -DPOLYGRAIN_BUILD_TESTS=OFF

shopt -s nullglob
names=()
for src in examples/fig*.cpp examples/table*.cpp; do
  names+=("$(basename "$src" .cpp)")
done
shopt -u nullglob

mkdir -p out
start=$SECONDS
failed=()
for name in "${names[@]}"; do
  exe="$build/examples/$name"
  outdir="out/$name"
  if [[ ! -x "$exe" ]]; then
    polygrain_log "error: $name: no executable $exe after the build"
    failed+=("$name")
    continue
  fi
  polygrain_log "running $name${*:+ $*} (into $outdir)"
  t0=$SECONDS
  # What out/index.md shows must come from this run, not from an earlier one (other files, such as checkpoints
  # of a long paper run, stay).
  rm -f "$outdir/$name.png" "$outdir/summary.json"
  # The defaults come first, so that the caller's --fidelity/--out win (the last occurrence of an option counts).
  rc=0
  "$exe" --fidelity quick --out "$outdir" "$@" </dev/null || rc=$?
  if ((rc != 0)); then
    polygrain_log "error: $name failed (exit code $rc); its partial output is in $outdir"
    failed+=("$name")
    continue
  fi
  script="examples/figures/$name.gp"
  if [[ -f "$script" ]]; then
    if ! gnuplot -e "outdir='$outdir'" "$script" </dev/null; then
      polygrain_log "error: $name: gnuplot $script failed"
      failed+=("$name")
      continue
    fi
    if [[ ! -f "$outdir/$name.png" ]]; then
      polygrain_log "error: $name: gnuplot $script wrote no $outdir/$name.png"
      failed+=("$name")
      continue
    fi
  fi
  polygrain_log "$name done in $((SECONDS - t0)) s"
done

# out/index.md: one section per example, with its figure and its summary.json (links relative to out/).
{
  echo "# polygrain: reproduced figures and tables"
  echo
  echo "Written by \`bash scripts/reproduce.sh${*:+ $*}\` on $(date -u '+%Y-%m-%d %H:%M UTC')" \
    "from commit $(git describe --always --dirty 2>/dev/null || echo unknown)."
  echo
  if ((${#names[@]} == 0)); then
    echo "No figure examples exist yet (examples/fig*.cpp, examples/table*.cpp)."
  fi
  for name in "${names[@]}"; do
    echo "## $name"
    echo
    if [[ " ${failed[*]} " == *" $name "* ]]; then
      echo "**FAILED** — see the messages of scripts/reproduce.sh."
      echo
    fi
    if [[ -f "out/$name/$name.png" ]]; then
      echo "![$name]($name/$name.png)"
    elif [[ -f "examples/figures/$name.gp" ]]; then
      echo "No figure: $name.png was not rendered."
    else
      echo "No figure script (examples/figures/$name.gp)."
    fi
    echo
    if [[ -f "out/$name/summary.json" ]]; then
      echo "Summary: [$name/summary.json]($name/summary.json)"
    else
      echo "No summary.json."
    fi
    echo
  done
} >out/index.md

if ((${#failed[@]} > 0)); then
  polygrain_die "${#failed[@]} of ${#names[@]} examples failed: ${failed[*]} (see out/index.md)"
fi
polygrain_log "OK: ${#names[@]} examples in $((SECONDS - start)) s; see out/index.md"
