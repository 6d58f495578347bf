#!/usr/bin/env bash
# End-to-end tests of the command line: outputs, formats, exit statuses and messages.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"


# expect_status STATUS PATTERN -- ARGS...: exit status and a pattern in stderr
expect_status() {
    local want=$1 pattern=$2; shift 3
    "$k" "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    if [ "$got" -ne "$want" ]; then bad "kyvadlo $* exited $got, wanted $want"; return; fi
    if [ -n "$pattern" ] && ! grep -q -- "$pattern" "$tmp/err"; then
        bad "kyvadlo $*: stderr lacks '$pattern': $(cat "$tmp/err")"; return
    fi
    if [ "$want" -eq 2 ] && [ "$(wc -l <"$tmp/err")" -ne 1 ]; then
        bad "kyvadlo $*: error is not one line: $(cat "$tmp/err")"; return
    fi
    ok
}

# --- bad input: status 2, one line naming the option, the value and what is allowed
expect_status 2 "--model 'pendel'.*allowed: linear" -- simulate --model pendel --t-end 1 --samples 3
expect_status 2 "--method 'rk45'.*allowed" -- simulate --t-end 1 --samples 3 --method rk45
expect_status 2 "--l 0.*> 0" -- simulate --l 0 --t-end 1 --samples 3
expect_status 2 "--l -1.*> 0" -- simulate --l -1 --t-end 1 --samples 3
expect_status 2 "--g 0.*> 0" -- simulate --g 0 --t-end 1 --samples 3
expect_status 2 "--c -0.5.*>= 0" -- simulate --model damped --c -0.5 --t-end 1 --samples 3
expect_status 2 "--m1 0" -- simulate --model double --m1 0 --t-end 1 --samples 3
expect_status 2 "--l 'nan'" -- simulate --l nan --t-end 1 --samples 3
expect_status 2 "--phi0 'inf'" -- simulate --phi0 inf --t-end 1 --samples 3
expect_status 2 "--samples 1" -- simulate --t-end 1 --samples 1
expect_status 2 "--t-end 0" -- simulate --t-end 0 --samples 3
expect_status 2 "--t-end -1" -- simulate --t-end -1 --samples 3
expect_status 2 "--method exact.*no closed form" -- simulate --model damped --c 1 --method exact --t-end 1 --samples 3
expect_status 2 "--method exact.*no closed form" -- simulate --model double --method exact --t-end 1 --samples 3
expect_status 2 "--method symplectic.*undamped" -- simulate --model damped --c 1 --method symplectic --t-end 1 --samples 3
expect_status 2 "--method symplectic.*not separable" -- simulate --model double --method symplectic --t-end 1 --samples 3
expect_status 2 "--phi0 '12parsec'.*deg" -- simulate --phi0 12parsec --t-end 1 --samples 3
expect_status 2 "--phi0.*< pi" -- period --phi0 180deg
expect_status 2 "--shard: an empty shard" -- render scenes/thesis/fig-4-1.toml -o "$tmp/empty-shard" --shard ""
expect_status 2 "--c 1.*damping needs" -- simulate --model simple --c 1 --t-end 1 --samples 3
expect_status 2 "" -- simulate --samples 3
expect_status 2 "" -- nosuchcommand
expect_status 0 "" -- simulate --help

# --- CSV: header, N rows, both ends included, SI output
"$k" simulate --model simple --phi0 90deg --t-end 2 --samples 5 >"$tmp/a.csv" 2>/dev/null
[ "$(head -1 "$tmp/a.csv")" = "t,phi,dphi,energy" ] && ok || bad "CSV header: $(head -1 "$tmp/a.csv")"
[ "$(wc -l <"$tmp/a.csv")" -eq 6 ] && ok || bad "CSV rows"
[ "$(sed -n 2p "$tmp/a.csv" | cut -d, -f1,2)" = "0,1.5707963267948966" ] && ok || bad "CSV first row $(sed -n 2p "$tmp/a.csv")"
[ "$(tail -1 "$tmp/a.csv" | cut -d, -f1)" = "2" ] && ok || bad "CSV last time"
"$k" simulate --model double --phi0 10deg --gamma0 -5deg --t-end 1 --samples 3 >"$tmp/d.csv"
[ "$(head -1 "$tmp/d.csv")" = "t,phi,dphi,gamma,dgamma,energy" ] && ok || bad "double CSV header"

