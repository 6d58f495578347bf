#!/usr/bin/env bash
# No terminal escape reaches the terminal: hostile input holding ESC, BEL and other control
# bytes goes through many error paths (scene values, keys, kinds, style names, markup, file
# names, a folder of scenes, shard manifests' fields, command-line values, the compare report),
# and no output (stdout and stderr, the report) may hold a byte below 0x20 other than a newline.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here/.." || exit 1

e=$'\033]0;pwned\007\033[2J\033[31m\010\r'   # ESC, BEL, backspace, carriage return
# The same as TOML escapes (with a C1 CSI), its backslashes doubled for printf and sed.
u='\\u001b]0;pwned\\u0007\\u001b[2J\\u009b31m\\u000d'
mkdir -p "$tmp/s" "$tmp/out"

# clean NAME COMMAND...: the command ends (any status but a crash or a timeout) and nothing it
# printed holds a control byte other than a newline (C0, DEL, or a C1 character in UTF-8).
clean() {
    local name=$1
    shift
    timeout 60 "$@" >"$tmp/all" 2>&1
    local rc=$?
    if [ "$rc" -ge 124 ]; then bad "$name: exit $rc: $(head -c 300 "$tmp/all" | od -c | head -5)"
    elif LC_ALL=C grep -qaP '[\x01-\x09\x0b-\x1f\x7f]|\xc2[\x80-\x9f]' "$tmp/all"; then bad "$name: a control byte in: $(head -c 300 "$tmp/all" | od -c | head -8)"
    elif [ ! -s "$tmp/all" ] && [ "$rc" -ne 0 ]; then bad "$name: exit $rc without a message"
    else ok; fi
}
# in_scene NAME FORMAT [ARG]: a scene of printf FORMAT (with ARG), rendered through clean.
in_scene() {
    printf "$2" "${3-}" >"$tmp/s/scene.toml"
    clean "$1" "$k" render "$tmp/s/scene.toml" -o "$tmp/out"
}
fig='[[panel]]\nkind = "phase-portrait"\n'

in_scene "a choice's value" "[video]\npreset = \"$u\"\n[[panel]]\nkind = \"pendulum\"\n"
in_scene "a quantity's value" "[scene]\nsize = [\"$u\", 1]\n$fig"
in_scene "a key" "[scene]\n\"$u\" = 1\n$fig"
in_scene "a table's name" "[\"$u\"]\nx = 1\n$fig"
in_scene "a panel's kind" "[[panel]]\nkind = \"$u\"\n"
in_scene "a model's kind" "[model]\nkind = \"$u\"\n$fig"
in_scene "a style name" "[scene]\nstyle = \"$u\"\n$fig"
in_scene "a style file name" "[scene]\nstyle = \"$u.toml\"\n$fig"
in_scene "markup" "[scene]\ntitle = \"<b>$u</i>\"\nshow_title = true\n$fig"
in_scene "a scene's name" "[scene]\nname = \"$u\"\n$fig"
in_scene "a data file's name" "[[panel]]\nkind = \"data\"\n[[panel.curve]]\nfile = \"$u.csv\"\nx = \"$u\"\ny = \"b\"\n"
printf 'a,b\n0,1\n' >"$tmp/s/d.csv"
in_scene "a data column's name" "[[panel]]\nkind = \"data\"\n[[panel.curve]]\nfile = \"d.csv\"\nx = \"$u\"\ny = \"b\"\nwhere = { \"$u\" = \"$u\" }\n"
in_scene "raw control bytes in a scene" "[[panel]]\nkind = \"phase-portrait\"\ntitle = \"%s\"\n" "$e"
in_scene "raw control bytes in a key" '%s = 1\n' "$e"

# File names: a scene named with escapes, missing and present; a folder of such scenes.
clean "a missing scene's name" "$k" render "$tmp/s/$e.toml" -o "$tmp/out"
mkdir -p "$tmp/dir" "$tmp/dir2"
printf '[[panel]]\nkind = "phase-portrait"\n' >"$tmp/s/$e.toml"
clean "a scene's stem as its name" "$k" render "$tmp/s/$e.toml" -o "$tmp/out"
printf '[scene]\nname = "good"\nsize = ["3cm", "2cm"]\n[[panel]]\nkind = "rig-simple"\n' >"$tmp/dir/$e.toml"
printf '[[panel]]\nkind = "nope"\n' >"$tmp/dir/x$e.toml"
clean "a scene file named with escapes" "$k" render "$tmp/dir/$e.toml" -o "$tmp/out/$e"
clean "compare --scenes DIR" "$k" compare --scenes "$tmp/dir" --references "$tmp/refs" -o "$tmp/cmp"
# The report and the lines of a batch quote the references' and work folders' names.
cp "$tmp/dir/$e.toml" "$tmp/dir2/"
clean "compare, no references" "$k" compare --scenes "$tmp/dir2" --references "$tmp/refs$e" -o "$tmp/cmp$e" --report "$tmp/report.html"
clean "the compare report" cat "$tmp/report.html"
grep -q 'refs\\x1b' "$tmp/report.html" && ok || bad "the report does not name the references: $(cat "$tmp/report.html")"
clean "compare --update-references" "$k" compare --scenes "$tmp/dir2" --references "$tmp/refs$e" -o "$tmp/cmp$e" --update-references
sed -i 's/kind = "rig-simple"/kind = "rig-simple"\nphi = 0.1/' "$tmp/dir2/$e.toml"
clean "compare, different" "$k" compare --scenes "$tmp/dir2" --references "$tmp/refs$e" -o "$tmp/cmp$e" --report "$tmp/report.html"
clean "the compare report, different" cat "$tmp/report.html"
grep -q '<img src="./cmp%1B%5D0%3Bpwned%07' "$tmp/report.html" && ok || bad "the difference image's link: $(grep img "$tmp/report.html")"
clean "images named with escapes" "$k" compare "$tmp/$e.png" "$tmp/b$e.png"

# Command-line values.
printf '[video]\nsize = [64, 36]\nduration = "0.2s"\n[[panel]]\nkind = "pendulum"\nstarts = [["30deg", 0]]\n' >"$tmp/small.toml"
clean "--lang" "$k" render "$tmp/small.toml" -o "$tmp/out" --lang "$e"
clean "--style NAME" "$k" render "$tmp/small.toml" -o "$tmp/out" --style "$e"
clean "--style FILE" "$k" render "$tmp/small.toml" -o "$tmp/out" --style "$e.toml"
clean "--format" "$k" render "$tmp/small.toml" -o "$tmp/out" --format "$e"
clean "an unknown option" "$k" render "$tmp/small.toml" "--$e"
clean "simulate --method" "$k" simulate --method "$e"
clean "explain a kind" "$k" explain "$e"

# Shard manifests: each field in turn holds escapes.
"$k" render "$tmp/small.toml" --shard 1/1 -o "$tmp/shards" --quiet 2>"$tmp/err" || bad "shard render: $(cat "$tmp/err")"
m="$tmp/shards/small.shard-1-of-1.toml"
cp "$m" "$tmp/manifest"
for field in kyvadlo scene_file scene_hash kind fingerprint part_hash part style lang quality format; do
    cp "$tmp/manifest" "$m"
    sed -i -E "s/^($field = \")[^\"]*/\1$u/" "$m"
    grep -q "^$field = \"\\\\u001b" "$m" || { bad "the manifest has no field $field"; continue; }
    clean "manifest $field" "$k" merge "$tmp/small.toml" -o "$tmp/shards"
done

finish hostile-escapes
