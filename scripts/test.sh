#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One command: install what is missing, build in Release with warnings as errors, run every test under a
# virtual X display (Mesa llvmpipe). Exits non-zero if anything fails, if no test ran, or if any test skipped
# (PALPATE_ALLOW_SKIPS=1 allows skips).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${PALPATE_BUILD_DIR:-$here/build}
"$here/scripts/setup.sh" "$build" -DPALPATE_WARNINGS_AS_ERRORS=ON
cd "$build"
# -noreset: by default Xvfb resets whenever its last client disconnects, and a test that connects during that
# reset is refused ("could not connect to display"). With two tests starting and ending in parallel that window
# is hit now and then: CI lost tst_deformfiles to it once; 300 rounds of paired connections here failed 1-2 times
# per run without -noreset and never with it.
log=$build/ctest-last.log
status=0
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --output-on-failure --no-tests=error --parallel "$(nproc)" "$@" 2>&1 | tee "$log" || status=$?
[ "$status" -eq 0 ] || exit "$status"
# The set-up above installs every tool and data package the tests use, so here a skip means something is missing
# or broken: it fails the run. PALPATE_ALLOW_SKIPS=1 relaxes that for a machine without them (skips still listed).
if grep -q '(Skipped)' "$log"; then
  echo "test.sh: tests skipped (see 'The following tests did not run' above and each test's SKIP lines)." >&2
  if [ "${PALPATE_ALLOW_SKIPS:-0}" != 1 ]; then
    echo "test.sh: a skip is a failure here; set PALPATE_ALLOW_SKIPS=1 to allow skips." >&2
    exit 1
  fi
fi
