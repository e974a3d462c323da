#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# One command: install what is missing, build in Release, open Palpate on its built-in phantom (or on FILE).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
"$here/scripts/setup.sh" "$here/build"
exec "$here/build/app/palpate" "$@"
