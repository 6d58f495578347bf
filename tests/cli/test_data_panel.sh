#!/usr/bin/env bash
# The data panel end to end: a CSV written by `kyvadlo simulate` gives the picture the
# time-series panel draws of the same motion; every bad data file and every path out of the
# scene's folder is refused with exit status 2, the scene's file:line:column and nothing
# written; --data-root allows another folder.
#   KYVADLO=build/ci/src/kyvadlo bash tests/cli/test_data_panel.sh
. "$(dirname "$0")/lib.sh"

s=$tmp/scenes
mkdir -p "$s" "$tmp/outside"

# --- the same motion two ways: simulate's CSV in a data panel, and a time-series curve
"$k" simulate --phi0 120deg --t-end 6 --samples 6001 -o "$s/sim.csv" || bad "simulate did not write its CSV"
common='[scene]
size = ["12cm", "6cm"]
[[panel]]
x = { range = [0, 6], label = "t" }
y = { range = [-2.2, 2.2], label = "phi" }'
printf '%s\nkind = "time-series"\n[[panel.curve]]\nquantity = "phi"\nstart = ["120deg", 0]\n' "$common" >"$s/ts.toml"
printf '%s\nkind = "data"\n[[panel.curve]]\nfile = "sim.csv"\nx = "t"\ny = "phi"\n' "$common" >"$s/from-csv.toml"
if "$k" render "$s/ts.toml" "$s/from-csv.toml" --style test --format png --dpi 150 -o "$tmp/same" --quiet; then
    # Both are the closed form, sampled differently (6001 samples against four a pixel): the
    # antialiased edges may differ a little, nothing more.
    if "$k" compare "$tmp/same/ts.png" "$tmp/same/from-csv.png" --threshold 16 --max-pixels 0 --max-rms 0.5 >"$tmp/log"; then ok
    else bad "the data panel's picture of simulate's CSV differs from the time series: $(cat "$tmp/log")"; fi
else
    bad "the two scenes of one motion do not render"
fi

# --- bad data files: exit 2, the message, the place of the key in the scene, nothing written
# refused NAME KEY EXPECTED [render options...]: renders $s/NAME.toml (a data panel whose curve
# reads `file`) and checks the error names the line of KEY.
refused() {
    local name=$1 key=$2 expected=$3
    shift 3
    local rc=0 out=$tmp/out-$name line
    "$k" render "$s/$name.toml" -o "$out" --format png "$@" >"$tmp/log" 2>&1 || rc=$?
    line=$(grep -n "^$key = " "$s/$name.toml" | head -1 | cut -d: -f1)
    if [ "$rc" -ne 2 ]; then bad "$name: exit status $rc, expected 2: $(cat "$tmp/log")"
    elif ! grep -qF -- "$s/$name.toml:$line:" "$tmp/log"; then bad "$name: the message does not name $name.toml:$line: $(cat "$tmp/log")"
    elif ! grep -qF -- "$expected" "$tmp/log"; then bad "$name: expected '$expected' in: $(cat "$tmp/log")"
    elif [ -e "$out/$name.png" ]; then bad "$name: wrote a picture"
    else ok; fi
}
scene() {  # scene NAME FILE [X] [Y]
    printf '[[panel]]\nkind = "data"\n[[panel.curve]]\nfile = "%s"\nx = "%s"\ny = "%s"\n' "$2" "${3:-t}" "${4:-phi}" >"$s/$1.toml"
}

scene missing nope.csv
refused missing file "nope.csv: cannot find the data file"

scene column sim.csv t psi
refused column y "no column 'psi'; the header has: t, phi, dphi, energy"

# A hostile cell: an escape sequence (quoted as \x1b) and far more than a message should quote.
printf 't,phi\n0,1\n1,\033[31m%s\n' "$(head -c 300 /dev/zero | tr '\0' 'x')" >"$s/cell.csv"
scene cell cell.csv
refused cell file "cell.csv:3: column 'phi': '\\x1b[31mxxxxxxxxxxxxxxxxxxx...' is not a finite number"
if grep -q $'\033' "$tmp/log"; then bad "cell: the message quotes the escape character"; else ok; fi

