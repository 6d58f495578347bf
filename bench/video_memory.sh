#!/usr/bin/env bash
# Peak memory (maximum resident set size) of whole `kyvadlo render` processes at 1080p60, final
# quality, for a short and a long render of the same scene: memory must not grow with length.
#   bash bench/video_memory.sh [SCENE] [SHORT_S] [LONG_S]   (default scene 1, 10 s and 600 s)
set -euo pipefail
cd "$(dirname "$0")/.."
scene=${1:-scenes/teaching/01-large-amplitude.toml}
k=build/release/src/kyvadlo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| scene | length | frames/s | peak RSS (MB) |"
echo "|---|---|---|---|"
for s in "${2:-10}" "${3:-600}"; do
    sed -e 's/^size = .*/size = [1920, 1080]/' -e 's/^fps = .*/fps = 60/' -e "s/^duration = .*/duration = \"${s}s\"/" \
        "$scene" >"$tmp/m.toml"
    /usr/bin/time -f "%e %M" -o "$tmp/time" "$k" render "$tmp/m.toml" -o "$tmp" --quiet
    read -r wall kb <"$tmp/time"
    echo "| $(basename "$scene" .toml) | ${s} s | $(echo "$s * 60 / $wall" | bc -l | xargs printf '%.1f') | $(echo "$kb / 1024" | bc -l | xargs printf '%.0f') |"
done
