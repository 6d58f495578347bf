#!/usr/bin/env bash
# The decimal separator of a figure's numbers: with --lang cs (the default) ticks and labels
# write the decimal comma (0,5) and with --lang en the point (0.5); [scene] decimal and a style's
# decimal override the language, [scene]'s the style's.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
scene() {  # $1: extra [scene] lines, $2: extra [style] lines
    printf '[scene]\nstyle = "test"\nformats = ["pdf"]\n%b\n[style]\n%b\n[[panel]]\nkind = "phase-portrait"\nx = { range = [-1.5, 1.5] }\ny = { range = [-1, 1] }\n' "$1" "$2"
}
text_of() {  # $1: scene file, $2...: render options; the PDF's text
    local name
    name=$(basename "$1" .toml)
    rm -rf "$tmp/out"
    "$k" render "$1" -o "$tmp/out" --quiet "${@:2}" || { bad "render $1 $*"; return; }
    pdftotext "$tmp/out/$name.pdf" - 2>/dev/null
}
has() { grep -qF -- "$2" <<<"$1"; }
scene "" "" >"$tmp/plain.toml"

cs=$(text_of "$tmp/plain.toml")
has "$cs" "0,5" && ok || bad "--lang cs: no 0,5 in the ticks"
has "$cs" "0.5" && bad "--lang cs: 0.5 in the ticks" || ok
has "$cs" "−1,5" && ok || bad "--lang cs: no −1,5 (U+2212, comma)"
en=$(text_of "$tmp/plain.toml" --lang en)
has "$en" "0.5" && ok || bad "--lang en: no 0.5 in the ticks"
has "$en" "0,5" && bad "--lang en: 0,5 in the ticks" || ok
has "$en" "−1.5" && ok || bad "--lang en: no −1.5 (U+2212, point)"

scene 'decimal = "point"' "" >"$tmp/point.toml"
t=$(text_of "$tmp/point.toml")
has "$t" "0.5" && ! has "$t" "0,5" && ok || bad "[scene] decimal = \"point\" in cs still writes a comma"
scene "" 'decimal = "comma"' >"$tmp/style-comma.toml"
t=$(text_of "$tmp/style-comma.toml" --lang en)
has "$t" "0,5" && ! has "$t" "0.5" && ok || bad "[style] decimal = \"comma\" in en still writes a point"
scene 'decimal = "point"' 'decimal = "comma"' >"$tmp/both.toml"
t=$(text_of "$tmp/both.toml")
has "$t" "0.5" && ! has "$t" "0,5" && ok || bad "[scene] decimal does not override the style's"

scene 'decimal = "dot"' "" >"$tmp/bad.toml"
"$k" render "$tmp/bad.toml" -o "$tmp/out" --quiet 2>"$tmp/err"
[ $? -eq 2 ] && grep -qF "bad.toml:4:11: [scene]: decimal: 'dot' is not allowed; allowed: comma, point" "$tmp/err" && ok || bad "decimal = \"dot\": $(cat "$tmp/err")"

finish test_decimal