truncate -s $((64 * 1024 * 1024 + 1)) "$s/huge.csv"
scene huge huge.csv
refused huge file "67108865 bytes; the data file may have at most 67108864 bytes"

awk 'BEGIN { print "t,phi"; for (i = 0; i <= 2000000; ++i) print i ",0" }' >"$s/rows.csv"
scene rows rows.csv
refused rows file "more than 2000000 rows"

: >"$s/empty.csv"
scene empty empty.csv
refused empty file "empty.csv: the file is empty"

printf 't,phi,dphi\n' >"$s/header.csv"
scene header header.csv
refused header file "header.csv: only a header row"

printf 't,phi\n0,1\n1,2,3\n' >"$s/ragged.csv"
scene ragged ragged.csv
refused ragged file "ragged.csv:3: 3 cells where the header has 2 columns"

# --- where: a tidy file's rows picked by their text cells
printf 'method , case,x,y\ndopri5,"a b",1,10\nrk4,a b,2,oops\n"dopri5", a b ,3,30\ndopri5,c,x,y\ndopri5,a b,4,40\n' >"$s/tidy.csv"
tidy() {  # tidy NAME WHERE [MORE]: a data panel of tidy.csv's x and y with `where = WHERE`
    printf '[[panel]]\nkind = "data"\nx = { range = [0, 5] }\ny = { range = [0, 50] }\n[[panel.curve]]\nfile = "tidy.csv"\nx = "x"\ny = "y"\nwhere = %s\n%b' "$2" "${3:-}" >"$s/$1.toml"
}
# Three rows have method dopri5 and case "a b" once the reader's spaces and quotes are gone;
# the rk4 row's and the c row's cells are no numbers and are not read. The picture is the one
# of those three points written alone.
tidy kept '{ method = "dopri5", case = "a b" }' 'marker = "circle"\n'
printf 'x,y\n1,10\n3,30\n4,40\n' >"$s/three.csv"
printf '[[panel]]\nkind = "data"\nx = { range = [0, 5] }\ny = { range = [0, 50] }\n[[panel.curve]]\nfile = "three.csv"\nx = "x"\ny = "y"\nmarker = "circle"\n' >"$s/three.toml"
if "$k" render "$s/kept.toml" "$s/three.toml" --style test --format png -o "$tmp/where" --quiet; then
    cmp -s "$tmp/where/kept.png" "$tmp/where/three.png" && ok || bad "where: the kept rows do not give the picture of those rows alone"
    "$k" compare "$tmp/where/kept.png" "$tmp/where/three.png" >/dev/null 2>&1 && ok || bad "where: the pictures differ"
else
    bad "where: a tidy file's rows are refused"
fi
# The same file without the marker differs (the markers are drawn).
tidy plain '{ method = "dopri5", case = "a b" }'
if "$k" render "$s/plain.toml" --style test --format png -o "$tmp/where" --quiet; then
    cmp -s "$tmp/where/kept.png" "$tmp/where/plain.png" && bad "marker: the markers draw nothing" || ok
else bad "where: the plain curve is refused"; fi
# marker_size sizes them.
tidy big '{ method = "dopri5", case = "a b" }' 'marker = "circle"\nmarker_size = "8pt"\n'
if "$k" render "$s/big.toml" --style test --format png -o "$tmp/where" --quiet; then
    cmp -s "$tmp/where/kept.png" "$tmp/where/big.png" && bad "marker_size: the size changes nothing" || ok
else bad "marker_size: refused"; fi
tidy sizeonly '{ method = "dopri5", case = "a b" }' 'marker_size = 8\n'
refused sizeonly marker_size "sizes no marker"
# A kept row's cell that is no number stays an error with the data file's line.
tidy rk4 '{ method = "rk4" }'
refused rk4 file "tidy.csv:3: column 'y': 'oops' is not a finite number"
tidy nocolumn '{ method = "dopri5", tool = "kyvadlo" }'
refused nocolumn where "tidy.csv: no column 'tool'; the header has: method, case, x, y"
# The place is the filter's own value, on the where line.
grep -qF "nocolumn.toml:$(grep -n '^where' "$s/nocolumn.toml" | cut -d: -f1):$(($(grep '^where' "$s/nocolumn.toml" | awk '{ print index($0, "\"kyvadlo\"") }'))):" "$tmp/log" && ok \
    || bad "nocolumn: the message does not point at tool's value: $(cat "$tmp/log")"
