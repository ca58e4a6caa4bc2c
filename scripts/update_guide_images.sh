#!/usr/bin/env bash
# Copies the screenshots the GUI tests take (build/tests/gui/screenshots,
# after `ctest --test-dir build -L gui`) that docs/user-guide.md shows into
# docs/images/, so that the guide shows the console as it is.
#   scripts/update_guide_images.sh [BUILD_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
shots="${1:-$root/build}/tests/gui/screenshots"
missing=0
for name in $(grep -o 'images/[a-z0-9_]*\.png' "$root/docs/user-guide.md" | sort -u); do
  file="$(basename "$name")"
  if [[ -f "$shots/$file" ]]; then
    cp "$shots/$file" "$root/docs/images/$file"
  else
    echo "update_guide_images: $shots/$file is missing (run the GUI tests first)" >&2
    missing=1
  fi
done
exit "$missing"
