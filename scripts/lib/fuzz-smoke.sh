#!/usr/bin/env bash
# Smoke run of every libFuzzer target for about 30 s each (scripts/test calls this); the long
# runs are scripts/fuzz. Needs clang-14 and libclang-rt-14-dev.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
exec "$root/scripts/fuzz" "${MESHWIRE_FUZZ_SMOKE_SECONDS:-30}"
