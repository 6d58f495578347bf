#!/usr/bin/env bash
# The numbers users ask for: the period's modulus and nome, and amplitudes that round-trip.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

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

finish numbers
