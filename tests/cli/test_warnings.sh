#!/usr/bin/env bash
# Starts off a phase portrait's axes: a warning on stderr naming file:line:column and the start,
# with "did you mean 120deg?" where the bare number read as degrees lies inside; the figure is
# still written (exit 0). Starts inside the axes give none.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
printf '[scene]\nstyle = "test"\nformats = ["svg"]\n[[panel]]\nkind = "phase-portrait"\ncurves = "trajectories"\nstarts = [[120, 0], ["30deg", 0], [0.5, 300], ["400deg", 0]]\n' >"$tmp/off.toml"
"$k" render "$tmp/off.toml" -o "$tmp/out" --quiet 2>"$tmp/err"
[ $? -eq 0 ] && [ -s "$tmp/out/off.svg" ] && ok || bad "a scene with starts off the axes is not rendered"
want1="kyvadlo: warning: $tmp/off.toml:7:11: [[panel]] 1: starts: the start [120, 0] lies outside the axes (φ from -3.5 to 3.5 rad, v from -9.391 to 9.391 rad/s); a bare number is rad or rad/s; did you mean 120deg?"
want2="kyvadlo: warning: $tmp/off.toml:7:35: [[panel]] 1: starts: the start [0.5, 300] lies outside the axes (φ from -3.5 to 3.5 rad, v from -9.391 to 9.391 rad/s); a bare number is rad or rad/s; did you mean 300deg/s?"
want3="kyvadlo: warning: $tmp/off.toml:7:47: [[panel]] 1: starts: the start [\"400deg\", 0] lies outside the axes (φ from -3.5 to 3.5 rad, v from -9.391 to 9.391 rad/s); a bare number is rad or rad/s"
grep -qxF -- "$want1" "$tmp/err" && ok || bad "warning for [120, 0]: $(cat "$tmp/err")"
grep -qxF -- "$want2" "$tmp/err" && ok || bad "warning for [0.5, 300]: $(cat "$tmp/err")"
grep -qxF -- "$want3" "$tmp/err" && ok || bad "warning for [\"400deg\", 0] (no hint: it has a unit)"
[ "$(grep -c warning "$tmp/err")" -eq 3 ] && ok || bad "expected 3 warnings: $(cat "$tmp/err")"
# A bare number that in degrees is still off the axes gets no hint.
printf '[[panel]]\nkind = "phase-portrait"\ncurves = "trajectories"\nstarts = [[1000, 0]]\n' >"$tmp/far.toml"
"$k" render "$tmp/far.toml" -o "$tmp/out2" --quiet --format svg 2>"$tmp/err2"
grep -q "the start \[1000, 0\] lies outside the axes" "$tmp/err2" && ! grep -q "did you mean" "$tmp/err2" && ok || bad "1000: $(cat "$tmp/err2")"
# Inside the axes: no warning.
printf '[[panel]]\nkind = "phase-portrait"\ncurves = "trajectories"\nstarts = [["120deg", 0], [2, 1]]\n' >"$tmp/in.toml"
"$k" render "$tmp/in.toml" -o "$tmp/out3" --quiet --format svg 2>"$tmp/err3"
! grep -q "warning" "$tmp/err3" && ok || bad "starts inside the axes warn: $(cat "$tmp/err3")"
# A bare angle beyond a turn in a time series' curve and a trajectory table: the same mistake, warned.
printf '[[panel]]\nkind = "time-series"\nx = { range = ["0s", "4s"] }\n[[panel.curve]]\nquantity = "phi"\nstart = [120, 0]\n' >"$tmp/ts.toml"
"$k" render "$tmp/ts.toml" -o "$tmp/out4" --quiet --format svg 2>"$tmp/err4"
grep -qxF "kyvadlo: warning: $tmp/ts.toml:6:10: [[panel]] 1, [[panel.curve]] 1: start: the angle 120 is a bare number, so 120 rad (19.1 turns); did you mean \"120deg\"?" "$tmp/err4" &&
  [ -s "$tmp/out4/ts.svg" ] && ok || bad "time-series start 120: $(cat "$tmp/err4")"
