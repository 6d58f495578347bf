#!/usr/bin/env bash
# A legend or a page [[text]] that covers something drawn: a warning at the legend key's or the
# [[text]]'s file:line:column, the figure still written (exit 0), exit 1 under --strict; a
# legend = "best" or a text on empty page gives none. A unit on a unitless data column is an
# error naming the column (exit 2); one on a column given a unit is accepted.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# A swing from 30° starts at the top left: a legend there covers it.
series='[[panel.curve]]\nquantity = "phi"\nstart = ["30deg", 0]\nlabel = "small"\n'
printf '[scene]\nstyle = "test"\nformats = ["svg"]\n[[panel]]\nkind = "time-series"\nlegend = "top-left"\nx = { range = ["0s", "4s"] }\n'"$series" >"$tmp/tl.toml"
"$k" render "$tmp/tl.toml" -o "$tmp/o1" --quiet 2>"$tmp/e1"
[ $? -eq 0 ] && [ -s "$tmp/o1/tl.svg" ] && ok || bad "a covering legend stops the render: $(cat "$tmp/e1")"
grep -qE "^kyvadlo: warning: $tmp/tl.toml:6:10: legend: the legend covers about [0-9]+ pt of curve of \[\[panel\]\] 1; give legend = \"best\"" "$tmp/e1" &&
  ok || bad "legend warning: $(cat "$tmp/e1")"
"$k" render "$tmp/tl.toml" -o "$tmp/o2" --quiet --strict 2>"$tmp/e2"
[ $? -eq 1 ] && [ -s "$tmp/o2/tl.svg" ] && ok || bad "--strict with a covering legend: $(cat "$tmp/e2")"
# The same legend placed by "best" covers nothing of this curve: no warning.
sed 's/legend = "top-left"/legend = "best"/' "$tmp/tl.toml" >"$tmp/best.toml"
"$k" render "$tmp/best.toml" -o "$tmp/o3" --quiet --strict 2>"$tmp/e3" && ! grep -q warning "$tmp/e3" && ok || bad "best warns: $(cat "$tmp/e3")"
# A page text over the plot's curve and one over the other text; one in an empty corner is quiet.
printf '[scene]\nstyle = "test"\nformats = ["svg"]\n[[panel]]\nkind = "time-series"\nposition = [0, 0, 1, 0.8]\nx = { range = ["0s", "4s"] }\n'"${series%label*}"'[[text]]\ntext = "over the curve"\nposition = [0.12, 0.08]\n[[text]]\ntext = "caption"\nposition = [0.5, 0.93]\n[[text]]\ntext = "caption too"\nposition = [0.52, 0.93]\n' >"$tmp/text.toml"
"$k" render "$tmp/text.toml" -o "$tmp/o4" --quiet 2>"$tmp/e4"
grep -qE "^kyvadlo: warning: $tmp/text.toml:11:1: \[\[text\]\]: the text covers about [0-9]+ pt of curve" "$tmp/e4" && ok || bad "text over the curve: $(cat "$tmp/e4")"
grep -qF "kyvadlo: warning: $tmp/text.toml:14:1: [[text]]: the text covers 1 text" "$tmp/e4" &&
  grep -qF "kyvadlo: warning: $tmp/text.toml:17:1: [[text]]: the text covers 1 text" "$tmp/e4" && ok || bad "texts over each other: $(cat "$tmp/e4")"
[ "$(grep -c warning "$tmp/e4")" -eq 3 ] && ok || bad "expected 3 warnings: $(cat "$tmp/e4")"
# Units on a data column without one: exit 2, the column named; with x_unit the same range works.
printf 't_lab,angle\n0,0.5\n1,0.25\n2,-0.1\n' >"$tmp/lab.csv"
printf '[[panel]]\nkind = "data"\nx = { range = ["0s", "2s"] }\n[[panel.curve]]\nfile = "lab.csv"\nx = "t_lab"\ny = "angle"\n' >"$tmp/lab.toml"
"$k" render "$tmp/lab.toml" -o "$tmp/o5" --quiet --format svg 2>"$tmp/e5"
[ $? -eq 2 ] && grep -qxF "kyvadlo: error: $tmp/lab.toml:3:16: [[panel]] 1.x: range: '0s' is not a plain number: the x column 't_lab' has no unit; give it one with x_unit = \"s\" (or \"rad\", ...) on its [[panel.curve]], or a header 't_lab [s]'" "$tmp/e5" &&
  [ ! -e "$tmp/o5/lab.svg" ] && ok || bad "unitless column: $(cat "$tmp/e5")"
printf '[[panel]]\nkind = "data"\nx = { range = ["0s", "2s"] }\n[[panel.curve]]\nfile = "lab.csv"\nx = "t_lab"\ny = "angle"\nx_unit = "s"\ny_unit = "rad"\n[[panel.annotation]]\nkind = "line"\ny = "10deg"\n' >"$tmp/lab2.toml"
"$k" render "$tmp/lab2.toml" -o "$tmp/o6" --quiet --format svg 2>"$tmp/e6" && [ -s "$tmp/o6/lab2.svg" ] && ok || bad "x_unit: $(cat "$tmp/e6")"
finish overlaps
