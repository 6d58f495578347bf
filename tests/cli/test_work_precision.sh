#!/usr/bin/env bash
# kyvadlo bench accuracy's diagram is a scene: it writes the points it shows (work-precision.csv)
# and a scene of data panels (work-precision.toml) beside accuracy.csv, renders it as `kyvadlo
# render` does, and `kyvadlo render` of that scene gives the same bytes; --style restyles it, a
# peer's series join with looks of their own, a bad --style stops the run before anything.
#   KYVADLO=build/ci/src/kyvadlo bash tests/cli/test_work_precision.sh
. "$(dirname "$0")/lib.sh"

a=$tmp/acc
small=(--samples 30 --repeat 1 --long-periods 10)
# A peer's points for two cases (one off the log scale), as bench/scipy_accuracy.py writes them.
printf 'tool,case,method,param,error,ms,rhs_evals\nscipy,simple 90 deg,RK45,tol 1e-06,2.5e-06,3.5,900\nscipy,simple 90 deg,RK45,tol 1e-08,4e-08,6.5,2100\nscipy,simple 10 deg,RK45,tol 1e-06,nan,2,10\n' >"$tmp/peer.csv"
if "$k" bench accuracy "${small[@]}" --peer "$tmp/peer.csv" -o "$a" >"$tmp/log" 2>&1; then ok; else bad "bench accuracy failed: $(tail -5 "$tmp/log")"; fi
for f in accuracy.csv accuracy.md work-precision.csv work-precision.toml work-precision.svg work-precision.png; do
    [ -s "$a/$f" ] && ok || bad "no $f"
done

# The diagram's data: the shown points only (finite errors in (0, 10), times > 0), every one of them.
awk -F, 'NR > 1 && !($4 > 0 && $4 < 10 && $5 > 0) { bad = 1 } END { exit bad }' "$a/work-precision.csv" && ok \
    || bad "work-precision.csv holds a point a log-log diagram cannot show"
shown=$(awk -F, 'NR > 1 && $3 != "auto" && $5 + 0 > 0 && $5 + 0 < 10 && $6 + 0 > 0' "$a/accuracy.csv" | wc -l)
[ "$(($(wc -l <"$a/work-precision.csv") - 1))" -eq "$shown" ] && ok \
    || bad "work-precision.csv has $(($(wc -l <"$a/work-precision.csv") - 1)) points, accuracy.csv $shown that can be shown"
grep -q '^scipy,simple 90 deg,RK45,2.5' "$a/work-precision.csv" && ok || bad "the peer's point is not in work-precision.csv"
grep -q '^scipy,simple 10 deg' "$a/work-precision.csv" && bad "the peer's NaN point is in work-precision.csv" || ok

# The scene: a data panel a case, titled by it, a legend entry a series (the peer's among them),
# each series one colour, dash and marker, the thesis style by default.
cases=$(awk -F, 'NR > 1 { print $2 }' "$a/accuracy.csv" | sort -u | wc -l)
[ "$(grep -c '^kind = "data"' "$a/work-precision.toml")" -eq "$cases" ] && ok || bad "not one data panel a case ($cases)"
[ "$(grep -c '^\[\[panel.entry\]\]' "$a/work-precision.toml")" -eq "$(awk -F, 'NR > 1 && $3 != "auto" { print $1 " " $3 }' "$a/accuracy.csv" | sort -u | wc -l)" ] \
    && ok || bad "not one legend entry a tool's method"
grep -q '^label = "scipy RK45"' "$a/work-precision.toml" && ok || bad "the peer's series has no legend entry"
grep -q '^where = { case = "simple 90 deg", tool = "scipy", method = "RK45" }' "$a/work-precision.toml" && ok || bad "the peer's curve is missing"
grep -q '^style = "thesis"' "$a/work-precision.toml" && ok || bad "the scene does not name the thesis style"
looks=$(awk '/^\[\[panel.entry\]\]/ { e = 1; next } e && /^(color|dash|marker) = / { l = l $0 " " } e && /^$/ { print l; l = "" } END { print l }' "$a/work-precision.toml" | grep -c .)
[ "$(awk '/^\[\[panel.entry\]\]/ { e = 1; next } e && /^color = / { print }' "$a/work-precision.toml" | sort -u | wc -l)" -eq "$looks" ] && ok \
    || bad "two series share a colour"

# kyvadlo render of the written scene gives the bench's bytes.
if "$k" render "$a/work-precision.toml" -o "$tmp/again" --quiet; then
    cmp -s "$a/work-precision.png" "$tmp/again/work-precision.png" && ok || bad "render of work-precision.toml gives another PNG"
    cmp -s "$a/work-precision.svg" "$tmp/again/work-precision.svg" && ok || bad "render of work-precision.toml gives another SVG"
else
    bad "kyvadlo render work-precision.toml failed"
fi

# --style: the scene names it and the diagram is drawn in it.
if "$k" bench accuracy "${small[@]}" --style test -o "$tmp/styled" >"$tmp/log" 2>&1; then
    grep -q '^style = "test"' "$tmp/styled/work-precision.toml" && ok || bad "--style test is not in the scene"
    cmp -s "$a/work-precision.png" "$tmp/styled/work-precision.png" && bad "--style test draws the thesis picture" || ok
else
    bad "bench accuracy --style test failed: $(tail -3 "$tmp/log")"
fi
# The page is 200 x 170 pt a case for 10 pt text, and grows with a style's text (slides: 20 pt).
grep -q '^size = \[600, 680\]' "$a/work-precision.toml" && ok || bad "the thesis page is not 600 x 680 pt"
if "$k" bench accuracy "${small[@]}" --style slides -o "$tmp/slides" >"$tmp/log" 2>&1; then
    grep -q '^size = \[1200, 1360\]' "$tmp/slides/work-precision.toml" && ok || bad "the slides page did not grow: $(grep '^size' "$tmp/slides/work-precision.toml")"
else bad "bench accuracy --style slides failed"; fi
# A bad style is refused at once: exit 2, nothing written.
rc=0
"$k" bench accuracy "${small[@]}" --style no-such-style -o "$tmp/nostyle" >"$tmp/log" 2>&1 || rc=$?
[ "$rc" -eq 2 ] && ok || bad "--style no-such-style: exit $rc, expected 2"
grep -q "no-such-style" "$tmp/log" && ok || bad "--style no-such-style: the message does not name it: $(cat "$tmp/log")"
[ ! -e "$tmp/nostyle" ] && ok || bad "--style no-such-style wrote $(ls "$tmp/nostyle")"

finish work-precision
