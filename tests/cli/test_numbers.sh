#!/usr/bin/env bash
# The numbers users ask for: `kyvadlo spectrum` (the spectrum panel's lines), the period's
# modulus and nome, amplitudes that round-trip, and the Lyapunov exponent's uncertainty.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

expect2() {  # expect2 PATTERN ARGS...: exit status 2, one line naming the option
    local pattern=$1; shift
    "$k" "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    if [ "$got" -ne 2 ]; then bad "kyvadlo $* exited $got, wanted 2"; return; fi
    grep -q -- "$pattern" "$tmp/err" && [ "$(wc -l <"$tmp/err")" -eq 1 ] && ok || bad "kyvadlo $*: $(cat "$tmp/err")"
}

# --- spectrum, simple model: the nome series in every format, the same numbers in each
"$k" spectrum --phi0 120deg --harmonics 4 --json >"$tmp/s.json" &&
"$k" spectrum --phi0 120deg --harmonics 4 -o "$tmp/s.csv" &&
"$k" spectrum --phi0 120deg --harmonics 4 >"$tmp/s.txt" || bad "spectrum ran"
python3 - "$tmp/s.json" "$tmp/s.csv" "$tmp/s.txt" <<'PY' && ok || bad "spectrum of a libration"
import csv, json, math, sys
d = json.load(open(sys.argv[1]))
assert d["method"] == "nome series" and d["motion"] == "libration", d
k = math.sin(math.radians(60))
assert abs(d["k"] - k) < 1e-15
# K, K' by the AGM, independently; q = exp(-pi K'/K)
def agm(a, b):
    for _ in range(40): a, b = (a + b) / 2, math.sqrt(a * b)
    return a
K, Kp = math.pi / 2 / agm(1, math.cos(math.radians(60))), math.pi / 2 / agm(1, k)
assert abs(d["K"] / K - 1) < 1e-14 and abs(d["K_prime"] / Kp - 1) < 1e-14
q = math.exp(-math.pi * Kp / K)
assert abs(d["q"] / q - 1) < 1e-13
T = 4 * K / math.sqrt(9.8)
assert abs(d["period"] / T - 1) < 1e-14
lines = d["lines"]
assert [l["harmonic"] for l in lines] == [1, 3, 5, 7], lines
for l in lines:
    m = l["harmonic"]
    a = 8 * q ** (m / 2) / (m * (1 + q ** m))  # DLMF 22.11.2 integrated
    assert abs(l["amplitude"] / a - 1) < 1e-13, (m, l["amplitude"], a)
    assert abs(l["hz"] * T / m - 1) < 1e-14
rows = list(csv.DictReader(open(sys.argv[2])))
assert list(rows[0]) == ["harmonic", "hz", "amplitude"]
assert [float(r["amplitude"]) for r in rows] == [l["amplitude"] for l in lines]
text = open(sys.argv[3]).read()
assert "nome series (libration)" in text and "q = exp(-pi K'/K) = " in text, text
assert repr(lines[1]["amplitude"]) in text
PY

# A rotation: harmonics 1..N of the oscillation about the steady turning.
"$k" spectrum --dphi0 7 --harmonics 3 --json >"$tmp/r.json"
python3 - "$tmp/r.json" <<'PY' && ok || bad "spectrum of a rotation"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["motion"] == "rotation" and [l["harmonic"] for l in d["lines"]] == [1, 2, 3]
assert d["lines"][0]["amplitude"] > d["lines"][1]["amplitude"] > d["lines"][2]["amplitude"] > 0
PY

