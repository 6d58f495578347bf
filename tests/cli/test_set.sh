#!/usr/bin/env bash
# --set KEY=VALUE on render, gallery, compare --scenes and bench video: the video has the size
# and length set, an error names "--set N" and exits 2 with nothing written; shards record their
# --set in the manifest, so that merge needs none and gives the single render's bytes, and
# shards of other --set options are refused.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf '[scene]\nstyle = "test"\n[video]\nsize = [160, 96]\nfps = 30\nduration = "2s"\n[model]\nkind = "simple"\n[[panel]]\nkind = "pendulum"\nstarts = [["120deg", 0]]\ntrail = "0.5s"\n' >"$tmp/small.toml"

size_of() { ffprobe -v error -select_streams v:0 -show_entries stream=width,height,nb_frames -of csv=p=0 "$1"; }

"$k" render "$tmp/small.toml" -o "$tmp/set" --set video.size=[96,64] --set video.duration='"1s"' --set video.fps=20 --quiet || bad "render --set"
[ "$(size_of "$tmp/set/small.mp4")" = "96,64,20" ] && ok || bad "render --set: the video is $(size_of "$tmp/set/small.mp4"), wanted 96,64,20"
# The file's values without --set.
"$k" render "$tmp/small.toml" -o "$tmp/plain" --quiet || bad "render"
[ "$(size_of "$tmp/plain/small.mp4")" = "160,96,60" ] && ok || bad "render without --set: $(size_of "$tmp/plain/small.mp4")"

# A bad value: located as --set N, exit 2, nothing written.
"$k" render "$tmp/small.toml" -o "$tmp/bad" --set video.fps=20 --set video.size=[97,64] 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "^kyvadlo: error: --set 2: \[video\]: size: expected \[width, height\] in pixels, even" "$tmp/err" && [ ! -e "$tmp/bad/small.mp4" ] \
    && ok || bad "a bad --set: $(cat "$tmp/err")"
"$k" render "$tmp/small.toml" -o "$tmp/bad" --set video.size 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "\-\-set 1: 'video.size' is not KEY=VALUE" "$tmp/err" && ok || bad "--set without =: $(cat "$tmp/err")"
# A figure's key, through the figure executable.
printf '[scene]\nstyle = "test"\nsize = ["6cm", "4cm"]\ndpi = 50\nformats = ["png"]\n[model]\nkind = "simple"\n[[panel]]\nkind = "phase-portrait"\n' >"$tmp/fig.toml"
"$k" render "$tmp/fig.toml" -o "$tmp/fig" --set scene.dpi=100 --quiet || bad "figure --set"
python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); w,h=struct.unpack('>II',d[16:24]); sys.exit(0 if (w,h)==(236,157) else 1)" \
    "$tmp/fig/fig.png" && ok || bad "figure --set scene.dpi=100: $(file "$tmp/fig/fig.png")"

# Shards: the manifest records the --set options; merge needs none and gives the single render.
for i in 1 2; do "$k" render "$tmp/small.toml" -o "$tmp/parts" --shard $i/2 --set video.size=[96,64] --quiet || bad "shard $i with --set"; done
grep -q '^set = \["video.size=\[96,64\]"\]' "$tmp/parts/small.shard-1-of-2.toml" && ok || bad "the manifest lacks the --set: $(cat "$tmp/parts/small.shard-1-of-2.toml")"
"$k" render "$tmp/small.toml" -o "$tmp/single" --set video.size=[96,64] --quiet || bad "single render with --set"
"$k" merge "$tmp/small.toml" -o "$tmp/parts" --quiet 2>"$tmp/err" && cmp -s "$tmp/parts/small.mp4" "$tmp/single/small.mp4" \
    && ok || bad "shards with --set merged without it differ from the single render: $(cat "$tmp/err")"
rm -f "$tmp/parts/small.mp4"
"$k" merge "$tmp/small.toml" -o "$tmp/parts" --set video.size=[64,64] 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "merge --set 'video.size=\[64,64\]' contradicts the shards, rendered with --set 'video.size=\[96,64\]'" "$tmp/err" \
    && [ ! -e "$tmp/parts/small.mp4" ] && ok || bad "merge with another --set: $(cat "$tmp/err")"
# A shard rendered with other --set options is refused, nothing merged.
"$k" render "$tmp/small.toml" -o "$tmp/parts" --shard 2/2 --set video.size=[96,64] --set video.crf=30 --quiet || bad "shard 2 with two --set"
"$k" merge "$tmp/small.toml" -o "$tmp/parts" 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "small.shard-2-of-2.toml: rendered with --set 'video.size=\[96,64\]' --set 'video.crf=30', .* with --set 'video.size=\[96,64\]': shards of different renders" "$tmp/err" \
    && [ ! -e "$tmp/parts/small.mp4" ] && ok || bad "shards of different --set merged: $(cat "$tmp/err")"

# gallery: every scene gets the --set (a bad one is refused before anything is written).
"$k" gallery teaching -o "$tmp/gal" --set video.fps=0 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "\-\-set 1: \[video\]: fps: 0 is out of range; allowed: 1 to 240" "$tmp/err" && [ -z "$(ls -A "$tmp/gal" 2>/dev/null)" ] \
    && ok || bad "gallery --set video.fps=0: $(cat "$tmp/err")"
"$k" gallery teaching -o "$tmp/gal" --shard 8/8 --set video.size=[64,36] --set video.fps=5 --quiet 2>"$tmp/err" \
    && [ "$(size_of "$tmp/gal/08-normal-modes.mp4" | cut -d, -f1,2)" = "64,36" ] && ok || bad "gallery --set: $(cat "$tmp/err"; ls "$tmp/gal")"

# compare --scenes: the scene is rendered with the --set (its reference is written so).
"$k" compare --scenes "$tmp/fig.toml" --references "$tmp/refs" -o "$tmp/cmp" --set scene.size='["3cm", "3cm"]' --update-references >/dev/null 2>&1
python3 -c "import struct,sys; d=open(sys.argv[1],'rb').read(24); w,h=struct.unpack('>II',d[16:24]); sys.exit(0 if w==h else 1)" \
    "$tmp/refs/fig.png" && ok || bad "compare --scenes --set scene.size: $(file "$tmp/refs/fig.png")"
"$k" compare "$tmp/refs/fig.png" "$tmp/refs/fig.png" --set scene.dpi=10 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "compare --set: only with --scenes" "$tmp/err" && ok || bad "compare --set without --scenes: $(cat "$tmp/err")"

# bench video: its own size, rate and length are not set by --set.
"$k" bench video --scene "$tmp/small.toml" --set video.size=[64,64] --seconds 0.1 --repeat 1 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "changes video.size, video.fps or video.duration, which bench video takes from --width" "$tmp/err" && ok \
    || bad "bench video --set video.size: $(cat "$tmp/err")"
"$k" bench video --scene "$tmp/small.toml" --set video.crf=99 --seconds 0.1 --repeat 1 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "\-\-set 1: \[video\]: crf: 99 is out of range" "$tmp/err" && ok || bad "bench video --set video.crf=99: $(cat "$tmp/err")"
finish set
