#!/usr/bin/env bash
# Files land only where they should (docs/threat-model.md, "Files and signals"): links planted
# at a destination are replaced, never followed; devices and FIFOs are written to, never
# replaced; temporary names are unpredictable, also across PID namespaces; a PNG sequence is
# swapped in whole; a scene's formats are committed together; two scenes of one name are
# refused; references are written like every other output; standard output's write errors fail.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
here=$(cd "$(dirname "$0")/../.." && pwd)
cd "$here" || exit 1
fig=scenes/thesis/fig-4-1.toml

anim() {  # anim FILE SECONDS: a small animation, 30 frames a second (each frame over 1 KiB: the full-disk case needs it)
    printf '[video]\nsize = [160, 120]\nfps = 30\nduration = "%ss"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' "$2" >"$1"
}
# Nothing but the named entries in a folder (no temporary file left beside them).
only() {
    local dir=$1
    shift
    [ "$(ls -A "$dir" | sort | tr '\n' ' ')" = "$(printf '%s\n' "$@" | sort | tr '\n' ' ')" ]
}

# --- Links at the destination are replaced; their targets stay as they were.
mkdir -p "$tmp/out" "$tmp/elsewhere"
echo "victim" >"$tmp/victim"
ln -s "$tmp/victim" "$tmp/out/fig-4-1.png"
"$k" render "$fig" -o "$tmp/out" --format png --dpi 30 --quiet 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ] && [ "$(cat "$tmp/victim")" = victim ] && [ ! -L "$tmp/out/fig-4-1.png" ] && [ -s "$tmp/out/fig-4-1.png" ] &&
    only "$tmp/out" fig-4-1.png; then ok; else bad "linked figure: exit $rc: $(cat "$tmp/err"); victim: $(cat "$tmp/victim")"; fi

anim "$tmp/short.toml" 1
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
ln -s "$tmp/victim" "$tmp/out/short.mp4"
"$k" render "$tmp/short.toml" -o "$tmp/out" --quiet 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ] && [ "$(cat "$tmp/victim")" = victim ] && [ ! -L "$tmp/out/short.mp4" ] && [ -s "$tmp/out/short.mp4" ] &&
    only "$tmp/out" short.mp4; then ok; else bad "linked video: exit $rc: $(cat "$tmp/err"); victim: $(cat "$tmp/victim")"; fi

ln -s "$tmp/victim" "$tmp/link.txt"
"$k" period --phi0 1 -o "$tmp/link.txt" 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ] && [ "$(cat "$tmp/victim")" = victim ] && [ ! -L "$tmp/link.txt" ] && grep -q "^T " "$tmp/link.txt"; then ok; else
    bad "period -o LINK: exit $rc: $(cat "$tmp/err"); victim: $(cat "$tmp/victim")"
fi

# A PNG sequence's folder that is a link: the link is replaced by the frames' folder.
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
echo "theirs" >"$tmp/elsewhere/theirs.txt"
ln -s "$tmp/elsewhere" "$tmp/out/short"
"$k" render "$tmp/short.toml" -o "$tmp/out" --format png --quiet 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 0 ] && [ ! -L "$tmp/out/short" ] && [ "$(ls "$tmp/out/short" | wc -l)" -eq 30 ] && only "$tmp/elsewhere" theirs.txt &&
    only "$tmp/out" short; then ok; else bad "linked PNG sequence: exit $rc: $(cat "$tmp/err"); elsewhere: $(ls -A "$tmp/elsewhere")"; fi

# --- A shorter sequence over a longer one: exactly the new frames.
mkdir -p "$tmp/long" && anim "$tmp/long/short.toml" 2
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
"$k" render "$tmp/long/short.toml" -o "$tmp/out" --format png --quiet && "$k" render "$tmp/short.toml" -o "$tmp/out" --format png --quiet
rc=$?
n=$(ls "$tmp/out/short" | wc -l)
[ "$rc" -eq 0 ] && [ "$n" -eq 30 ] && [ ! -e "$tmp/out/short/frame-000059.png" ] && only "$tmp/out" short && ok ||
    bad "30 frames over 60: exit $rc, $n frames: $(ls -A "$tmp/out")"

# --- The destination as a device or a FIFO: written to, never replaced. (A device node of our
# own: a broken build run as root would replace the real /dev/null.)
mknod "$tmp/null" c 1 3 2>/dev/null
if [ -c "$tmp/null" ]; then
    "$k" period --phi0 1 -o "$tmp/null" 2>"$tmp/err" && [ -c "$tmp/null" ] && ok || bad "period -o a device: $(cat "$tmp/err"); now: $(ls -l "$tmp/null")"
else
    echo "skipped: a device node cannot be made here (mknod needs root)"
