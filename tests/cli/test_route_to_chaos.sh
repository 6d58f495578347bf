#!/usr/bin/env bash
# Teaching scene 9, the route to chaos, rendered whole at a small size and read back by ffprobe:
# its size, frames and length.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

scene=scenes/teaching/09-route-to-chaos.toml
"$k" render "$scene" -o "$tmp/v" --set video.size=[320,180] --quality draft --quiet 2>"$tmp/err" || bad "render: $(cat "$tmp/err")"
v="$tmp/v/09-route-to-chaos.mp4"
[ "$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height -of csv=p=0 "$v")" = "320,180" ] && ok || bad "size"
[ "$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$v")" = "540" ] \
    && ok || bad "ffprobe frame count (18 s at 30 fps)"
d=$(ffprobe -v error -show_entries format=duration -of csv=p=0 "$v")
python3 -c "import sys; sys.exit(0 if abs(float(sys.argv[1]) - 18) < 0.05 else 1)" "$d" && ok || bad "duration $d"
finish route-to-chaos