# --- spectrum, damped and double: FFT peaks with their errors and the panel's bins
"$k" spectrum --model damped --c 0.05 --phi0 90deg --harmonics 3 --json >"$tmp/d.json" &&
"$k" spectrum --model damped --c 0.05 --phi0 90deg --harmonics 3 -o "$tmp/d.csv" || bad "spectrum, damped"
python3 - "$tmp/d.json" "$tmp/d.csv" <<'PY' && ok || bad "spectrum of a damped swing"
import csv, json, math, sys
d = json.load(open(sys.argv[1]))
assert d["method"] == "fft" and "K" not in d and "Hann" in d["error_basis"], d
assert d["samples"] == 4096 and abs(d["duration"] - 40 * 2 * math.pi / math.sqrt(9.8)) < 1e-12
assert abs(d["resolution_hz"] - 1 / d["duration"]) < 1e-15
p = d["lines"]
assert 1 <= len(p) <= 3
f0 = math.sqrt(9.8) / (2 * math.pi)
top = max(p, key=lambda x: x["amplitude"])
# The fundamental, a little below the linear frequency at 90 deg, and a bin's width of it.
assert 0.8 * f0 < top["hz"] < f0 and top["hz_error"] < 1 / d["duration"], top
assert abs(top["hz"] - top["bin_hz"]) <= 0.5 / d["duration"] + 1e-12
assert 0 < top["amplitude_error"] < top["amplitude"]
rows = list(csv.DictReader(open(sys.argv[2])))
assert list(rows[0]) == ["hz", "hz_error", "amplitude", "amplitude_error", "bin_hz", "bin_amplitude"]
assert [float(r["amplitude"]) for r in rows] == [l["amplitude"] for l in p]
PY
"$k" spectrum --model double --phi0 10deg --gamma0 10deg --harmonics 2 >"$tmp/dp.txt" &&
  grep -q "K, K', q: none" "$tmp/dp.txt" && grep -q "gamma0 = 0.17453292519943295 rad" "$tmp/dp.txt" && ok || bad "spectrum, double: $(cat "$tmp/dp.txt")"
"$k" spectrum --model linear --phi0 0.1 --dphi0 0.2 --json >"$tmp/l.json"
python3 - "$tmp/l.json" <<'PY' && ok || bad "spectrum, linear"
import json, math, sys
d = json.load(open(sys.argv[1]))
w = math.sqrt(9.8)
assert len(d["lines"]) == 1 and abs(d["lines"][0]["amplitude"] - math.hypot(0.1, 0.2 / w)) < 1e-16
PY

# --- spectrum: bad input
expect2 "--phi0 0.*not at rest" spectrum
expect2 "--dphi0.*separatrix" spectrum --g 4 --dphi0 4  # v0 = 2 sqrt(g/l) exactly
expect2 "--harmonics 0.*from 1 to 10000" spectrum --phi0 1 --harmonics 0
expect2 "--harmonics 101.*at most 100" spectrum --model damped --phi0 1 --harmonics 101
expect2 "--duration.*exact" spectrum --phi0 1 --duration 10
expect2 "--duration 1e9.*1e-3 to 1e6" spectrum --model damped --c 1 --phi0 1 --duration 1e9
expect2 "--tol 1.*1e-14, 1e-3" spectrum --model damped --c 1 --phi0 1 --tol 1
expect2 "--model 'x'" spectrum --model x --phi0 1
expect2 "-o x.txt.*json" spectrum --phi0 1 --json -o x.txt

# --- period: the modulus and nome; amplitudes that read back as the same double
"$k" period --phi0 179.9999999999deg >"$tmp/p.txt"
python3 - "$tmp/p.txt" <<'PY' && ok || bad "period header round-trips: $(head -1 "$tmp/p.txt")"
import math, re, sys
head = open(sys.argv[1]).readline()
rad, deg = re.match(r"phi0 = (\S+) rad = (\S+) deg", head).groups()
phi0 = 179.9999999999 * (math.pi / 180)
assert float(rad) == phi0 and float(deg) == phi0 * 180 / math.pi and deg != "180", head
PY
"$k" period --phi0 179.9999999999999deg --json >"$tmp/p.json" && "$k" period --phi0 0 --json >"$tmp/p0.json"
python3 - "$tmp/p.json" "$tmp/p0.json" <<'PY' && ok || bad "period JSON: k, K, K', q"
import json, math, sys
d = json.load(open(sys.argv[1]))
phi0 = 179.9999999999999 * (math.pi / 180)
assert d["phi0"] == phi0
kp = math.cos(phi0 / 2)
assert d["k"] == 1 and abs(d["k_prime"] / kp - 1) < 1e-15  # k rounds to 1; k' keeps the digits
def agm(a, b):
    for _ in range(60): a, b = (a + b) / 2, math.sqrt(a * b)
    return a
K, Kp = math.pi / 2 / agm(1, kp), math.pi / 2 / agm(1, d["k"])
assert abs(d["K"] / K - 1) < 1e-13 and abs(d["K_prime"] / Kp - 1) < 1e-13, (d["K"], K)
assert abs(d["q"] - math.exp(-math.pi * Kp / K)) < 1e-14
assert abs(d["T"] / (4 * math.sqrt(1 / 9.8) * d["K"]) - 1) < 1e-14
# Lima-Arun at the end of its range: -ln a / (1 - a), a = cos(phi0/2), T0 times it.
la = d["approximations"]["lima-arun"]["T"] / d["T0"]
assert abs(la / (-math.log(kp) / (1 - kp)) - 1) < 1e-13, la
z = json.load(open(sys.argv[2]))
assert z["k"] == 0 and z["q"] == 0 and z["K_prime"] is None and abs(z["K"] - math.pi / 2) < 1e-15
PY
"$k" period --phi0 0 >"$tmp/p0.txt" && grep -q "K' = K(k') = infinite (k = 0)" "$tmp/p0.txt" && ! grep -qi "inf[^i]\|nan" "$tmp/p0.txt" && ok || bad "period at 0: $(cat "$tmp/p0.txt")"