# --- JSON: method, error estimate, samples; and the period's keys
"$k" simulate --model damped --c 0.5 --phi0 170deg --t-end 3 --samples 4 -o "$tmp/t.json"
python3 - "$tmp/t.json" <<'PY' && ok || bad "simulate JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["method"] == "dop853", d["method"]  # auto at the default tol 1e-10, light damping
assert 0 < d["error_estimate"] < 1e-7, d["error_estimate"]
assert d["columns"] == ["t", "phi", "dphi", "energy"]
assert len(d["samples"]) == 4 and d["samples"][-1][0] == 3
assert sorted(d["error_estimates"]) == ["dphi", "energy", "phi"], d["error_estimates"]
assert d["error_estimates"]["phi"] == d["error_estimate"]
PY
# The double pendulum: one estimate per column, the rates' larger than the angles' (m2 = 10 m1)
"$k" simulate --model double --m1 0.3 --m2 3 --phi0 1 --gamma0 0.5 --t-end 10 --samples 21 --tol 1e-9 -o "$tmp/dd.json"
python3 - "$tmp/dd.json" <<'PY' && ok || bad "double pendulum JSON error estimates"
import json, sys
d = json.load(open(sys.argv[1]))
e = d["error_estimates"]
assert sorted(e) == sorted(d["columns"][1:]), e
assert d["error_estimate"] == max(e["phi"], e["gamma"])
assert e["dgamma"] > 5 * e["gamma"], e
PY
"$k" period --phi0 170deg --json >"$tmp/p.json"
python3 - "$tmp/p.json" <<'PY' && ok || bad "period JSON"
import json, math, sys
d = json.load(open(sys.argv[1]))
T0 = 2 * math.pi * math.sqrt(1 / 9.8)
assert abs(d["T0"] - T0) < 1e-14 * T0
a, b = 1.0, math.cos(math.radians(85))  # T/T0 = 1/AGM(1, cos(phi0/2)), independently
for _ in range(30): a, b = (a + b) / 2, math.sqrt(a * b)
assert abs(d["T"] / d["T0"] - 1 / a) < 1e-14, d["T"] / d["T0"]
a = d["approximations"]
assert len(a) >= 8
for name in ["T0", "bernoulli", "lima-arun", "kidd-fogg", "ganley", "molina", "agm-1", "agm-2", "log-asymptote"]:
    assert abs(a[name]["T"] / d["T"] - 1 - a[name]["relative_error"]) < 1e-12, name
x = math.sqrt(3) / 2 * math.radians(170)  # Ganley (1985), written out
assert abs(a["ganley"]["T"] / d["T0"] - math.sqrt(x / math.sin(x))) < 1e-13
y = math.radians(170)  # Molina (1997)
assert abs(a["molina"]["T"] / d["T0"] - (y / math.sin(y)) ** 0.375) < 1e-13
PY
"$k" stability --model double --json >"$tmp/s.json"
python3 - "$tmp/s.json" <<'PY' && ok || bad "stability JSON"
import json, sys
d = json.load(open(sys.argv[1]))
types = sorted(e["type"] for e in d["equilibria"])
assert types == ["centre", "saddle-centre", "saddle-centre", "saddle-saddle"], types
assert d["normal_modes"]["in_phase"]["period"] > d["normal_modes"]["anti_phase"]["period"]
PY

# --- integrated and exact agree to 1e-9 rad, in libration and in rotation
for start in "--phi0 170deg" "--phi0 0 --dphi0 8"; do
    "$k" simulate --model simple $start --t-end 10 --samples 201 --method exact >"$tmp/ex.csv"
    "$k" simulate --model simple $start --t-end 10 --samples 201 --method rkf78 --tol 1e-15 >"$tmp/in.csv"
    python3 - "$tmp/ex.csv" "$tmp/in.csv" <<'PY' && ok || bad "exact against rkf78 for $start"
import csv, sys
a = list(csv.DictReader(open(sys.argv[1])))
b = list(csv.DictReader(open(sys.argv[2])))
assert len(a) == len(b) == 201
err = max(abs(float(x["phi"]) - float(y["phi"])) for x, y in zip(a, b))
assert err < 1e-9, err
PY
done

# --- output files are written whole or not at all
echo "earlier good output" >"$tmp/keep.csv"
"$k" simulate --model damped --c -1 --t-end 1 --samples 3 -o "$tmp/keep.csv" 2>/dev/null
[ "$(cat "$tmp/keep.csv")" = "earlier good output" ] && ok || bad "a failed run changed an earlier output"
[ -z "$(ls -A "$tmp" | grep tmp-)" ] && ok || bad "temporary file left behind"

