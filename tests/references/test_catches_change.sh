#!/usr/bin/env bash
# A deliberately changed rendering (a wrong colour; a moved label) must fail the comparison
# with its reference and leave a readable side-by-side image.
set -u
k=${KYVADLO:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # name, style file
    "$k" compare --scenes scenes/thesis/fig-4-1.toml --references tests/references -o "$tmp/$1" --style "$2" --dpi 50 >"$tmp/$1.log"
    local rc=$?
    if [ "$rc" -ne 1 ]; then echo "FAIL: $1: compare exited $rc, wanted 1"; cat "$tmp/$1.log"; fail=1; return; fi
    if [ ! -s "$tmp/$1/fig-4-1.diff.png" ]; then echo "FAIL: $1: no side-by-side image"; fail=1; return; fi
    grep -q "expected | difference | actual: " "$tmp/$1.log" || { echo "FAIL: $1: the diff's path was not printed"; fail=1; }
}
# A wrong colour: the separatrix drawn in green.
sed 's/^highlight = .*/highlight = "#00aa00"/' styles/test.toml >"$tmp/wrong-colour.toml"
check wrong-colour "$tmp/wrong-colour.toml"
# Moved labels: tick labels one point larger shift every label.
sed 's/^tick_font_size = .*/tick_font_size = "9pt"/' styles/test.toml >"$tmp/moved-label.toml"
check moved-label "$tmp/moved-label.toml"
# And the unchanged style passes.
"$k" compare --scenes scenes/thesis/fig-4-1.toml --references tests/references -o "$tmp/same" --style styles/test.toml --dpi 50 >/dev/null \
    || { echo "FAIL: the unchanged rendering differs from its reference"; fail=1; }
[ "$fail" -eq 0 ] && echo "3 passed, 0 failed"
exit "$fail"
