#!/usr/bin/env bash
# Robustness from the outside: every bad scene in tests/bad-scenes/ (the first line of each
# says `# expect: TEXT`, the message's start, with its file:line:column) ends with exit status
# 2, that one-line message and nothing written; then an unwritable output folder, the limits
# raised on the command line, and a full disk (a file-size limit) for a figure and a video,
# each leaving no partial file and an earlier output intact.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
here=$(cd "$(dirname "$0")/.." && pwd)

# The output folder holds one earlier file; after a failure it must hold exactly that.
fresh_out() {
    rm -rf "$tmp/out"
    mkdir -p "$tmp/out"
    echo "earlier good output" >"$tmp/out/keep.txt"
}
untouched() {
    [ "$(ls -A "$tmp/out")" = "keep.txt" ] && [ "$(cat "$tmp/out/keep.txt")" = "earlier good output" ]
}

scenes=0
cd "$here/bad-scenes" || exit 1
for f in *.toml; do
    scenes=$((scenes + 1))
    want=$(head -1 "$f" | sed -n 's/^# expect: //p')
    [ -n "$want" ] || { bad "$f: no '# expect:' line"; continue; }
    fresh_out
    timeout 60 "$k" render "$f" -o "$tmp/out" >"$tmp/stdout" 2>"$tmp/err"
    rc=$?
    if [ "$rc" -ne 2 ]; then bad "$f: exit status $rc, wanted 2: $(cat "$tmp/err")"; continue; fi
    grep -qF -- "$want" "$tmp/err" || { bad "$f: stderr lacks '$want': $(cat "$tmp/err")"; continue; }
    [ "$(wc -l <"$tmp/err")" -eq 1 ] || { bad "$f: the error is not one line: $(cat "$tmp/err")"; continue; }
    untouched || { bad "$f: the output folder changed: $(ls -A "$tmp/out")"; continue; }
    ok
done
cd "$here/.." || exit 1

# An output folder that cannot be made (a file stands where it would be).
echo x >"$tmp/a-file"
"$k" render scenes/thesis/fig-4-1.toml -o "$tmp/a-file/sub" --format png --dpi 30 >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -ne 0 ] && grep -q "a-file/sub" "$tmp/err" && ok || bad "unwritable output folder: exit $rc: $(cat "$tmp/err")"

# Limits: refused below them (exit 2, nothing written), rendered once raised.
printf '[video]\nsize = [64, 48]\nfps = 30\nduration = "2s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/short.toml"

# The same for a video, its PNG frames, a shard and a gallery, and with a FIFO in the way: a
# message naming the path, never an internal error.
mkfifo "$tmp/a-fifo"
for o in "$tmp/a-file" "$tmp/a-file/sub" "$tmp/a-fifo"; do
    for args in "$tmp/short.toml --format mp4" "$tmp/short.toml --format png" "$tmp/short.toml --shard 1/2"; do
        # shellcheck disable=SC2086
        "$k" render $args -o "$o" --quiet >/dev/null 2>"$tmp/err"
        rc=$?
        [ "$rc" -eq 1 ] && grep -q "cannot create the output folder '$o'" "$tmp/err" && ! grep -q "internal error" "$tmp/err" &&
            ok || bad "render $args -o $o: exit $rc: $(cat "$tmp/err")"
    done
done
"$k" gallery chaos -o "$tmp/a-fifo" --format png --dpi 20 >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && grep -q "cannot create the output folder" "$tmp/err" && ok || bad "gallery at a FIFO: exit $rc: $(cat "$tmp/err")"
fresh_out
"$k" render "$tmp/short.toml" -o "$tmp/out" --max-frames 59 --quiet 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "at most 59.*--max-frames" "$tmp/err" && untouched && ok || bad "--max-frames 59: exit $rc: $(cat "$tmp/err")"
"$k" render "$tmp/short.toml" -o "$tmp/out" --max-frames 60 --quiet && [ -s "$tmp/out/short.mp4" ] && ok || bad "--max-frames 60"
# The option's range is the real one, written as a count either way; a count over it exact.
"$k" render "$tmp/short.toml" -o "$tmp/out" --max-frames 6e1 --quiet && ok || bad "--max-frames 6e1 refused"
for m in 1e8 10000001 2.5 0; do
    "$k" render "$tmp/short.toml" -o "$tmp/out" --max-frames $m --quiet 2>"$tmp/err"
    [ $? -eq 2 ] && grep -q "'$m' is not a whole number from 1 to 10000000" "$tmp/err" && ok || bad "--max-frames $m: $(cat "$tmp/err")"
done
printf '[video]\nsize = [64, 48]\nfps = 60\nduration = "200001s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/huge.toml"
"$k" render "$tmp/huge.toml" -o "$tmp/out" --max-frames 1e7 2>"$tmp/err"
[ $? -eq 2 ] && grep -q "huge.toml:4:12: .*12000060 frames at 60 frames/s; at most 10000000 (a shorter duration or a lower fps" "$tmp/err" && ok ||
    bad "12000060 frames: $(cat "$tmp/err")"
