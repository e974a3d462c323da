#!/bin/bash
# SPDX-License-Identifier: MIT
# The README's palpation pictures (docs/palpation-*.png), made by the strokes command from docs/strokes/*.json: the
# phantom seen from the front (its left side's profile), the mricron ch2 MRI from the left (its back's profile).
# Usage: scripts/palpation-pictures.sh [BUILD_DIR]  (needs an X display or xvfb-run, and mricron-data for ch2)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
app=${1:-$root/build}/app/palpate
ch2=/usr/share/mricron/templates/ch2.nii.gz
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
picture() { # subject-file view name [strokes]
    local file=$1 view=$2 name=$3 strokes=${4:-}
    if [ -z "$strokes" ]; then
        "$app" $file --render "$root/docs/palpation-$name.png" --view "$view" --size 320x320
    else
        "$app" $file --strokes "$strokes" --save-deformation "$out/$name.nrrd" \
            --render "$root/docs/palpation-$name.png" --view "$view" --size 320x320
    fi
}
picture "" anterior phantom-before
picture "" anterior phantom-grab "$root/docs/strokes/phantom-grab.json"
picture "" anterior phantom-push "$root/docs/strokes/phantom-push.json"
picture "$ch2" left ch2-before
picture "$ch2" left ch2-grab "$root/docs/strokes/ch2-grab.json"
picture "$ch2" left ch2-push "$root/docs/strokes/ch2-push.json"
