#!/usr/bin/env bash
# The video benchmark: teaching scene 1 at 1080p60 through kyvadlo's pipeline (final and draft)
# against the encoder-only ceiling, and as whole processes against matplotlib's FuncAnimation
# (bench/matplotlib_anim.py, where Debian's python3-matplotlib and ffmpeg are installed).
#   bash bench/video.sh [SECONDS]      (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
s=${1:-5}
k=build/release/src/kyvadlo
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$k" bench video --seconds "$s"
sed -e 's/^size = .*/size = [1920, 1080]/' -e 's/^fps = .*/fps = 60/' -e "s/^duration = .*/duration = \"${s}s\"/" \
    scenes/teaching/01-large-amplitude.toml >"$tmp/scene1.toml"
frames=$(echo "$s * 60" | bc)
for q in final draft; do
    start=$(date +%s.%N)
    "$k" render "$tmp/scene1.toml" -o "$tmp" --quality "$q" --quiet
    end=$(date +%s.%N)
    echo "kyvadlo render, whole process ($q): $(echo "$frames / ($end - $start)" | bc -l | xargs printf '%.1f') frames/s"
done
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
    for preset in "veryfast 20" "ultrafast 28"; do
        set -- $preset
        start=$(date +%s.%N)
        /usr/bin/python3 bench/matplotlib_anim.py "$tmp/mpl.mp4" "$s" "$1" "$2" >/dev/null
        end=$(date +%s.%N)
        echo "matplotlib FuncAnimation, whole process ($1, CRF $2): $(echo "$frames / ($end - $start)" | bc -l | xargs printf '%.1f') frames/s"
    done
fi
