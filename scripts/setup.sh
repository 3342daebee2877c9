# SPDX-License-Identifier: MIT
# shellcheck shell=bash
# Shared set-up of scripts/test.sh and scripts/reproduce.sh (sourced, not run): go to the repository root and
# install the Debian 12 packages polygrain needs, but only those that are missing, without any prompt.
# POLYGRAIN_SKIP_SETUP=1 skips the installation (for machines where the tools come from elsewhere).

polygrain_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$polygrain_root" || exit 1

# cmake ≥ 3.21, g++ with C++17/20, Eigen 3.4, Boost.Geometry (header-only Boost), Catch2 2.13 and gnuplot for
# the figures: all in Debian 12's archive.
polygrain_packages=(cmake g++ libeigen3-dev libboost-dev catch2 gnuplot-nox)

polygrain_log() { printf '[%s] %s\n' "$(basename "$0")" "$*" >&2; }
polygrain_die() {
  polygrain_log "error: $*"
  exit 1
}

# The packages of polygrain_packages that dpkg does not report as installed.
polygrain_missing_packages() {
  local p
  for p in "${polygrain_packages[@]}"; do
    if [[ "$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null)" != installed ]]; then
      printf '%s\n' "$p"
    fi
  done
}

polygrain_setup() {
  if [[ "${POLYGRAIN_SKIP_SETUP:-0}" == 1 ]]; then
    polygrain_log "POLYGRAIN_SKIP_SETUP=1: not checking the Debian packages"
    return 0
  fi
  if ! command -v dpkg-query >/dev/null 2>&1; then
    polygrain_log "warning: no dpkg-query (not Debian?): install ${polygrain_packages[*]} yourself"
    return 0
  fi
  local missing
  mapfile -t missing < <(polygrain_missing_packages)
  if ((${#missing[@]} == 0)); then
    return 0
  fi
  polygrain_log "installing the missing packages: ${missing[*]}"
  local -a as_root=()
  if [[ "$(id -u)" != 0 ]]; then
    command -v sudo >/dev/null 2>&1 ||
      polygrain_die "not root and no sudo: run as root, or install ${missing[*]} yourself"
    as_root=(sudo)
    # Without a terminal (CI) sudo must not wait for a password that nobody can type.
    [[ -t 0 ]] || as_root+=(-n)
  fi
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q ||
    polygrain_die "apt-get update failed (is Debian's package archive reachable?)"
  "${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}" \
    </dev/null || polygrain_die "apt-get install ${missing[*]} failed"
  mapfile -t missing < <(polygrain_missing_packages)
  ((${#missing[@]} == 0)) || polygrain_die "still missing after apt-get install: ${missing[*]}"
}

# Parallel build jobs: every core.
polygrain_jobs="$(nproc 2>/dev/null || echo 2)"

# polygrain_configure_build <build dir> <cmake -D options...>: configure (fast once the cache exists), then build incrementally.
polygrain_configure_build() {
  local dir="$1"
  shift
  polygrain_log "configuring $dir"
  cmake -S "$polygrain_root" -B "$dir" -DCMAKE_BUILD_TYPE=Release "$@" || polygrain_die "cmake configure of $dir failed"
  polygrain_log "building $dir with $polygrain_jobs jobs"
  cmake --build "$dir" -j"$polygrain_jobs" || polygrain_die "build of $dir failed"
}
