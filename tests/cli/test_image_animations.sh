#!/usr/bin/env bash
# GIF and animated WebP from the command line: render writes them (from the scene's [video]
# format, --format, with --set video.size), the same bytes for any --threads; shards merged
# give one render's bytes; figures refuse them with exit 2; a GIF above 50 frames/s is refused.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf '[scene]\nstyle = "test"\n[video]\nsize = [160, 96]\nfps = 20\nduration = "1.5s"\n[model]\nkind = "double"\n[[panel]]\nkind = "double-pendulum"\nstarts = [["120deg", 0, "-30deg", 0]]\ntrail = "0.5s"\n' >"$tmp/small.toml"
for f in gif webp; do
    "$k" render "$tmp/small.toml" -o "$tmp/one-$f" --format $f --threads 1 --quiet || bad "render --format $f"
    "$k" render "$tmp/small.toml" -o "$tmp/three-$f" --format $f --threads 3 --quiet || bad "render --format $f --threads 3"
    cmp -s "$tmp/one-$f/small.$f" "$tmp/three-$f/small.$f" && ok || bad "$f: other bytes with --threads 3"
    frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/one-$f/small.$f" 2>/dev/null)
    if [ "$f" = gif ]; then [ "$frames" = 30 ] && ok || bad "gif: ffprobe reads $frames frames, wanted 30"; fi
    for i in 1 2 3; do "$k" render "$tmp/small.toml" -o "$tmp/parts-$f" --format $f --shard $i/3 --quiet || bad "$f shard $i"; done
    "$k" merge "$tmp/small.toml" -o "$tmp/parts-$f" --quiet || bad "$f merge"
    cmp -s "$tmp/one-$f/small.$f" "$tmp/parts-$f/small.$f" && ok || bad "$f: merged shards differ from one render"
done
head -c 6 "$tmp/one-gif/small.gif" | grep -q GIF89a && ok || bad "not a GIF89a"
[ "$(head -c 4 "$tmp/one-webp/small.webp")" = RIFF ] && ok || bad "not a RIFF WebP"
# The scene's own key, and the size from --set.
sed 's/^fps = 20$/fps = 20\nformat = "webp"\nwebp = "lossy"/' "$tmp/small.toml" >"$tmp/lossy.toml"
"$k" render "$tmp/lossy.toml" -o "$tmp/lossy" --set 'video.size=[120, 80]' --quiet && [ -s "$tmp/lossy/lossy.webp" ] && ok || bad "[video] format = webp"
w=$(ffprobe -v error -show_entries stream=width -of csv=p=0 "$tmp/one-gif/small.gif" 2>/dev/null)
[ "$w" = 160 ] && ok || bad "gif width $w"
# A figure refuses them; so does a GIF faster than its delays can say.
printf '[scene]\nstyle = "test"\nsize = ["6cm", "4cm"]\n[[panel]]\nkind = "phase-portrait"\n' >"$tmp/fig.toml"
for f in gif webp; do
    "$k" render "$tmp/fig.toml" -o "$tmp/fig" --format $f 2>"$tmp/err" >/dev/null
    [ $? -eq 2 ] && grep -q -- "--format '$f': allowed: svg, pdf, png, ps, eps for a figure" "$tmp/err" && ok || bad "figure --format $f: $(cat "$tmp/err")"
done
"$k" render "$tmp/small.toml" -o "$tmp/fast" --format gif --set video.fps=60 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "at most 50 frames/s in a GIF" "$tmp/err" && [ ! -e "$tmp/fast/small.gif" ] && ok || bad "gif at 60 fps: $(cat "$tmp/err")"
finish image-animations
