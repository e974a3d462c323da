#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer (gcc), run under xvfb-run.
# Any ASan/UBSan/LSan report fails its test (abort_on_error, halt_on_error). Only third-party leaks are
# suppressed, each with its reason, in tests/sanitizer/*.supp. The gl/gui tests and the app of this build keep Mesa's
# driver mapped until LeakSanitizer has scanned it (tests/sanitizer/keepmodulesloaded.cpp).
# Usage: scripts/sanitize.sh [ctest args...]   Environment: PALPATE_ASAN_BUILD_DIR (default build-asan);
# PALPATE_SANITIZE_LABELS (e.g. "unit|integration") builds and runs only the tests with those labels.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${PALPATE_ASAN_BUILD_DIR:-$here/build-asan}
# Debug (assertions on) at -O1 with line tables only: ASan's recommended optimisation, file:line in reports, and
# about half the compile time of RelWithDebInfo's -O2 -g.
labels=${PALPATE_SANITIZE_LABELS:-}
if [ -n "$labels" ]; then
  targets=""
  for dir in $(echo "$labels" | tr '|' ' '); do
    for src in "$here"/tests/"$dir"/tst_*.cpp; do targets="$targets $(basename "$src" .cpp)"; done
  done
  # The GUI tests start the app itself (tst_recovery kills it mid-session and restores), so it is built too.
  case "|$labels|" in *"|gui|"*) targets="$targets palpate" ;; esac
  export PALPATE_BUILD_TARGETS="$targets"
  set -- -L "$labels" "$@"
fi
"$here/scripts/setup.sh" "$build" -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O1 -g1" "-DCMAKE_C_FLAGS_DEBUG=-O1 -g1" \
  -DPALPATE_SANITIZE=ON -DPALPATE_WARNINGS_AS_ERRORS=ON
# Fast unwinding (the default): the slow unwinder deadlocks in libgcc when llvmpipe JIT-registers EH frames.
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0:suppressions="$here/tests/sanitizer/asan.supp"
export LSAN_OPTIONS=suppressions="$here/tests/sanitizer/lsan.supp":print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions="$here/tests/sanitizer/ubsan.supp"
cd "$build"
# --repeat until-pass:2: LeakSanitizer's own tracer has once crashed at exit ("Tracer caught signal 11", inside
# LSan's stop-the-world, in ~1 of 80 runs of a gui test; never reproduced on a rerun). A second try keeps that
# sanitizer bug from failing CI; a real ASan/UBSan/LSan report is deterministic and fails both tries, and the
# first try's output is printed either way.
# -noreset: see test.sh (a test connecting while Xvfb resets after its last client left is refused).
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --output-on-failure --no-tests=error --repeat until-pass:2 --parallel "$(nproc)" "$@"
