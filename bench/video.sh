#!/usr/bin/env bash
# The video benchmark: teaching scenes 1 and 6 at 1080p60 through kyvadlo's pipeline (final
# and draft) against the encoder-only ceiling (9 runs; the ratio is the median over the runs of
# the final pipeline and the ceiling measured back to back), then scene 1 as whole processes
# against matplotlib's FuncAnimation (bench/matplotlib_anim.py, where Debian's
# python3-matplotlib and ffmpeg are installed), medians of 3.
#   bash bench/video.sh [SECONDS]      (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
s=${1:-5}
k=build/release/src/kyvadlo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$k" bench video --seconds "$s" --repeat 9
echo
sed -e 's/^size = .*/size = [1920, 1080]/' -e 's/^fps = .*/fps = 60/' -e "s/^duration = .*/duration = \"${s}s\"/" \
    scenes/teaching/01-large-amplitude.toml >"$tmp/scene1.toml"
frames=$(echo "$s * 60" | bc)
median_fps() {  # command...: frames/s of the median of 3 whole-process runs
    local runs=()
    for _ in 1 2 3; do
        local start end
        start=${EPOCHREALTIME/,/.}
        "$@" >/dev/null
        end=${EPOCHREALTIME/,/.}
        runs+=("$(echo "$frames / ($end - $start)" | bc -l)")
    done
    printf '%s\n' "${runs[@]}" | sort -g | sed -n 2p | xargs printf '%.1f'
}
echo "| whole process, scene 1, 1080p60, ${s} s | frames/s |"
echo "|---|---|"
echo "| kyvadlo render (final: CRF 20, veryfast) | $(median_fps "$k" render "$tmp/scene1.toml" -o "$tmp" --quiet) |"
echo "| kyvadlo render (draft: CRF 28, ultrafast) | $(median_fps "$k" render "$tmp/scene1.toml" -o "$tmp" --quiet --quality draft) |"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    echo "| matplotlib FuncAnimation (CRF 20, veryfast) | $(median_fps /usr/bin/python3 bench/matplotlib_anim.py "$tmp/mpl.mp4" "$s" veryfast 20) |"
    echo "| matplotlib FuncAnimation (CRF 28, ultrafast) | $(median_fps /usr/bin/python3 bench/matplotlib_anim.py "$tmp/mpl.mp4" "$s" ultrafast 28) |"
fi