tidy norow '{ method = "Dopri5" }'
refused norow where "tidy.csv: no row has method = \"Dopri5\" (compared exactly); the column holds \"dopri5\", \"rk4\""
tidy together '{ method = "rk4", case = "c" }'
refused together where "no row has case = \"c\" and method = \"rk4\" together"
tidy number '{ x = 1 }'
refused number where "column 'x': expected the cells' text as a string"
tidy empty-where '{}'
refused empty-where where "an empty table"
tidy noline '{ method = "dopri5", case = "a b" }' 'line = false\n'
refused noline line "false without a marker would draw nothing"
tidy badmarker '{ method = "dopri5", case = "a b" }' 'marker = "star"\n'
refused badmarker marker "allowed: none, circle, square, triangle, diamond"

# --- paths out of the scene's folder
printf 't,phi\n0,0\n1,1\n' >"$tmp/outside/out.csv"
scene absolute "$tmp/outside/out.csv"
refused absolute file "is an absolute path"
scene parent ../outside/out.csv
refused parent file "has a '..' component"
ln -s "$tmp/outside/out.csv" "$s/link.csv"
scene link link.csv
refused link file "outside the scene file's folder"
ln -s "$tmp/outside" "$s/linkdir"
scene linkdir linkdir/out.csv
refused linkdir file "outside the scene file's folder"
# A FIFO would block a reader forever: only regular files are read.
mkfifo "$s/fifo.csv"
scene fifo fifo.csv
refused fifo file "the data file is not a regular file"

# --data-root allows another folder, and only that one.
for name in parent absolute link linkdir; do
    if "$k" render "$s/$name.toml" -o "$tmp/allowed" --format png --quiet --data-root "$tmp"; then
        [ -s "$tmp/allowed/$name.png" ] && ok || bad "$name with --data-root: no picture"
    else bad "$name with --data-root $tmp: refused"; fi
done
refused parent file "outside the --data-root folder" --data-root "$s"
# A link that stays inside the folder is followed.
ln -s sim.csv "$s/inside.csv"
scene inside inside.csv
if "$k" render "$s/inside.toml" -o "$tmp/inside" --format png --quiet && [ -s "$tmp/inside/inside.png" ]; then ok
else bad "a link to a file inside the scene's folder is refused"; fi

# --- bombs and spreadsheet habits: a second line of 32 Mi commas (a 32 MiB file) is refused
# quickly in little memory, not split whole; a byte-order mark and quoted numbers are read.
python3 -c "import sys; sys.stdout.write('t,phi\\n' + ',' * (32 << 20) + '\\n')" >"$s/commas.csv"
scene commas commas.csv
/usr/bin/time -f "%M" -o "$tmp/rss" "$k" render "$s/commas.toml" -o "$tmp/out-commas" --format png >"$tmp/log" 2>&1
rc=$?
rss=$(tail -1 "$tmp/rss")
[ "$rc" -eq 2 ] && grep -q "33554433 cells where the header has 2 columns" "$tmp/log" && [ "$rss" -lt 300000 ] &&
    ok || bad "a row of commas: exit $rc, peak $rss kB: $(cat "$tmp/log")"
printf '\xef\xbb\xbft,phi\n"0","0.5"\n1,"1"\n' >"$s/bom.csv"
scene bom bom.csv
"$k" render "$s/bom.toml" -o "$tmp/out-bom" --format png --quiet && [ -s "$tmp/out-bom/bom.png" ] && ok ||
    bad "a CSV with a byte-order mark and quoted numbers: $("$k" render "$s/bom.toml" -o "$tmp/out-bom" --format png 2>&1)"

