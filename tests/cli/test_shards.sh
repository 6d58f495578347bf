#!/usr/bin/env bash
# Shards: the GNU Parallel recipe (local processes) on a small animation and a small flip map
# gives the same bytes as one render; missing, repeated and mismatched shards are refused with
# nothing merged; a gallery's shards together render the whole gallery.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf '[scene]\nstyle = "test"\n[video]\nsize = [160, 96]\nfps = 30\nduration = "2s"\n[model]\nkind = "double"\n[[panel]]\nkind = "double-pendulum"\nstarts = [["120deg", 0, "-30deg", 0]]\ntrail = "0.5s"\n' >"$tmp/small.toml"

"$k" render "$tmp/small.toml" -o "$tmp/single" --quiet || bad "single render"
if command -v parallel >/dev/null; then
    KYVADLO=$k bash recipes/parallel.sh "$tmp/small.toml" 3 "$tmp/parts" --quiet >/dev/null && ok || bad "GNU Parallel recipe"
    cmp -s "$tmp/single/small.mp4" "$tmp/parts/small.mp4" && ok || bad "the merged video differs from the single render"
else
    bad "GNU Parallel is not installed (scripts/setup.sh installs it)"
fi
# A flip map in row bands: the merged figure has the single render's bytes in every format.
printf '[scene]\nstyle = "test"\nsize = ["6cm", "5cm"]\ndpi = 60\n[model]\nkind = "double"\n[[panel]]\nkind = "flip-map"\nx = { range = ["-pi", "pi"] }\ny = { range = ["-pi", "pi"] }\nsize = 24\nt_max = "5s"\n' >"$tmp/map.toml"
"$k" render "$tmp/map.toml" -o "$tmp/map-single" --quiet 2>/dev/null || bad "single flip-map render"
KYVADLO=$k bash recipes/parallel.sh "$tmp/map.toml" 2 "$tmp/map-parts" --quiet >/dev/null 2>&1 || bad "flip map through the recipe"
for f in map.svg map.pdf map.png; do cmp -s "$tmp/map-single/$f" "$tmp/map-parts/$f" && ok || bad "merged flip map $f differs"; done
# Refusals: each leaves no merged video.
refused() {  # PATTERN DIR
    rm -f "$2/small.mp4"
    "$k" merge "$tmp/small.toml" -o "$2" 2>"$tmp/err" >/dev/null
    local rc=$?
    [ "$rc" -eq 2 ] && grep -q -- "$1" "$tmp/err" && [ ! -e "$2/small.mp4" ] && ok || bad "merge in $2: exit $rc, wanted 2 and '$1': $(cat "$tmp/err")"
}
mkdir -p "$tmp/missing" && cp "$tmp/parts"/small.shard-1-of-3.* "$tmp/parts"/small.shard-3-of-3.* "$tmp/missing/"
refused "shard(s) 2 of 3 of 'small' missing" "$tmp/missing"
mkdir -p "$tmp/counts" && cp "$tmp/parts"/small.shard-* "$tmp/counts/" && "$k" render "$tmp/small.toml" -o "$tmp/counts" --shard 1/2 --quiet
refused "shards of different counts" "$tmp/counts"
mkdir -p "$tmp/other" && cp "$tmp/parts"/small.shard-* "$tmp/other/"
sed 's/120deg/121deg/' "$tmp/small.toml" >"$tmp/other.toml" && cp "$tmp/other.toml" "$tmp/small2.toml"
"$k" render "$tmp/small2.toml" -o "$tmp/o2" --shard 2/3 --quiet
cp "$tmp/o2/small2.shard-2-of-3.mp4" "$tmp/other/small.shard-2-of-3.mp4"
sed 's/^fingerprint = .*/fingerprint = "fnv1a64:0000000000000000"/' "$tmp/parts/small.shard-2-of-3.toml" >"$tmp/other/small.shard-2-of-3.toml"
refused "another scene file or with other options" "$tmp/other"
mkdir -p "$tmp/none"
refused "no shards of 'small'" "$tmp/none"
"$k" render "$tmp/small.toml" -o "$tmp/x" --shard 3/2 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "I/N with 1 <= I <= N" "$tmp/err" && ok || bad "--shard 3/2 accepted: $(cat "$tmp/err")"
"$k" render scenes/thesis/fig-4-1.toml -o "$tmp/x" --shard 1/2 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "a figure without a flip map is one piece" "$tmp/err" && ok || bad "--shard on a figure: $(cat "$tmp/err")"
# A gallery's shards together are the whole gallery.
for i in 1 2 3; do "$k" gallery examples --shard $i/3 -o "$tmp/g" --format png --dpi 20 --quiet || bad "gallery shard $i"; done
[ "$(ls "$tmp/g" | wc -l)" -eq "$(ls scenes/examples/*.toml | wc -l)" ] && ok || bad "gallery shards: $(ls "$tmp/g")"
finish shards
