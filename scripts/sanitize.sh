#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# The whole test suite built with AddressSanitizer + UndefinedBehaviorSanitizer, run under xvfb-run.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${PALPATE_ASAN_BUILD_DIR:-$here/build-asan}
"$here/scripts/setup.sh" "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPALPATE_SANITIZE=ON -DPALPATE_WARNINGS_AS_ERRORS=ON
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:suppressions="$here/tests/sanitizer/asan.supp"
export LSAN_OPTIONS=suppressions="$here/tests/sanitizer/lsan.supp":print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions="$here/tests/sanitizer/ubsan.supp"
cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24" ctest --output-on-failure --no-tests=error --parallel "$(nproc)" "$@"
