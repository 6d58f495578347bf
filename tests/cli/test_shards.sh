#!/usr/bin/env bash
# Shards: the GNU Parallel recipe (local processes) on a small animation and a small flip map
# gives the same bytes as one render; missing, repeated and mismatched shards are refused with
# nothing merged, as are parts that are not what their manifests record and manifests that are
# not what kyvadlo wrote; merge takes the options from the manifests; a gallery's shards
# together render the whole gallery.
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
# A bifurcation diagram in bands of columns (parameter values), the flip map's machinery: the
# merged figure has the single render's bytes.
printf '[scene]\nstyle = "test"\nsize = ["6cm", "5cm"]\ndpi = 60\n[model]\nkind = "driven"\nl = 9.8\nc = 0.5\nomega_drive = 0.6666666666666666\n[[panel]]\nkind = "bifurcation"\nfrom = 1.0\nto = 1.5\nsteps = 30\ntransient = 50\npoints = 8\ntol = 1e-8\n' >"$tmp/bif.toml"
"$k" render "$tmp/bif.toml" -o "$tmp/bif-single" --quiet 2>/dev/null || bad "single bifurcation render"
for i in 1 2 3; do "$k" render "$tmp/bif.toml" -o "$tmp/bif-parts" --shard $i/3 --quiet || bad "bifurcation shard $i"; done
"$k" merge "$tmp/bif.toml" -o "$tmp/bif-parts" --quiet 2>"$tmp/err" || bad "bifurcation merge: $(cat "$tmp/err")"
for f in bif.svg bif.pdf bif.png; do cmp -s "$tmp/bif-single/$f" "$tmp/bif-parts/$f" && ok || bad "merged bifurcation $f differs"; done
# The driven pendulum's basins in row bands, likewise.
printf '[scene]\nstyle = "test"\nsize = ["6cm", "5cm"]\ndpi = 60\n[model]\nkind = "driven"\nl = 9.8\nc = 0.5\ndrive = 1.35\nomega_drive = 0.6666666666666666\n[[panel]]\nkind = "basins"\nsize = 10\ntransient = 20\ntol = 1e-8\n' >"$tmp/basins.toml"
"$k" render "$tmp/basins.toml" -o "$tmp/basins-single" --format png --quiet 2>/dev/null || bad "single basins render"
for i in 1 2; do "$k" render "$tmp/basins.toml" -o "$tmp/basins-parts" --format png --shard $i/2 --quiet || bad "basins shard $i"; done
"$k" merge "$tmp/basins.toml" -o "$tmp/basins-parts" --quiet 2>"$tmp/err" || bad "basins merge: $(cat "$tmp/err")"
cmp -s "$tmp/basins-single/basins.png" "$tmp/basins-parts/basins.png" && ok || bad "merged basins differ"
# Flip-map shards in English and PNG only merge so with no option repeated; a garbage part is refused.
"$k" render "$tmp/map.toml" -o "$tmp/map-en-single" --lang en --format png --quiet 2>/dev/null || bad "single English flip map"
for i in 1 2; do "$k" render "$tmp/map.toml" -o "$tmp/map-en" --shard $i/2 --lang en --format png --quiet || bad "English map shard $i"; done
"$k" merge "$tmp/map.toml" -o "$tmp/map-en" --quiet 2>"$tmp/err" && cmp -s "$tmp/map-en/map.png" "$tmp/map-en-single/map.png" && [ ! -e "$tmp/map-en/map.svg" ] \
    && ok || bad "English PNG flip-map shards merged without options: $(cat "$tmp/err"; ls "$tmp/map-en")"