printf '[[panel]]\nkind = "phase-portrait"\ncurves = "trajectories"\n[[panel.trajectory]]\nstart = [60, 0]\n' >"$tmp/tr.toml"
"$k" render "$tmp/tr.toml" -o "$tmp/out5" --quiet --format svg 2>"$tmp/err5"
grep -qF "tr.toml:5:10: [[panel]] 1, [[panel.trajectory]] 1: start: the angle 60 is a bare number" "$tmp/err5" && ok || bad "trajectory start 60: $(cat "$tmp/err5")"
# A labelled curve in a panel without legend: its label is drawn nowhere.
printf '[[panel]]\nkind = "time-series"\nx = { range = ["0s", "4s"] }\n[[panel.curve]]\nquantity = "phi"\nstart = ["30deg", 0]\nlabel = "small"\n' >"$tmp/lab.toml"
"$k" render "$tmp/lab.toml" -o "$tmp/out6" --quiet --format svg 2>"$tmp/err6"
grep -qxF "kyvadlo: warning: $tmp/lab.toml:7:9: [[panel]] 1: curve: the curve has a label but the panel has no legend, so the label is drawn nowhere; add legend = \"top-right\" (or top-left, bottom-left, bottom-right, outside-right)" "$tmp/err6" &&
  [ -s "$tmp/out6/lab.svg" ] && ok || bad "label without legend: $(cat "$tmp/err6")"
printf '[[panel]]\nkind = "time-series"\nlegend = "best"\nx = { range = ["0s", "4s"] }\n[[panel.curve]]\nquantity = "phi"\nstart = ["30deg", 0]\nlabel = "small"\n' >"$tmp/lab2.toml"
"$k" render "$tmp/lab2.toml" -o "$tmp/out7" --quiet --format svg 2>"$tmp/err7"
! grep -q "warning" "$tmp/err7" && ok || bad "label with a legend warns: $(cat "$tmp/err7")"
# Bare numbers beyond a turn on a degree axis are radians: warned with the degrees suggested; a
# range with units, or within a turn, is not.
printf '[[panel]]\nkind = "phase-portrait"\nx = { range = [-120, 120], ticks = "degrees" }\n' >"$tmp/deg.toml"
"$k" render "$tmp/deg.toml" -o "$tmp/out8" --quiet --format svg 2>"$tmp/err8"
grep -qxF "kyvadlo: warning: $tmp/deg.toml:3:15: [[panel]] 1: x.range: a bare number is radians, so the degree ticks span 38.2 turns; did you mean [\"-120deg\", \"120deg\"]?" "$tmp/err8" &&
  ok || bad "bare degree range: $(cat "$tmp/err8")"
printf '[[panel]]\nkind = "phase-portrait"\nx = { range = ["-120deg", "120deg"], ticks = "degrees" }\n[[panel]]\nkind = "phase-portrait"\nx = { range = [-3, 3], ticks = "degrees" }\n' >"$tmp/deg2.toml"
"$k" render "$tmp/deg2.toml" -o "$tmp/out9" --quiet --format svg 2>"$tmp/err9"
! grep -q "warning" "$tmp/err9" && ok || bad "a degree range with units warns: $(cat "$tmp/err9")"
# A curve that loses samples: the energy of a damped swing below 0 on a log axis (named, with
# how much), a data curve's points at or below 0 on a log axis, a range cutting off the peaks;
# the energy above its minimum on the same axis and a fitted range lose nothing.
printf '[model]\nkind = "damped"\nc = "0.3/s"\n[[panel]]\nkind = "time-series"\nlegend = "top-right"\nx = { range = ["0s", "20s"] }\ny = { scale = "log" }\n[[panel.curve]]\nquantity = "energy"\nstart = ["120deg", 0]\nlabel = "H"\n[[panel.curve]]\nquantity = "energy-above-minimum"\nstart = ["120deg", 0]\nlabel = "H - Hmin"\n' >"$tmp/log.toml"
"$k" render "$tmp/log.toml" -o "$tmp/out-log" --quiet --format svg 2>"$tmp/err-log"
[ $? -eq 0 ] && [ -s "$tmp/out-log/log.svg" ] && ok || bad "a curve losing samples to a log axis is not rendered"
grep -qE "^kyvadlo: warning: $tmp/log.toml:9:1: \[\[panel\]\] 1, \[\[panel.curve\]\] 1 \(label \"H\"\): [0-9]+ of its [0-9]+ samples \(9[0-9.]+ %\) are 0 or below, which the log y axis cannot show" "$tmp/err-log" &&
  ok || bad "energy on a log axis: $(cat "$tmp/err-log")"