# --- figures: the thesis gallery, languages, formats, determinism, bad scenes
"$k" gallery thesis -o "$tmp/gal" --quiet && ok || bad "gallery thesis failed"
[ "$(ls "$tmp/gal" | wc -l)" -eq 36 ] && ok || bad "gallery: $(ls "$tmp/gal" | wc -l) files, wanted 36 (12 figures x svg, pdf, png)"
for f in "$tmp"/gal/*; do [ -s "$f" ] || bad "empty output $f"; done
"$k" list | grep -q "fig-4-1" && "$k" list | grep -q "thesis" && ok || bad "list lacks the thesis scenes"
"$k" gallery examples -o "$tmp/ex" --quiet --threads 1 && [ "$(ls "$tmp/ex" | wc -l)" -eq 49 ] && ok || bad "gallery examples"
"$k" render scenes/thesis/fig-4-3.toml -o "$tmp/en" --lang en --format png,svg --quiet && ok || bad "render --lang en"
[ "$(ls "$tmp/en")" = "$(printf 'fig-4-3.png\nfig-4-3.svg')" ] && ok || bad "--format png,svg wrote: $(ls "$tmp/en")"
"$k" render scenes/thesis/fig-4-1.toml -o "$tmp/again" --quiet
for ext in png svg pdf; do
    cmp -s "$tmp/gal/fig-4-1.$ext" "$tmp/again/fig-4-1.$ext" && ok || bad "fig-4-1.$ext differs between runs"
done
mkdir -p "$tmp/bad"
printf '[[panel]]\nkind = "phase-portrait"\nlevls = [1]\n' >"$tmp/bad/broken.toml"
cp "$tmp/gal/fig-4-1.png" "$tmp/bad/broken.png"
expect_status 2 "broken.toml:3:1.*did you mean 'levels'" -- render "$tmp/bad/broken.toml" -o "$tmp/bad"
cmp -s "$tmp/gal/fig-4-1.png" "$tmp/bad/broken.png" && ok || bad "a failed render changed an earlier output"
[ "$(ls "$tmp/bad" | wc -l)" -eq 2 ] && ok || bad "a failed render wrote files: $(ls "$tmp/bad")"
expect_status 2 "--format 'gif'" -- render scenes/thesis/fig-4-1.toml -o "$tmp/x" --format gif
expect_status 2 "--lang de" -- render scenes/thesis/fig-4-1.toml -o "$tmp/x" --lang de
expect_status 2 "no such scene file" -- render "$tmp/none.toml" -o "$tmp/x"
expect_status 2 "gallery 'thesys'" -- gallery thesys -o "$tmp/x"

# --- chaos: lyapunov JSON, flip map CSV and figure, bad input
"$k" lyapunov --phi0 120deg --gamma0 120deg --t-end 60 --json >"$tmp/ly.json"
python3 - "$tmp/ly.json" <<'PY' && ok || bad "lyapunov JSON"
import json, sys
d = json.load(open(sys.argv[1]))
assert 0.8 < d["lambda_max"] < 2.5, d["lambda_max"]
assert d["predictability_horizon"] > 0 and len(d["convergence"]) == 120
PY
"$k" flipmap --size 12 --t-max 20 -o "$tmp/fm.csv" >/dev/null
python3 - "$tmp/fm.csv" <<'PY' && ok || bad "flipmap CSV"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert list(rows[0].keys()) == ["phi0", "gamma0", "t_flip"]
assert len(rows) == 144
assert any(r["t_flip"] == "" for r in rows) and any(r["t_flip"] != "" for r in rows)
PY
"$k" flipmap --size 12 --t-max 20 -o "$tmp/fm.svg" >/dev/null && [ -s "$tmp/fm.svg" ] && ok || bad "flipmap figure"
# The picture is a scene: a style and a language apply, and the predictability note is printed.
"$k" flipmap --size 12 --t-max 20 --style thesis --lang en -o "$tmp/fm.pdf" >"$tmp/fm.out" &&
  pdftotext "$tmp/fm.pdf" - | grep -q "flip time, 12×12" && grep -q "^note: .*predictability horizon" "$tmp/fm.out" && ok || bad "flipmap picture through a scene"
expect_status 2 "style 'nosuchstyle' not found" -- flipmap --size 12 --t-max 20 --style nosuchstyle -o "$tmp/x.png"
expect_status 2 "at most 4000" -- flipmap --size 5000 -o "$tmp/x.png"
expect_status 2 "--size" -- flipmap --size 1 -o "$tmp/x.csv"
expect_status 2 "-o" -- flipmap --size 10 -o "$tmp/x.gif"
expect_status 2 "--method" -- lyapunov --method guess --t-end 1

# --- animation: an MP4 with the exact frame count, the same bytes for 1 and 2 workers
"$k" render scenes/teaching/01-large-amplitude.toml -o "$tmp/v1" --threads 1 --quiet && ok || bad "animation render"
"$k" render scenes/teaching/01-large-amplitude.toml -o "$tmp/v2" --threads 2 --quiet
cmp -s "$tmp/v1/01-large-amplitude.mp4" "$tmp/v2/01-large-amplitude.mp4" && ok || bad "the video differs between 1 and 2 workers"
[ "$(ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$tmp/v1/01-large-amplitude.mp4")" = "240" ] && ok || bad "ffprobe frame count"
"$k" render scenes/teaching/01-large-amplitude.toml -o "$tmp/v3" --format png --quality draft --quiet
[ "$(ls "$tmp/v3/01-large-amplitude" | wc -l)" -eq 240 ] && ok || bad "PNG frame sequence"
expect_status 2 "--format 'svg'" -- render scenes/teaching/01-large-amplitude.toml -o "$tmp/v4" --format svg

# --- an interrupted render: exit 130, no temporary file, the earlier output intact
mkdir -p "$tmp/int"
echo "earlier good video" >"$tmp/int/05-chaos-fan.mp4"
"$k" render scenes/teaching/05-chaos-fan.toml -o "$tmp/int" --quiet &
pid=$!
sleep 2.5
kill -INT "$pid"
wait "$pid"
st=$?
[ "$st" -eq 130 ] && ok || bad "interrupted render exited $st, wanted 130"
[ "$(cat "$tmp/int/05-chaos-fan.mp4")" = "earlier good video" ] && ok || bad "an interrupted render changed the earlier output"
[ "$(ls -A "$tmp/int" | wc -l)" -eq 1 ] && ok || bad "an interrupted render left files: $(ls -A "$tmp/int")"

# --- compare: exit statuses 0 same, 1 different (sizes too), 2 error
"$k" render scenes/thesis/fig-4-3.toml -o "$tmp/cmp" --format png,svg --quiet
"$k" render scenes/thesis/fig-4-3.toml -o "$tmp/cmp2" --format png --dpi 100 --quiet
expect_status 0 "" -- compare "$tmp/cmp/fig-4-3.png" "$tmp/cmp/fig-4-3.png"
expect_status 1 "" -- compare "$tmp/cmp/fig-4-3.png" "$tmp/cmp2/fig-4-3.png" --diff "$tmp/cmp/d.png"
"$k" compare "$tmp/cmp/fig-4-3.png" "$tmp/cmp2/fig-4-3.png" | grep -q "sizes differ" && ok || bad "size mismatch not said"
[ -s "$tmp/cmp/d.png" ] && ok || bad "no --diff image"
expect_status 2 "cannot read" -- compare "$tmp/cmp/none.png" "$tmp/cmp/fig-4-3.png"
echo "not an image" >"$tmp/cmp/notes.txt"
expect_status 2 "unknown format" -- compare "$tmp/cmp/fig-4-3.png" "$tmp/cmp/notes.txt"
expect_status 0 "" -- compare "$tmp/cmp/fig-4-3.svg" "$tmp/cmp/fig-4-3.png" --dpi 300 --threshold 255

# --- explain: the tables and kinds, every key of one, a clear error for an unknown name
"$k" explain | grep -q "^  phase-portrait " && ok || bad "explain does not list the panel kinds"
"$k" explain | grep -q "^  \[video\] " && ok || bad "explain does not list the tables"
"$k" explain flip-map | grep -q "^  t_max .*time (s); default: 100" && ok || bad "explain flip-map does not give t_max's type, unit and default"
"$k" explain model | grep -q "^  l1 " && ok || bad "explain model does not list l1"
expect_status 2 "'phase-portrat'.*did you mean 'phase-portrait'.*allowed: scene, video" -- explain phase-portrat
expect_status 2 "give no NAME" -- explain video --markdown
"$k" explain --markdown | grep -q '^### `flip-map`' && ok || bad "explain --markdown has no section for flip-map"

finish cli