"$k" merge "$tmp/map.toml" -o "$tmp/map-en" --lang cs 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "merge --lang 'cs' contradicts the shards, rendered with --lang 'en'" "$tmp/err" && ok || bad "merge --lang cs of English shards: $(cat "$tmp/err")"
rm -f "$tmp/map-en/map.png" && head -c "$(stat -c %s "$tmp/map-en/map.shard-1-of-2.f64")" /dev/urandom >"$tmp/map-en/map.shard-1-of-2.f64"
"$k" merge "$tmp/map.toml" -o "$tmp/map-en" 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "map.shard-1-of-2.f64: its bytes .* are not those its manifest" "$tmp/err" && [ ! -e "$tmp/map-en/map.png" ] \
    && ok || bad "a garbage .f64 part was merged: $(cat "$tmp/err")"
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
refused "small.shard-2-of-3.mp4: its bytes (.*) are not those its manifest" "$tmp/other"
# A whole shard (manifest and part) of another scene file, renamed: the manifest says so.
mkdir -p "$tmp/foreign" && cp "$tmp/parts"/small.shard-* "$tmp/foreign/"
cp "$tmp/o2/small2.shard-2-of-3.mp4" "$tmp/foreign/small.shard-2-of-3.mp4"
sed 's/small2\.shard/small.shard/; s/^scene = .*/scene = "small"/' "$tmp/o2/small2.shard-2-of-3.toml" >"$tmp/foreign/small.shard-2-of-3.toml"
refused "a shard of another scene file (small2.toml" "$tmp/foreign"
# Manifests that are not what kyvadlo wrote: another version, a path for the part, an absurd
# count (refused at once, not after minutes of work), an oversized file.
tampered() {  # SED-EXPRESSION PATTERN
    rm -rf "$tmp/t" && mkdir -p "$tmp/t" && cp "$tmp/parts"/small.shard-* "$tmp/t/"
    sed -i "$1" "$tmp/t/small.shard-2-of-3.toml"
    refused "$2" "$tmp/t"
}
tampered 's/^kyvadlo = .*/kyvadlo = "0.0.1"/' "rendered by kyvadlo 0.0.1, this is"
tampered 's|^part = .*|part = "/etc/passwd"|' 'part "/etc/passwd" is not a file name beside the manifest'
tampered 's|^part = .*|part = "../parts/small.shard-2-of-3.mp4"|' 'is not a file name beside the manifest'
tampered 's/^of = .*/of = 2147483647/' "of = 2147483647: a shard count from 1 to 100000"
tampered 's/^of = .*/of = 4294967297/' "of = 4294967297: a shard count from 1 to 100000"  # not read as 1
tampered "s|^part = .*|part = \"$(head -c 300 /dev/zero | tr '\0' p)\"|" "is missing (File name too long)"
tampered 's/^kyvadlo = .*//' "no kyvadlo version: not a shard manifest kyvadlo wrote"
tampered '$a # '"$(head -c 20000 /dev/zero | tr '\0' x)" "bytes, more than a shard manifest's"
# The options come from the manifests: draft shards merge to the draft single render with no
# option repeated; a contradicting option is refused naming both values.
"$k" render "$tmp/small.toml" -o "$tmp/draft-single" --quality draft --quiet || bad "draft single render"
for i in 1 2; do "$k" render "$tmp/small.toml" -o "$tmp/draft" --shard $i/2 --quality draft --quiet || bad "draft shard $i"; done
"$k" merge "$tmp/small.toml" -o "$tmp/draft" --quiet 2>"$tmp/err" && cmp -s "$tmp/draft/small.mp4" "$tmp/draft-single/small.mp4" \
    && ok || bad "draft shards merged without --quality differ from the draft render: $(cat "$tmp/err")"
rm -f "$tmp/draft/small.mp4"
"$k" merge "$tmp/small.toml" -o "$tmp/draft" --quality final 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "merge --quality 'final' contradicts the shards, rendered with --quality 'draft'" "$tmp/err" && [ ! -e "$tmp/draft/small.mp4" ] \
    && ok || bad "merge --quality final of draft shards: $(cat "$tmp/err")"
