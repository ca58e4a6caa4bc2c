#!/usr/bin/env bash
# Reproduces resources/models/classmate_detector.onnx (docs/perception.md):
# installs PyTorch from Debian if missing, builds `classmate`, writes the
# training frames (200 generated rooms, seeds 1000..1199, 20 frames each)
# and the validation frames (20 rooms, seeds 500000..500019), and trains.
#   scripts/train_detector.sh [OUT_DIR]   (default: resources/models)
# On this 2-core machine: ~1 minute of data, ~30 of training.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(dirname "$here")"
out="${1:-$repo/resources/models}"
bash "$here/setup.sh"
bash "$here/setup.sh" "$here/training-packages.txt"
bash "$here/build.sh" >/dev/null
build="${BUILD_DIR:-$repo/build}"
work="$(mktemp -d -t classmate-detector.XXXXXX)"
trap 'rm -rf "$work"' EXIT
"$build/cli/classmate" dataset detection --rooms 200 --frames 20 --seed 1000 --out "$work/train"
"$build/cli/classmate" dataset detection --rooms 20 --frames 20 --seed 500000 --out "$work/val"
mkdir -p "$out"
/usr/bin/python3 "$repo/tools/detector/train.py" --train "$work/train" --val "$work/val" \
  --out "$out/classmate_detector.onnx" --epochs 16 --seed 1
