#!/usr/bin/env bash
# Makes the README's pictures (docs/img/*.png) from the galleries and the README's example
# scene, small enough to sit in the repository. Output is deterministic, so an unchanged
# rendering gives unchanged files.
#   bash scripts/readme-images.sh [KYVADLO]     (default build/release/src/kyvadlo)
set -euo pipefail
cd "$(dirname "$0")/.."
k=${1:-build/release/src/kyvadlo}
[ -x "$k" ] || { echo "readme-images: '$k' is not an executable; build first (cmake --build --preset release)" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# The test suite's pinned fonts where the build has them, so other installed fonts never change
# the pictures.
fonts=$(dirname "$k")/../tests/fonts.conf
[ -f "$fonts" ] && export FONTCONFIG_FILE="$(cd "$(dirname "$fonts")" && pwd)/fonts.conf"

# The strip: three thesis figures, small.
"$k" render scenes/thesis/fig-4-1.toml scenes/thesis/fig-4-2.toml scenes/thesis/fig-5-1.toml \
    --format png --dpi 48 --lang en --quiet -o "$tmp/strip"
# The example of the README, at a size to read.
"$k" render docs/examples/first-figure.toml --format png --dpi 100 --lang en --quiet -o "$tmp/example"
# One frame of a teaching video: the batch comparison renders an animation's key frames (first,
# middle, last) as PNGs at dpi/144 of the video's size; writing them as "references" into an
# empty folder is how to get them without encoding the video. That run exits 1 by design.
rc=0
"$k" compare --scenes scenes/teaching/01-large-amplitude.toml --references "$tmp/frames" -o "$tmp/work" \
    --style dark --lang en --dpi 72 --update-references >/dev/null || rc=$?
[ "$rc" -eq 1 ] || { echo "readme-images: rendering the video's key frames failed (status $rc)" >&2; exit 1; }

mkdir -p docs/img
cp "$tmp"/strip/fig-4-1.png "$tmp"/strip/fig-4-2.png "$tmp"/strip/fig-5-1.png docs/img/
cp "$tmp/example/first-figure.png" docs/img/
# The middle key frame (the first is the title card).
middle=$(ls "$tmp"/frames/01-large-amplitude.frame-*.png | sort | sed -n 2p)
cp "$middle" docs/img/01-large-amplitude.png
echo "readme-images: wrote $(cd docs/img && echo *.png)"
