#!/usr/bin/env bash
# Smoke run of every libFuzzer target for about 30 s each (scripts/test calls this); the long
# runs are scripts/fuzz. Needs clang-14 and libclang-rt-14-dev.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# A fixed seed and an empty corpus: the same exploration on every machine, so a CI failure is
# a regression of the code, not the luck of the draw (new ground is for scripts/fuzz).
corpus="$(mktemp -d)"
trap 'rm -rf "$corpus"' EXIT
MESHWIRE_FUZZ_SEED="${MESHWIRE_FUZZ_SEED:-1}" MESHWIRE_FUZZ_CORPUS="$corpus" \
  "$root/scripts/fuzz" "${MESHWIRE_FUZZ_SMOKE_SECONDS:-30}"