fi
"$k" period --phi0 1 -o "$tmp/period.txt"
mkfifo "$tmp/fifo"
timeout 30 cat "$tmp/fifo" >"$tmp/from-fifo" &
reader=$!
timeout 20 "$k" period --phi0 1 -o "$tmp/fifo" 2>"$tmp/err"
rc=$?
[ -p "$tmp/fifo" ] || kill "$reader" 2>/dev/null  # replaced: the reader would wait for nothing
wait "$reader"
[ "$rc" -eq 0 ] && [ -p "$tmp/fifo" ] && cmp -s "$tmp/from-fifo" "$tmp/period.txt" && ok || bad "period -o FIFO: exit $rc: $(cat "$tmp/err")"
# A video (written with seeks) through a FIFO: the same bytes as into a file.
rm -rf "$tmp/out" "$tmp/out2" && mkdir -p "$tmp/out" "$tmp/out2"
mkfifo "$tmp/out/short.mp4"
timeout 60 cat "$tmp/out/short.mp4" >"$tmp/video-from-fifo" &
reader=$!
timeout 60 "$k" render "$tmp/short.toml" -o "$tmp/out" --quiet 2>"$tmp/err"
rc=$?
[ -p "$tmp/out/short.mp4" ] || kill "$reader" 2>/dev/null
wait "$reader"
"$k" render "$tmp/short.toml" -o "$tmp/out2" --quiet
[ "$rc" -eq 0 ] && [ -p "$tmp/out/short.mp4" ] && only "$tmp/out" short.mp4 && cmp -s "$tmp/video-from-fifo" "$tmp/out2/short.mp4" && ok ||
    bad "video into a FIFO: exit $rc: $(cat "$tmp/err")"
# /dev/fd/1 (like /dev/stdout, which a broken build run as root would replace: not tried
# here): this process's own standard output, at its offset (not replaced, not rewound).
for own in /dev/fd/1 /proc/self/fd/1; do
    (echo first; "$k" period --phi0 1 -o "$own") >"$tmp/stdout.txt" 2>"$tmp/err"
    rc=$?
    [ "$rc" -eq 0 ] && [ "$(head -1 "$tmp/stdout.txt")" = first ] && [ "$(tail -n +2 "$tmp/stdout.txt")" = "$(cat "$tmp/period.txt")" ] && ok ||
        bad "-o $own: exit $rc: $(cat "$tmp/err")"
done
# A folder is not a file.
mkdir -p "$tmp/a-folder"
"$k" period --phi0 1 -o "$tmp/a-folder" 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "a-folder.*folder" "$tmp/err" && ok || bad "-o FOLDER: exit $rc: $(cat "$tmp/err")"

# --- Temporary names are unpredictable: in a fresh PID namespace every process is PID 1, so a
# name made from the PID is known in advance (a link planted there was followed), and two
# renders in two namespaces shared one temporary file.
if unshare --pid --fork --mount-proc true 2>/dev/null; then
    rm -rf "$tmp/out" && mkdir -p "$tmp/out"
    for i in 1 2 3 4 5; do ln -s "$tmp/victim" "$tmp/out/.short.mp4.tmp-$i"; done
    unshare --pid --fork --mount-proc "$k" render "$tmp/short.toml" -o "$tmp/out" --quiet 2>"$tmp/err"
    rc=$?
    [ "$rc" -eq 0 ] && [ "$(cat "$tmp/victim")" = victim ] && [ ! -L "$tmp/out/short.mp4" ] && cmp -s "$tmp/out/short.mp4" "$tmp/out2/short.mp4" && ok ||
        bad "planted links at PID-derived names: exit $rc: $(cat "$tmp/err"); victim: $(head -c 40 "$tmp/victim")"
    # Two different scenes of one name, each in its own namespace, into one folder at once:
    # the result is one of the two whole videos, and no temporary file is left.
    mkdir -p "$tmp/a" "$tmp/b"
    anim "$tmp/a/same.toml" 3
    sed 's/30deg/80deg/' "$tmp/a/same.toml" >"$tmp/b/same.toml"
    "$k" render "$tmp/a/same.toml" -o "$tmp/ref-a" --quiet && "$k" render "$tmp/b/same.toml" -o "$tmp/ref-b" --quiet
    rm -rf "$tmp/out" && mkdir -p "$tmp/out"
    unshare --pid --fork --mount-proc "$k" render "$tmp/a/same.toml" -o "$tmp/out" --quiet --threads 1 2>"$tmp/err-a" &
    first=$!
    unshare --pid --fork --mount-proc "$k" render "$tmp/b/same.toml" -o "$tmp/out" --quiet --threads 1 2>"$tmp/err-b"
    rc_b=$?
    wait "$first"
    rc_a=$?
    if [ "$rc_a" -eq 0 ] && [ "$rc_b" -eq 0 ] && only "$tmp/out" same.mp4 &&
        { cmp -s "$tmp/out/same.mp4" "$tmp/ref-a/same.mp4" || cmp -s "$tmp/out/same.mp4" "$tmp/ref-b/same.mp4"; }; then ok; else
        bad "two namespaces, one name: exits $rc_a $rc_b: $(cat "$tmp/err-a" "$tmp/err-b"); left: $(ls -A "$tmp/out")"
    fi