# --- lyapunov: the exponent with its uncertainty and how it was obtained
"$k" lyapunov --phi0 120deg --gamma0 120deg --t-end 60 --json >"$tmp/ly.json" &&
"$k" lyapunov --phi0 120deg --gamma0 120deg --t-end 60 >"$tmp/ly.txt" || bad "lyapunov ran"
python3 - "$tmp/ly.json" "$tmp/ly.txt" <<'PY' && ok || bad "lyapunov uncertainty"
import json, sys
d = json.load(open(sys.argv[1]))
c = d["companions"]
assert len(c) == 3 and "companion runs at tol 1e-08" in d["uncertainty_basis"], d["uncertainty_basis"]
assert d["companion_spread"] == max(abs(x - d["lambda_max"]) for x in c) > 0
assert d["uncertainty"] == max(d["companion_spread"], d["batch_standard_error"]) and d["batch_standard_error"] > 0
assert "10 batch means" in d["uncertainty_basis"]
text = open(sys.argv[2]).read()
assert f"+- {d['uncertainty']:.2g} 1/s" in text and "uncertainty: the larger of the largest difference from 3 companion runs" in text, text
PY

# --- the period's error: its own rounding and what the inputs' last bits move it
"$k" period --phi0 170deg --json >"$tmp/e170.json" &&
"$k" period --phi0 179.9999999999deg --json >"$tmp/e180.json" &&
"$k" period --phi0 3.1415926535897927 --json >"$tmp/etop.json" || bad "period ran"
python3 - "$tmp/e170.json" "$tmp/e180.json" "$tmp/etop.json" <<'PY' && ok || bad "period error"
import json, sys
a, b, c = (json.load(open(f)) for f in sys.argv[1:])
assert 0 < a["T_error_of_computation"] < 1e-13 and 0 < a["T_error_from_inputs"] < 1e-13, a
# the neighbouring doubles of 179.9999999999 deg have periods 3e-4 s apart
assert 1e-4 < b["T_error_from_inputs"] < 1e-2, b["T_error_from_inputs"]
assert c["T_error_from_inputs"] is None, c  # one bit higher is pi itself
PY
expect2 "--phi0.*largest amplitude is 3.1415926535897927" period --phi0 pi

# --- angles and phases a double cannot hold are refused, not computed from another start
expect2 "--phi0 1e+20: allowed: an angle with |x| up to 1e6 rad" simulate --phi0 1e20 --t-end 1 --samples 3
expect2 "--gamma0 -10000000: allowed: an angle" simulate --model double --gamma0 -1e7 --t-end 1 --samples 3
expect2 "--t-end 1: allowed: a time up to .* phase" simulate --g 1e200 --phi0 1 --t-end 1 --samples 3
expect2 "--t-end 10000000000000: allowed: a time up to" simulate --model damped --c 0.1 --phi0 1 --t-end 1e13 --samples 3

# --- simulate's JSON separates the computation's error from the inputs'
"$k" simulate --phi0 0 --dphi0 6.260990336999411 --t-end 12.7 --samples 2 -o "$tmp/sep.json" || bad "simulate near the separatrix"
python3 - "$tmp/sep.json" <<'PY' && ok || bad "error parts"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["error_of_computation"] < 1e-11 < 1 < d["error_from_inputs"], d
assert abs(d["error_estimate"] - d["error_of_computation"] - d["error_from_inputs"]) < 1e-12 * d["error_estimate"]
assert "inputs' rounding propagated" in d["error_basis"]
PY

# --- no predictability horizon for an exponent consistent with zero
"$k" lyapunov --phi0 10deg --gamma0 10deg --t-end 200 >"$tmp/reg.txt" || bad "lyapunov of a regular orbit"
grep -q "predictability horizon: none found" "$tmp/reg.txt" && ok || bad "regular orbit's horizon: $(cat "$tmp/reg.txt")"

finish numbers
