#!/usr/bin/env bash
# simulate's file formats: -o FILE.npy is a NumPy structured array with the CSV's columns and
# exactly its numbers (checked with numpy.load where NumPy is installed), for one pendulum and
# for the double pendulum; CSV and JSON hold the same samples.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
"$k" simulate --model simple --phi0 1 --t-end 10 --samples 1001 -o "$tmp/s.npy" && ok || bad "simulate -o s.npy"
"$k" simulate --model simple --phi0 1 --t-end 10 --samples 1001 -o "$tmp/s.csv" && ok || bad "simulate -o s.csv"
"$k" simulate --model simple --phi0 1 --t-end 10 --samples 1001 -o "$tmp/s.json" && ok || bad "simulate -o s.json"
"$k" simulate --model double --phi0 2 --gamma0 1 --t-end 3 --samples 301 -o "$tmp/d.npy" && ok || bad "simulate -o d.npy"
"$k" simulate --model double --phi0 2 --gamma0 1 --t-end 3 --samples 301 >"$tmp/d.csv" && ok || bad "simulate > d.csv"
[ "$(head -c 8 "$tmp/s.npy" | od -An -tx1 | tr -d ' \n')" = 934e554d50590100 ] && ok || bad "s.npy does not start with the NPY 1.0 magic"
head -c 200 "$tmp/s.npy" | grep -aq "'descr': \[('t', '<f8'), ('phi', '<f8'), ('dphi', '<f8'), ('energy', '<f8')\], 'fortran_order': False, 'shape': (1001,)" \
    && ok || bad "s.npy header: $(head -c 128 "$tmp/s.npy" | tail -c +11)"
# Header to a multiple of 64 bytes, then 1001 records of 4 doubles.
len=$(od -An -tu2 -j8 -N2 "$tmp/s.npy" | tr -d ' ')
[ $(((10 + len) % 64)) -eq 0 ] && [ "$(stat -c %s "$tmp/s.npy")" -eq $((10 + len + 1001 * 4 * 8)) ] && ok || bad "s.npy: header $len bytes, file $(stat -c %s "$tmp/s.npy")"
# Debian's python3-numpy lives under /usr/bin/python3, which another python3 on PATH may hide.
py=
for p in python3 /usr/bin/python3; do "$p" -c 'import numpy' 2>/dev/null && { py=$p; break; }; done
if [ -n "$py" ]; then
    "$py" - "$tmp" <<'PY' && ok || bad "numpy.load disagrees with the CSV and JSON"
import csv, json, sys
import numpy as np
d = sys.argv[1]
for name, cols in (("s", ["t", "phi", "dphi", "energy"]), ("d", ["t", "phi", "dphi", "gamma", "dgamma", "energy"])):
    a = np.load(f"{d}/{name}.npy")
    rows = list(csv.reader(open(f"{d}/{name}.csv")))
    assert list(a.dtype.names) == cols == rows[0], (a.dtype.names, rows[0])
    assert all(a.dtype[c] == np.dtype("<f8") for c in cols)
    assert a.shape == (len(rows) - 1,), a.shape
    for i, r in enumerate(rows[1:]):
        assert [float(x) for x in r] == [float(a[c][i]) for c in cols], (i, r)
j = json.load(open(f"{d}/s.json"))
a = np.load(f"{d}/s.npy")
assert [[float(a[c][i]) for c in j["columns"]] for i in range(len(a))] == j["samples"]
PY
else
    echo "note: NumPy is not installed; numpy.load not checked (python3-numpy)"
fi
# The error estimate's companion run on a thread of its own gives the same bytes as run after
# the main one: the CSV, and the JSON's estimates (all but its timing), for an adaptive method,
# a fixed-step one (step halving), Bulirsch-Stoer (a dop853 companion) and the double pendulum.
for args in "--model simple --phi0 163deg --t-end 64 --samples 3001 --method dopri5 --tol 1e-9" \
            "--model simple --phi0 2 --t-end 10 --samples 501 --method rk4" \
            "--model damped --c 0.5 --phi0 2 --t-end 10 --samples 501 --method bulirsch-stoer" \
            "--model double --phi0 2 --gamma0 1 --t-end 3 --samples 301"; do
    for t in 1 2; do
        # shellcheck disable=SC2086
        "$k" simulate $args --threads $t -o "$tmp/t$t.csv" && "$k" simulate $args --threads $t -o "$tmp/t$t.json" || bad "simulate $args --threads $t"
        sed 's/"seconds":[^,}]*//' "$tmp/t$t.json" >"$tmp/t$t.est"
    done
    cmp -s "$tmp/t1.csv" "$tmp/t2.csv" && ok || bad "simulate $args: the CSV differs between --threads 1 and 2"
    cmp -s "$tmp/t1.est" "$tmp/t2.est" && ok || bad "simulate $args: the JSON differs between --threads 1 and 2"
    grep -q "\"error_estimates\".*\"samples\":\[\[" "$tmp/t2.est" && ok || bad "simulate $args: no error estimate"
done
# --columns: the chosen columns in their order; energy-above-minimum is energy + g/l (the simple
# pendulum's minimum -g/l) for the simple pendulum, and >= 0 for the double one.
"$k" simulate --model damped --c 0.3 --phi0 2 --t-end 10 --samples 101 --columns energy-above-minimum,t,energy >"$tmp/c.csv" && ok || bad "simulate --columns"
[ "$(head -1 "$tmp/c.csv")" = "energy-above-minimum,t,energy" ] && ok || bad "--columns header: $(head -1 "$tmp/c.csv")"
awk -F, 'NR > 1 { d = $1 - ($3 + 9.8); if (d < 0) d = -d; if (d > 1e-12) bad = 1 } END { exit bad }' "$tmp/c.csv" && ok || bad "energy-above-minimum is not energy + g/l"
"$k" simulate --model double --phi0 0.1 --gamma0 -0.1 --t-end 3 --samples 31 --columns t,gamma,energy-above-minimum -o "$tmp/c.json" && grep -q '"columns":\["t","gamma","energy-above-minimum"\]' "$tmp/c.json" && ok || bad "--columns in JSON"
"$k" simulate --model double --phi0 0.1 --gamma0 -0.1 --t-end 3 --samples 31 --columns t,energy-above-minimum | awk -F, 'NR > 1 && !($2 > 0) { exit 1 }' && ok || bad "double: energy-above-minimum not > 0"
"$k" simulate --model simple --phi0 1 --t-end 1 --samples 3 --columns t,gamma 2>"$tmp/c.err"
[ $? -eq 2 ] && grep -qF "gamma and dgamma: the double model" "$tmp/c.err" && ok || bad "--columns t,gamma for the simple model: $(cat "$tmp/c.err")"
"$k" simulate --model simple --phi0 1 --t-end 1 --samples 3 --columns t,t 2>"$tmp/c.err"
[ $? -eq 2 ] && grep -qF "each column once ('t' twice)" "$tmp/c.err" && ok || bad "--columns t,t: $(cat "$tmp/c.err")"
finish simulate-output
