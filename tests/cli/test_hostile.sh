#!/usr/bin/env bash
# Hostile input from the command line: every case ends with exit status 2 and a message that
# says what is wrong, never a crash, a hang or "internal error". Inputs that are too large to
# keep in tests/bad-scenes/ are generated here.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here/.." || exit 1

# expect2 NAME TEXT COMMAND...: exit status 2 within 60 s, TEXT in stderr.
expect2() {
    local name=$1 want=$2
    shift 2
    timeout 60 "$@" >"$tmp/stdout" 2>"$tmp/err"
    local rc=$?
    if [ "$rc" -eq 2 ] && grep -qF -- "$want" "$tmp/err" && ! grep -q "internal error" "$tmp/err"; then ok; else
        bad "$name: exit $rc, wanted 2 and '$want': $(head -c 400 "$tmp/err")"
    fi
}

# A dotted key of 50 000 parts (100 KB) overflowed toml++'s stack, as a scene and as a shard
# manifest in the output folder.
python3 -c "print('a' + '.a' * 50000 + ' = 1')" >"$tmp/dotted.toml"
expect2 "50 000-part dotted key" "dotted.toml:1:2: a dotted key of more than 64 parts" "$k" render "$tmp/dotted.toml" -o "$tmp/out"
mkdir -p "$tmp/shards"
printf '[video]\nsize = [64, 36]\nduration = "0.2s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/small.toml"
# (2000 parts: under the manifest's 16 KiB, which a larger file fails first)
python3 -c "print('a' + '.a' * 2000 + ' = 1')" >"$tmp/shards/small.shard-1-of-1.toml"
expect2 "dotted key in a shard manifest" "a dotted key of more than 64 parts" "$k" merge "$tmp/small.toml" -o "$tmp/shards"
# A manifest saying of = 2147483647 ran into bad_alloc listing the missing shards.
rm -f "$tmp/shards"/*
"$k" render "$tmp/small.toml" --shard 1/2 -o "$tmp/shards" --quiet 2>"$tmp/err" || bad "shard render: $(cat "$tmp/err")"
sed -i 's/^of = 2$/of = 2147483647/' "$tmp/shards/small.shard-1-of-2.toml"
expect2 "manifest of = 2147483647" "of = 2147483647: a shard count from 1 to 100000" "$k" merge "$tmp/small.toml" -o "$tmp/shards"
python3 -c "print('x = ' + '[' * 100000)" >"$tmp/deep.toml"
expect2 "deep nesting" "nested more than 64 deep" "$k" render "$tmp/deep.toml" -o "$tmp/out"
head -c 2000000 /dev/zero | tr '\0' '\n' >"$tmp/huge.toml"
expect2 "a 2 MB scene" "at most 1048576 bytes" "$k" render "$tmp/huge.toml" -o "$tmp/out"

# A FIFO as a scene must not hang.
mkfifo "$tmp/fifo.toml"
expect2 "FIFO scene" "not a regular file" "$k" render "$tmp/fifo.toml" -o "$tmp/out"

# File-system errors caused by a name are located usage errors.
long=$(printf 's%.0s' $(seq 300))
expect2 "--style with a name too long" "File name too long" "$k" render scenes/thesis/fig-4-1.toml -o "$tmp/out" --style "$long.toml"
expect2 "--style, a name too long" "is not a style name" "$k" render scenes/thesis/fig-4-1.toml -o "$tmp/out" --style "$long"
expect2 "a scene path too long" "$long" "$k" render "$tmp/$long.toml" -o "$tmp/out"

# Numeric options are range-checked, NaN included.
for opt in "--max-pixels nan" "--max-pixels inf" "--max-pixels 1e300" "--max-steps nan" "--max-frames 0" "--dpi nan"; do
    # shellcheck disable=SC2086
    expect2 "render $opt" "${opt%% *}" "$k" render scenes/thesis/fig-4-1.toml -o "$tmp/out" $opt
done
expect2 "compare --max-rms nan" "--max-rms" "$k" compare a.png b.png --max-rms nan
expect2 "compare --dpi nan" "--dpi" "$k" compare a.png b.png --dpi nan
expect2 "bench video --width 100000" "--width" "$k" bench video --width 100000
expect2 "bench video --height 101" "--height" "$k" bench video --height 101
expect2 "simulate --t-end inf" "--t-end" "$k" simulate --t-end inf --samples 10
expect2 "simulate --tol nan" "--tol" "$k" simulate --t-end 1 --samples 10 --tol nan --method dopri5

# lyapunov: an int overflow and .back() on an empty vector before the range checks.
expect2 "lyapunov --t-end 1e300" "--t-end" "$k" lyapunov --t-end 1e300
expect2 "lyapunov --renormalise 1e-300" "--renormalise" "$k" lyapunov --renormalise 1e-300
expect2 "lyapunov --t-end nan" "--t-end" "$k" lyapunov --t-end nan
expect2 "lyapunov at 1e9 rad/s" "integration steps" "$k" lyapunov --dphi0 1e9 --t-end 100
# flipmap: memory and steps bounded before work starts.
expect2 "flipmap --size 20000" "--size 20000" "$k" flipmap --size 20000 --t-max 1e5 -o "$tmp/f.csv"
expect2 "flipmap --t-max 1e5" "integration steps" "$k" flipmap --size 2000 --t-max 1e5 -o "$tmp/f.csv"
expect2 "flipmap --tol nan" "--tol" "$k" flipmap --size 20 --tol nan -o "$tmp/f.csv"
[ ! -e "$tmp/f.csv" ] && ok || bad "a refused flipmap wrote its output"

# A phase portrait of 100 000 starts, refused before work (clouds: tests/bad-scenes/absurd-clouds.toml).
python3 -c "print('[[panel]]\nkind = \"phase-portrait\"\ncurves = \"trajectories\"\nstarts = [' + ', '.join(['[0.1, 1]'] * 100000) + ']')" >"$tmp/starts.toml"
expect2 "100 000 starts" "at most 1000" "$k" render "$tmp/starts.toml" -o "$tmp/out"

# compare: images checked against --max-image-pixels before they are decoded; a rasteriser
# error is an error, never a 0 x 0 image that matches another.
py=$(dirname "${BASH_SOURCE[0]}")/hostile_images.py
python3 "$py" png-big "$tmp/big.png"
expect2 "a 12 000² PNG of 100 KB" "12000 x 12000 pixels; at most 1e+08" "$k" compare "$tmp/big.png" "$tmp/big.png"
# Memory limits (ulimit -v) leave no room for AddressSanitizer's shadow memory, so the sanitized
# suite (which sets ASAN_OPTIONS) skips them. The limit is set in a subshell; the check is here.
if [ -z "${ASAN_OPTIONS:-}" ]; then
    (ulimit -v 400000; exec "$k" compare "$tmp/big.png" "$tmp/big.png" --max-image-pixels 1e9) >/dev/null 2>"$tmp/err"
    rc=$?
    [ "$rc" -eq 2 ] && grep -q "out of memory" "$tmp/err" && ! grep -q "internal error" "$tmp/err" && ok ||
        bad "out of memory decoding an image: exit $rc: $(head -c 300 "$tmp/err")"
fi
printf '<svg xmlns="http://www.w3.org/2000/svg" width="30000" height="30000"/>' >"$tmp/big.svg"
expect2 "a 30 000² SVG" "30000 x 30000 pixels" "$k" compare "$tmp/big.svg" "$tmp/big.svg"
cat >"$tmp/lol.svg" <<'SVG'
<?xml version="1.0"?>
<!DOCTYPE svg [
<!ENTITY a "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa">
<!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
<!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">
<!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">
]>
<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10"><text>&d;&d;&d;&d;&d;&d;&d;&d;</text></svg>
SVG
expect2 "an entity blow-up" "declares XML entities" "$k" compare "$tmp/lol.svg" "$tmp/lol.svg"
python3 "$py" pdf-20000-0 "$tmp/black.pdf"
python3 "$py" pdf-20000-1 "$tmp/white.pdf"
expect2 "two different posters wider than 32767 px" "32767 a side" "$k" compare "$tmp/black.pdf" "$tmp/white.pdf" --dpi 150
python3 "$py" pdf-300-0 "$tmp/small-black.pdf"
python3 "$py" pdf-300-1 "$tmp/small-white.pdf"
"$k" compare "$tmp/small-black.pdf" "$tmp/small-white.pdf" --dpi 150 >/dev/null 2>&1
[ $? -eq 1 ] && ok || bad "two different small PDFs are not 'different'"
mkfifo "$tmp/fifo.png"
expect2 "a FIFO as an image" "not a regular file" "$k" compare "$tmp/fifo.png" "$tmp/fifo.png"
expect2 "a missing image" "missing.png" "$k" compare "$tmp/missing.png" "$tmp/big.png"
# Memory that runs out is a failure of the run that says so (exit 1), not an internal error.
if [ -z "${ASAN_OPTIONS:-}" ]; then
    (ulimit -v 300000; exec "$k" simulate --t-end 1 --samples 20000000 -o /dev/null) >/dev/null 2>"$tmp/err"
    rc=$?
    [ "$rc" -eq 1 ] && grep -q "kyvadlo: failed: out of memory" "$tmp/err" && ok || bad "out of memory: exit $rc: $(head -c 300 "$tmp/err")"
fi
# Damaged files say what the reader found, in kyvadlo's one line (no library's chatter).
python3 "$py" png-crc "$tmp/crc.png"
python3 "$py" png-truncated "$tmp/cut.png"
python3 "$py" pdf-no-pages "$tmp/nopages.pdf"
for f in crc.png cut.png nopages.pdf; do
    want="not a valid PNG ("
    [ "$f" = nopages.pdf ] && want="the PDF has no pages"
    expect2 "a damaged $f" "$want" "$k" compare "$tmp/$f" "$tmp/$f"
    [ "$(wc -l <"$tmp/err")" -eq 1 ] && ok || bad "a damaged $f: more than one line: $(head -c 400 "$tmp/err")"
done
grep -q "CRC error" <("$k" compare "$tmp/crc.png" "$tmp/crc.png" 2>&1) && ok || bad "a bad checksum is not named as one"
# --diff at a folder is refused before anything is decoded (the images here could not be).
mkdir -p "$tmp/a-folder"
expect2 "compare --diff at a folder" "--diff" "$k" compare "$tmp/crc.png" "$tmp/crc.png" --diff "$tmp/a-folder"

# compare --scenes: key frames at --dpi 2400 are under the pixel limit like a figure.
expect2 "key frames at 2400 dpi" "key frames of 21333 x 12000 pixels" "$k" compare --scenes scenes/teaching/01-large-amplitude.toml \
    --references "$tmp/refs" -o "$tmp/cmp" --dpi 2400

# The report: created with its folder, every name escaped; an unwritable one is an error (2).
mkdir -p "$tmp/evil"
printf '[scene]\nname = "x\\" onerror=\\"alert(1)\\" <b>"\nsize = ["3cm", "2cm"]\n[[panel]]\nkind = "rig-simple"\n' >"$tmp/evil/a.toml"
"$k" compare --scenes "$tmp/evil/a.toml" --references "$tmp/refs" -o "$tmp/cmp" --report "$tmp/rep/sub/report.html" >"$tmp/stdout" 2>&1
rc=$?
[ "$rc" -eq 1 ] && grep -q "no reference.*--update-references" "$tmp/stdout" && ok || bad "no reference: exit $rc: $(cat "$tmp/stdout")"
"$k" compare --scenes "$tmp/evil/a.toml" --references "$tmp/refs" -o "$tmp/cmp" --update-references >/dev/null 2>&1
sed -i 's/kind = "rig-simple"/kind = "rig-simple"\nphi = 0.1/' "$tmp/evil/a.toml"
"$k" compare --scenes "$tmp/evil/a.toml" --references "$tmp/refs" -o "$tmp/cmp" --report "$tmp/rep/sub/report.html" >/dev/null 2>&1
rc=$?
if [ "$rc" -eq 1 ] && grep -q "&quot; onerror=&quot;" "$tmp/rep/sub/report.html" && grep -q "<img src=" "$tmp/rep/sub/report.html" &&
    ! grep -q '" onerror="' "$tmp/rep/sub/report.html" && ! grep -q "<b>" "$tmp/rep/sub/report.html"; then ok; else
    bad "report: exit $rc: $(cat "$tmp/rep/sub/report.html" 2>&1)"
fi
echo x >"$tmp/a-file"
expect2 "an unwritable report" "a-file" "$k" compare --scenes "$tmp/evil/a.toml" --references "$tmp/refs" -o "$tmp/cmp" \
    --report "$tmp/a-file/report.html"

finish hostile
