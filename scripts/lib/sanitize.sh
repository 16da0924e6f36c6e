#!/usr/bin/env bash
# AddressSanitizer + UndefinedBehaviorSanitizer build of the core, vtkfilters, CLI and
# robustness tests, run under ctest; any sanitizer report fails the run. scripts/test
# calls this. RelWithDebInfo at -O1 keeps the build and the tests fast enough for CI.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="${MESHWIRE_ASAN_BUILD:-$root/build-asan}"
log() { printf '[meshwire] %s\n' "$*" >&2; }
start=$(date +%s)
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -g1" \
    -DMESHWIRE_SANITIZE=ON -DMESHWIRE_BUILD_GUI=OFF >/dev/null
fi
# Every test executable of this configuration (no GUI): core, quality, vtkfilters, CLI.
targets=$(ninja -C "$build" -t targets all | sed -n 's/^\(meshwire_tests_[a-z_]*\): phony$/\1/p')
target_args=()
for t in $targets meshwire-cli; do target_args+=(--target "$t"); done
cmake --build "$build" -j "$(nproc)" "${target_args[@]}"
log "sanitizer build: $(( $(date +%s) - start )) s"
export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:abort_on_error=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/tests/sanitizer/lsan.supp:print_suppressions=0"
cd "$build"
# Each test process inherits the options; a report aborts it, so ctest sees the failure.
ctest --output-on-failure -j "$(nproc)" --timeout 900 -LE gui
log "sanitizer build + tests: $(( $(date +%s) - start )) s"