[ "$(grep -c warning "$tmp/err-log")" -eq 1 ] && ok || bad "energy-above-minimum on a log axis warns: $(cat "$tmp/err-log")"
printf 't,y\n0,-1\n1,0\n2,1\n3,10\n' >"$tmp/neg.csv"
printf '[[panel]]\nkind = "data"\ny = { scale = "log" }\n[[panel.curve]]\nfile = "neg.csv"\nx = "t"\ny = "y"\n' >"$tmp/neg.toml"
"$k" render "$tmp/neg.toml" -o "$tmp/out-neg" --quiet --format svg 2>"$tmp/err-neg"
grep -qxF "kyvadlo: warning: $tmp/neg.toml:4:1: [[panel]] 1, [[panel.curve]] 1: 2 of its 4 samples (50 %) are 0 or below, which the log y axis cannot show, so the curve has gaps there; draw a positive quantity (such as quantity = \"energy-above-minimum\") or a linear axis" "$tmp/err-neg" &&
  ok || bad "data on a log axis: $(cat "$tmp/err-neg")"
printf '[[panel]]\nkind = "time-series"\nx = { range = ["0s", "4s"] }\ny = { range = [-1, 1] }\n[[panel.curve]]\nstart = ["120deg", 0]\n' >"$tmp/cut.toml"
"$k" render "$tmp/cut.toml" -o "$tmp/out-cut" --quiet --format svg 2>"$tmp/err-cut"
grep -qE "^kyvadlo: warning: $tmp/cut.toml:5:1: \[\[panel\]\] 1, \[\[panel.curve\]\] 1: [0-9]+ of its [0-9]+ samples \([0-9.]+ %\) within the x range lie beyond the y range \(-1 to 1\) and are cut off" "$tmp/err-cut" &&
  ok || bad "a range cutting off the peaks: $(cat "$tmp/err-cut")"
# A data window narrower than the file (x range) is the scene's choice: no warning.
printf 't,y\n0,1\n1,2\n2,3\n3,4\n' >"$tmp/win.csv"
printf '[[panel]]\nkind = "data"\nx = { range = [0, 1] }\ny = { range = [0, 5] }\n[[panel.curve]]\nfile = "win.csv"\nx = "t"\ny = "y"\n' >"$tmp/win.toml"
"$k" render "$tmp/win.toml" -o "$tmp/out-win" --quiet --format svg 2>"$tmp/err-win"
! grep -q warning "$tmp/err-win" && ok || bad "an x window warns: $(cat "$tmp/err-win")"
# --strict: warnings end render, gallery and a batch compare with exit status 1, the outputs
# written; without warnings it changes nothing.
"$k" render "$tmp/cut.toml" -o "$tmp/out-strict" --quiet --format svg --strict 2>"$tmp/err-strict"
[ $? -eq 1 ] && [ -s "$tmp/out-strict/cut.svg" ] && grep -qF "kyvadlo: --strict: 1 warning, so exit status 1" "$tmp/err-strict" && ok || bad "render --strict with a warning: $(cat "$tmp/err-strict")"
"$k" render "$tmp/in.toml" -o "$tmp/out-strict2" --quiet --format svg --strict 2>"$tmp/err-strict2" && ok || bad "render --strict without warnings: $(cat "$tmp/err-strict2")"
"$k" compare --scenes "$tmp/cut.toml" --references "$tmp/out-strict3-ref" -o "$tmp/out-strict3" --update-references >/dev/null 2>&1
"$k" compare --scenes "$tmp/cut.toml" --references "$tmp/out-strict3-ref" -o "$tmp/out-strict3" >/dev/null 2>&1 && ok || bad "compare without --strict fails on a warning"
"$k" compare --scenes "$tmp/cut.toml" --references "$tmp/out-strict3-ref" -o "$tmp/out-strict3" --strict >/dev/null 2>"$tmp/err-strict3"
[ $? -eq 1 ] && grep -qF "within the x range lie beyond the y range" "$tmp/err-strict3" && ok || bad "compare --strict with a warning: $(cat "$tmp/err-strict3")"
finish test_warnings
