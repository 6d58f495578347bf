#!/usr/bin/env bash
# The file sizes of the eight teaching scenes at 480p (854x480, the scenes' own frame rate and
# length, final quality) as MP4, GIF, lossy and lossless WebP: a Markdown table on stdout.
# KYVADLO=build/ci/src/kyvadlo bash bench/animation_sizes.sh
set -euo pipefail
k=${KYVADLO:-build/ci/src/kyvadlo}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| scene | frames | MP4 (kB) | GIF (kB) | WebP lossy (kB) | WebP lossless (kB) |"
echo "|---|---:|---:|---:|---:|---:|"
for f in scenes/teaching/*.toml; do
    name=$(basename "$f" .toml)
    size() { stat -c %s "$1" | awk '{printf "%.0f", $1 / 1000}'; }
    "$k" render "$f" -o "$tmp/mp4" --set 'video.size=[854, 480]' --format mp4 --quiet
    "$k" render "$f" -o "$tmp/gif" --set 'video.size=[854, 480]' --format gif --quiet
    "$k" render "$f" -o "$tmp/lossy" --set 'video.size=[854, 480]' --set 'video.webp="lossy"' --format webp --quiet
    "$k" render "$f" -o "$tmp/lossless" --set 'video.size=[854, 480]' --format webp --quiet
    frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/mp4/$name.mp4")
    echo "| $name | $frames | $(size "$tmp/mp4/$name.mp4") | $(size "$tmp/gif/$name.gif") | $(size "$tmp/lossy/$name.webp") | $(size "$tmp/lossless/$name.webp") |"
done
