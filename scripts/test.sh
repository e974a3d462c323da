#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One command: install what is missing, build in Release with warnings as errors, run every test under a
# virtual X display (Mesa llvmpipe). Exits non-zero if anything fails or if no test ran.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
build=${PALPATE_BUILD_DIR:-$here/build}
"$here/scripts/setup.sh" "$build" -DPALPATE_WARNINGS_AS_ERRORS=ON
cd "$build"
xvfb-run -a -s "-screen 0 1280x1024x24" \
  ctest --output-on-failure --no-tests=error --parallel "$(nproc)" "$@"