fresh_out
"$k" render scenes/thesis/fig-4-1.toml -o "$tmp/out" --format png --dpi 30 --max-pixels 1000 2>"$tmp/err"
rc=$?
[ "$rc" -eq 2 ] && grep -q "raise --max-pixels" "$tmp/err" && untouched && ok || bad "--max-pixels 1000: exit $rc: $(cat "$tmp/err")"
"$k" render "$here/bad-scenes/absurd-steps.toml" -o "$tmp/out" --max-steps 1e16 --max-pixels 1 >/dev/null 2>"$tmp/err"
grep -q "pixels" "$tmp/err" && ok || bad "--max-steps 1e16 did not lift the step limit: $(cat "$tmp/err")"

# A full disk: writes beyond 64 KiB fail (ulimit -f, in KiB). A clear message, a non-zero exit,
# no partial file, and the earlier output stays.
fresh_out
echo "earlier figure" >"$tmp/out/fig-4-1.png"
(ulimit -f 64; "$k" render scenes/thesis/fig-4-1.toml -o "$tmp/out" --format png --dpi 600 --quiet) 2>"$tmp/err"
rc=$?
if [ "$rc" -ne 0 ] && grep -q "File too large" "$tmp/err" && [ "$(cat "$tmp/out/fig-4-1.png")" = "earlier figure" ] &&
    [ "$(ls -A "$tmp/out" | sort | tr '\n' ' ')" = "fig-4-1.png keep.txt " ]; then ok; else
    bad "full disk, figure: exit $rc: $(cat "$tmp/err"); left: $(ls -A "$tmp/out")"
fi
fresh_out
echo "earlier video" >"$tmp/out/01-large-amplitude.mp4"
(ulimit -f 64; "$k" render scenes/teaching/01-large-amplitude.toml -o "$tmp/out" --quiet) 2>"$tmp/err"
rc=$?
if [ "$rc" -ne 0 ] && grep -q "File too large" "$tmp/err" && [ "$(cat "$tmp/out/01-large-amplitude.mp4")" = "earlier video" ] &&
    [ "$(ls -A "$tmp/out" | sort | tr '\n' ' ')" = "01-large-amplitude.mp4 keep.txt " ]; then ok; else
    bad "full disk, video: exit $rc: $(cat "$tmp/err"); left: $(ls -A "$tmp/out")"
fi
# -o at a dangling symbolic link: the message says what stands there.
ln -s "$tmp/nowhere/at-all" "$tmp/dangling"
"$k" render "$tmp/short.toml" -o "$tmp/dangling" --quiet >/dev/null 2>"$tmp/err"
rc=$?
[ "$rc" -eq 1 ] && grep -q "symbolic link to '$tmp/nowhere/at-all', which does not exist" "$tmp/err" && ok ||
    bad "-o at a dangling link: exit $rc: $(cat "$tmp/err")"

# The output folder removed while a video or PNG frames are written into it: the render is
# stopped once its temporary output holds a few frames' worth, the folder removed, the render
# continued; or only the frames written so far deleted. Exit 1 with a message, never 0 for a
# result that exists nowhere or in part.
printf '[video]\nsize = [320, 240]\nfps = 30\nduration = "20s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/long.toml"
for case in png mp4 png-frames; do
    format=${case%-frames}
    rm -rf "$tmp/gone" && mkdir -p "$tmp/gone"
    "$k" render "$tmp/long.toml" -o "$tmp/gone" --format "$format" --quiet >/dev/null 2>"$tmp/err" &
    pid=$!
    for _ in $(seq 400); do
        # PNG: a temporary folder with frames in it; MP4: a temporary file of some size.
        [ "$(find "$tmp/gone" -mindepth 1 -name '.long*' \( -type f -size +20k -o -type d \) 2>/dev/null | head -1)" ] &&
            { [ "$format" = mp4 ] || [ "$(find "$tmp/gone" -mindepth 2 -type f | wc -l)" -ge 5 ]; } && break
        sleep 0.05
    done
    kill -STOP "$pid"
    if [ "$case" = png-frames ]; then  # the frames written so far deleted, their folder kept
        find "$tmp/gone" -mindepth 2 -type f -delete
    else
        rm -rf "$tmp/gone"
    fi
    kill -CONT "$pid"
    wait "$pid"
    rc=$?
    [ "$rc" -eq 1 ] && grep -q "cannot .*$tmp/gone/.*long" "$tmp/err" && [ ! -e "$tmp/gone/long" ] && [ ! -e "$tmp/gone/long.mp4" ] && ok ||
        bad "output removed during a $case render: exit $rc: $(cat "$tmp/err")"
done

finish "faults ($scenes bad scenes)"