else
    echo "skipped: PID namespaces (unshare --pid --fork --mount-proc) are not available here"
fi

# --- Two scenes of one output name in one render: refused, both named, nothing written.
rm -rf "$tmp/out"
"$k" render "$tmp/a/same.toml" "$tmp/b/same.toml" -o "$tmp/out" --quiet 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -qF "$tmp/a/same.toml" "$tmp/err" && grep -qF "$tmp/b/same.toml" "$tmp/err" && [ ! -e "$tmp/out/same.mp4" ] && ok ||
    bad "two scenes of one name: exit $rc: $(cat "$tmp/err")"

# --- A full disk (a file-size limit between the sizes of a scene's formats): every format
# stays as it was, or every one is new; here the old ones stay.
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
"$k" render "$fig" -o "$tmp/sizes" --format svg,png --dpi 300 --quiet
small=$(stat -c %s "$tmp/sizes/fig-4-1.svg") big=$(stat -c %s "$tmp/sizes/fig-4-1.png")
[ "$small" -lt "$big" ] || { small=$(stat -c %s "$tmp/sizes/fig-4-1.png"); big=$(stat -c %s "$tmp/sizes/fig-4-1.svg"); }
limit=$(((small + big) / 2 / 1024))
echo "old svg" >"$tmp/out/fig-4-1.svg"
echo "old png" >"$tmp/out/fig-4-1.png"
(ulimit -f "$limit"; "$k" render "$fig" -o "$tmp/out" --format svg,png --dpi 300 --quiet) 2>"$tmp/err"
rc=$?
if [ "$rc" -eq 1 ] && grep -q "File too large" "$tmp/err" && [ "$(cat "$tmp/out/fig-4-1.svg")" = "old svg" ] &&
    [ "$(cat "$tmp/out/fig-4-1.png")" = "old png" ] && only "$tmp/out" fig-4-1.svg fig-4-1.png; then ok; else
    bad "full disk, two formats (limit $limit KiB): exit $rc: $(cat "$tmp/err"); left: $(ls -A "$tmp/out")"
fi
# A PNG sequence on a full disk: the earlier sequence whole, nothing else.
rm -rf "$tmp/out" && mkdir -p "$tmp/out"
"$k" render "$tmp/long/short.toml" -o "$tmp/out" --format png --quiet
(ulimit -f 1; "$k" render "$tmp/short.toml" -o "$tmp/out" --format png --quiet) 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && [ "$(ls "$tmp/out/short" | wc -l)" -eq 60 ] && only "$tmp/out" short && ok ||
    bad "full disk, PNG sequence: exit $rc: $(cat "$tmp/err"); left: $(ls -A "$tmp/out")"

# --- compare --update-references: a linked reference is replaced, not followed; on a full
# disk the earlier reference stays whole.
mkdir -p "$tmp/refs" "$tmp/work"
ln -s "$tmp/victim" "$tmp/refs/fig-4-1.png"
"$k" compare --scenes "$fig" --references "$tmp/refs" -o "$tmp/work" --dpi 30 --update-references >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && [ "$(cat "$tmp/victim")" = victim ] && [ ! -L "$tmp/refs/fig-4-1.png" ] && cmp -s "$tmp/refs/fig-4-1.png" "$tmp/work/fig-4-1.png" && ok ||
    bad "update-references over a link: exit $rc: $(cat "$tmp/err"); victim: $(head -c 40 "$tmp/victim")"
echo "old reference" >"$tmp/refs/fig-4-1.png"
size=$(stat -c %s "$tmp/work/fig-4-1.png")
(ulimit -f $((size / 2048)); "$k" compare --scenes "$fig" --references "$tmp/refs" --dpi 30 --update-references -o "$tmp/work2") >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -ne 0 ] && [ "$(cat "$tmp/refs/fig-4-1.png")" = "old reference" ] && only "$tmp/refs" fig-4-1.png && ok ||
    bad "update-references on a full disk: exit $rc: $(cat "$tmp/err"); left: $(ls -A "$tmp/refs")"

# --- Standard output's write errors: exit 1 with a message, not 0 with a cut file.
"$k" simulate --phi0 1 --t-end 10 --samples 1000 >/dev/full 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && grep -q "standard output" "$tmp/err" && ok || bad "simulate > /dev/full: exit $rc: $(cat "$tmp/err")"
(ulimit -f 4; "$k" simulate --phi0 1 --t-end 10 --samples 1000 >"$tmp/cut.csv") 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && grep -q "standard output" "$tmp/err" && ok || bad "simulate > a full disk: exit $rc: $(cat "$tmp/err")"

finish "files"