# --- annotations on a data panel, placed against the axes fitted to the data: an arrow at the
# first maximum (inside them) draws without a warning, one beyond them warns with their range.
for to in '[0.1, 2.09]' '[25, 2.09]'; do
    printf '[scene]\nsize = ["12cm", "6cm"]\nformats = ["svg"]\n[[panel]]\nkind = "data"\n[[panel.curve]]\nfile = "sim.csv"\nx = "t"\ny = "phi"\n[[panel.annotation]]\nkind = "arrow"\nfrom = [2, 1.5]\nto = %s\ntext = "first maximum"\n[[panel.annotation]]\nkind = "band"\nx = [4, 5]\n' "$to" >"$s/annotated.toml"
    "$k" render "$s/annotated.toml" -o "$tmp/annotated" --quiet 2>"$tmp/err" || bad "annotated data panel: $(cat "$tmp/err")"
    if [ "$to" = '[0.1, 2.09]' ]; then
        ! grep -q "warning" "$tmp/err" && [ -s "$tmp/annotated/annotated.svg" ] && ok || bad "an arrow inside the data's axes warned: $(cat "$tmp/err")"
    else
        grep -q "annotation: to (25, 2.09) lies outside the axes \[0, 6\]" "$tmp/err" && ok || bad "an arrow beyond the data's axes: $(cat "$tmp/err")"
    fi
done

# --- a Czech spreadsheet's file: delimiter = ";" and decimal = "," read the numbers a plain CSV
# holds, so the picture is the same bytes; without them the messages say what to give.
printf 't,phi\n0,1.5\n1,2.25\n2,-0.5\n' >"$s/plain.csv"
printf 't;phi\r\n0;1,5\r\n1;2,25\r\n2;-0,5\r\n' >"$s/cz.csv"
printf '[[panel]]\nkind = "data"\n[[panel.curve]]\nfile = "plain.csv"\nx = "t"\ny = "phi"\n' >"$s/plain.toml"
printf '[[panel]]\nkind = "data"\n[[panel.curve]]\nfile = "cz.csv"\nx = "t"\ny = "phi"\ndelimiter = ";"\ndecimal = ","\n' >"$s/cz.toml"
"$k" render "$s/plain.toml" "$s/cz.toml" --format svg -o "$tmp/cz" --quiet && cmp -s "$tmp/cz/plain.svg" "$tmp/cz/cz.svg" && ok || bad "the ;-separated file with decimal commas differs from the plain CSV"
printf '[[panel]]\nkind = "data"\n[[panel.curve]]\nfile = "cz.csv"\nx = "t"\ny = "phi"\n' >"$s/cz-bare.toml"
"$k" render "$s/cz-bare.toml" --format svg -o "$tmp/cz2" --quiet 2>"$tmp/cz.err"
[ $? -eq 2 ] && grep -qF "cz-bare.toml:5:5: [[panel]] 1, [[panel.curve]] 1: x: cz.csv: no column 't'; the header has: t;phi; the header holds ';', so the file looks semicolon-separated: give delimiter = \";\"" "$tmp/cz.err" && ok || bad "a ;-separated file read as CSV: $(cat "$tmp/cz.err")"
printf '[[panel]]\nkind = "data"\n[[panel.curve]]\nfile = "cz.csv"\nx = "t"\ny = "phi"\ndelimiter = ";"\n' >"$s/cz-dec.toml"
"$k" render "$s/cz-dec.toml" --format svg -o "$tmp/cz3" --quiet 2>"$tmp/cz.err"
[ $? -eq 2 ] && grep -qF "column 'phi': '1,5' is not a finite number; for numbers written with a decimal comma give decimal = \",\"" "$tmp/cz.err" && ok || bad "decimal commas without decimal: $(cat "$tmp/cz.err")"
printf '[[panel]]\nkind = "data"\n[[panel.curve]]\nfile = "plain.csv"\nx = "t"\ny = "phi"\ndecimal = ","\n' >"$s/cz-both.toml"
"$k" render "$s/cz-both.toml" --format svg -o "$tmp/cz4" --quiet 2>"$tmp/cz.err"
[ $? -eq 2 ] && grep -qF "cz-both.toml:7:11: [[panel]] 1, [[panel.curve]] 1: decimal: a decimal comma needs cells separated otherwise" "$tmp/cz.err" && ok || bad "decimal comma with comma delimiter: $(cat "$tmp/cz.err")"
finish data-panel
