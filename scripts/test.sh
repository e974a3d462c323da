#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One command: install what is missing, build in Release with warnings as errors, run every test under a
# virtual X display (Mesa llvmpipe). Exits non-zero if anything fails or if no test ran.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${PALPATE_BUILD_DIR:-$here/build}
"$here/scripts/setup.sh" "$build" -DPALPATE_WARNINGS_AS_ERRORS=ON
cd "$build"
# -noreset: by default Xvfb resets whenever its last client disconnects, and a test that connects during that
# reset is refused ("could not connect to display"). With two tests starting and ending in parallel that window
# is hit now and then: CI lost tst_deformfiles to it once; 300 rounds of paired connections here failed 1-2 times
# per run without -noreset and never with it.
xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
  ctest --output-on-failure --no-tests=error --parallel "$(nproc)" "$@"
