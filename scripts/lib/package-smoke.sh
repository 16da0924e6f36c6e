#!/usr/bin/env bash
# The installed package without the checkout: builds the .deb, unpacks it into a scratch root
# (dpkg-deb -x), hides the checkout and build tree behind empty mounts, and runs the installed
# meshwire-cli (the launcher and the full binary it execs), the Python module (from the scratch
# root) and meshwire --screenshot (Xvfb).
source "$(dirname "$0")/common.sh"
deb=$("$MESHWIRE_ROOT/scripts/package")
scratch=$(mktemp -d /tmp/meshwire-package.XXXXXX)
trap 'rm -rf "$scratch"' EXIT
root="$scratch/root"
dpkg-deb -x "$deb" "$root"
dpkg-deb -f "$deb" Depends | grep -q -- '-dev' && { meshwire_log "package depends on -dev packages"; exit 1; }
meshwire_log "unpacked $(basename "$deb") into $root"

if ! unshare --mount true 2>/dev/null; then
  meshwire_log "hiding the checkout needs a private mount namespace (unshare --mount, as root)"
  exit 1
fi
# A private mount namespace: the checkout (and the build tree inside it, or elsewhere) become
# empty directories for the commands below only.
unshare --mount env ROOT="$root" WORK="$scratch" CHECKOUT="$MESHWIRE_ROOT" BUILD="$MESHWIRE_BUILD" \
  bash -euo pipefail -c '
  mount -t tmpfs none "$CHECKOUT"
  [ -d "$BUILD" ] && mount -t tmpfs none "$BUILD"
  [ -z "$(ls -A "$CHECKOUT")" ] || { echo "checkout still visible"; exit 1; }
  cd "$WORK"
  cli="$ROOT/usr/bin/meshwire-cli"
  "$cli" --version | grep -q "^meshwire-cli "
  # bin/meshwire-cli is the VTK-free launcher; it execs lib/meshwire/meshwire-cli-full for
  # everything but `info` on the native formats, so both must be installed and find each other.
  [ -x "$ROOT/usr/lib/meshwire/meshwire-cli-full" ]
  if ldd "$cli" | grep libvtk; then echo "the installed launcher loads VTK"; exit 1; fi
  "$cli" --help | grep -q "^  trace "
  "$cli" sample crease-block -o block.off --resolution 8 >/dev/null
  "$cli" info block.off | /usr/bin/python3 -c "import json, sys; j = json.load(sys.stdin); assert j[\"vertices\"] > 0, j"
  "$cli" trace block.off --seeds 0,40 -o feature.vtp | /usr/bin/python3 -c "import json, sys; j = json.load(sys.stdin); assert j[\"length\"] > 0, j"
  "$cli" measure block.off feature.vtp >/dev/null
  [ -s "$ROOT/usr/share/man/man1/meshwire-cli.1.gz" ]
  grep -q "^Exec=meshwire " "$ROOT/usr/share/applications/meshwire.desktop"
  # The MIME types compile, as the shared-mime-info trigger does on install.
  cp -r "$ROOT/usr/share/mime" mime && update-mime-database mime 2>/dev/null
  grep -q "model/x-off:\*\.off" mime/globs2 && grep -q "model/x-ply:\*\.ply" mime/globs2
  PYTHONPATH="$ROOT/usr/lib/python3/dist-packages" /usr/bin/python3 - "$ROOT" <<PY
import os, sys
import meshwire
root = os.path.realpath(sys.argv[1])
assert os.path.realpath(meshwire.__file__).startswith(root + os.sep), meshwire.__file__
features = meshwire.trace("block.off", [[0, 40]])
assert meshwire.vertex_paths(features)[0][0] == 0
print("python module from", os.path.dirname(meshwire.__file__))
PY
  xvfb-run -a -s "-screen 0 1024x768x24" "$ROOT/usr/bin/meshwire" --screenshot shot.png
  [ -s shot.png ]
'
meshwire_log "package smoke test passed"
