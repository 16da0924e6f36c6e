# Shared by scripts/run, scripts/test, scripts/bench: install the pinned Debian packages
# (scripts/packages.txt) that are missing, then configure and build incrementally.
set -euo pipefail

MESHWIRE_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
MESHWIRE_BUILD="${MESHWIRE_BUILD:-$MESHWIRE_ROOT/build}"

meshwire_log() { printf '[meshwire] %s\n' "$*" >&2; }

# Installs every package of scripts/packages.txt that dpkg does not report as installed.
meshwire_install_packages() {
  local wanted missing=()
  wanted=$(grep -Ev '^\s*(#|$)' "$MESHWIRE_ROOT/scripts/packages.txt")
  for pkg in $wanted; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    meshwire_log "missing Debian packages: ${missing[*]} (run as root to install them)"
    return 1
  fi
  meshwire_log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Configures (once) and builds the given targets, or everything.
meshwire_build() {
  local jobs
  jobs=$(nproc)
  if [ ! -f "$MESHWIRE_BUILD/build.ninja" ]; then
    cmake -S "$MESHWIRE_ROOT" -B "$MESHWIRE_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release \
      "${MESHWIRE_CMAKE_ARGS[@]}" >/dev/null
  fi
  if [ $# -gt 0 ]; then
    local targets=()
    for t in "$@"; do targets+=(--target "$t"); done
    cmake --build "$MESHWIRE_BUILD" -j "$jobs" "${targets[@]}"
  else
    cmake --build "$MESHWIRE_BUILD" -j "$jobs"
  fi
}
MESHWIRE_CMAKE_ARGS=()