# A scene whose name holds a quote: its manifests stay valid TOML and merge.
printf '[scene]\nname = "q\\"uote"\nstyle = "test"\n[video]\nsize = [64, 48]\nfps = 10\nduration = "1s"\n[model]\nkind = "simple"\n[[panel]]\nkind = "pendulum"\nstarts = [["60deg", 0]]\n' >"$tmp/quote.toml"
for i in 1 2; do "$k" render "$tmp/quote.toml" -o "$tmp/q" --shard $i/2 --quiet 2>"$tmp/err" || bad "quoted-name shard $i: $(cat "$tmp/err")"; done
"$k" merge "$tmp/quote.toml" -o "$tmp/q" --quiet 2>"$tmp/err" && [ -s "$tmp/q/q\"uote.mp4" ] && ok || bad "quoted-name merge: $(cat "$tmp/err")"
mkdir -p "$tmp/none"
refused "no shards of 'small'" "$tmp/none"
"$k" render "$tmp/small.toml" -o "$tmp/x" --shard 3/2 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "I/N with 1 <= I <= N" "$tmp/err" && ok || bad "--shard 3/2 accepted: $(cat "$tmp/err")"
"$k" render scenes/thesis/fig-4-1.toml -o "$tmp/x" --shard 1/2 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "this figure is one piece" "$tmp/err" && ok || bad "--shard on a figure: $(cat "$tmp/err")"
# A gallery's shards together are the whole gallery.
for i in 1 2 3; do "$k" gallery examples --shard $i/3 -o "$tmp/g" --format png --dpi 20 --quiet || bad "gallery shard $i"; done
[ "$(ls "$tmp/g" | wc -l)" -eq "$(ls scenes/examples/*.toml | wc -l)" ] && ok || bad "gallery shards: $(ls "$tmp/g")"
# Parts that are not what they should be, with manifests that agree with them (their hashes
# rewritten): a truncated, a garbled and an empty video, and a FIFO, each refused with exit 2
# in one line of kyvadlo's own, no decoder's chatter; nothing merged.
fnv() { python3 -c 'import sys
h=0xcbf29ce484222325
for x in open(sys.argv[1],"rb").read(): h=((h^x)*0x100000001b3)&0xffffffffffffffff
print("fnv1a64:%016x"%h)' "$1"; }
for damage in truncated garbled empty fifo; do
    d="$tmp/damaged-$damage" && rm -rf "$d" && mkdir -p "$d" && cp "$tmp/parts"/small.shard-* "$d/"
    part="$d/small.shard-2-of-3.mp4" && size=$(stat -c %s "$part")
    case $damage in
    truncated) head -c $((size / 2)) "$tmp/parts/small.shard-2-of-3.mp4" >"$part" ;;
    garbled) { head -c 100 "$tmp/parts/small.shard-2-of-3.mp4"; head -c $((size - 100)) /dev/urandom; } >"$part" ;;
    empty) : >"$part" ;;
    fifo) rm -f "$part" && mkfifo "$part" ;;
    esac
    [ "$damage" = fifo ] || sed -i "s/^part_hash = .*/part_hash = \"$(fnv "$part")\"/" "$d/small.shard-2-of-3.toml"
    want="small.shard-2-of-3.mp4"
    [ "$damage" = fifo ] && want="its part \"small.shard-2-of-3.mp4\" is not a regular file"
    refused "$want" "$d"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && ok || bad "$damage part: more than kyvadlo's line: $(cat "$tmp/err")"
done
# A count of 100000 claimed by the one shard there: the first missing indices and how many more.
printf '[scene]\nstyle = "test"\n[video]\nsize = [64, 48]\nfps = 1\nduration = "100000s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/long.toml"
"$k" render "$tmp/long.toml" -o "$tmp/long" --shard 7/100000 --quiet || bad "shard 7 of 100000"
"$k" merge "$tmp/long.toml" -o "$tmp/long" 2>"$tmp/err" >/dev/null
[ $? -eq 2 ] && grep -q "shard(s) 1, 2, 3, 4, 5, 6, 8, 9, 10, 11 and 99989 more of 100000 of 'long' missing" "$tmp/err" &&
    [ "$(wc -c <"$tmp/err")" -lt 300 ] && ok || bad "100000 shards, one there: $(head -c 400 "$tmp/err")"
finish shards
