#!/usr/bin/env bash
# Regenerates the pictures in docs/images/ (README, "Rendering") with the commands a user runs:
# the resting erythrocyte of protocols/scenes/erythrocyte_static.toml in the 3d, xy and xz views.
# Usage: bash scripts/render_docs_images.sh [path/to/vekta]   (default: build/vekta)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
vekta=${1:-$root/build/vekta}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$root/docs/images"
"$vekta" simulate "$root/protocols/scenes/erythrocyte_static.toml" -o "$tmp/rbc.h5" --quiet
for view in 3d xy xz; do
  "$vekta" render "$tmp/rbc.h5" --view "$view" --size 800x800 \
    -o "$root/docs/images/erythrocyte_$view.png"
  echo "docs/images/erythrocyte_$view.png"
done
