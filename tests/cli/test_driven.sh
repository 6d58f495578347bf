#!/usr/bin/env bash
# The driven pendulum on the command line: simulate's energy balance columns, the methods it
# refuses, `kyvadlo bifurcation`'s numbers and errors, and `kyvadlo lyapunov --model driven`, and linear-driven's closed form.
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

expect2() {  # expect2 PATTERN ARGS...: exit status 2, one line naming what is wrong
    local pattern=$1; shift
    "$k" "$@" >"$tmp/out" 2>"$tmp/err"
    local got=$?
    if [ "$got" -ne 2 ]; then bad "kyvadlo $* exited $got, wanted 2"; return; fi
    grep -q -- "$pattern" "$tmp/err" && [ "$(wc -l <"$tmp/err")" -eq 1 ] && ok || bad "kyvadlo $*: $(cat "$tmp/err")"
}

bg=(--model driven --l 9.8 --g 9.8 --c 0.5 --omega-drive 0.6666666666666666)

# --- simulate: the energy's change is the drive's work less the damping's loss
"$k" simulate "${bg[@]}" --drive 1.2 --phi0 0.3 --t-end 60 --samples 61 -o "$tmp/d.json" &&
"$k" simulate "${bg[@]}" --drive 1.2 --phi0 0.3 --t-end 60 --samples 61 -o "$tmp/d.csv" || bad "simulate driven ran"
python3 - "$tmp/d.json" "$tmp/d.csv" <<'PY' && ok || bad "driven energy balance"
import csv, json, sys
d = json.load(open(sys.argv[1]))
assert d["model"] == "driven" and d["method"] == "dop853", d["method"]
assert d["columns"] == ["t", "phi", "dphi", "energy", "drive_work", "damping_loss"], d["columns"]
assert d["parameters"]["drive"] == 1.2 and abs(d["parameters"]["omega_drive"] - 2 / 3) < 1e-15
rows = list(csv.DictReader(open(sys.argv[2])))
e0 = float(rows[0]["energy"])
assert float(rows[0]["drive_work"]) == 0 and float(rows[0]["damping_loss"]) == 0
worst = max(abs(float(r["energy"]) - e0 - float(r["drive_work"]) + float(r["damping_loss"])) for r in rows)
assert worst < 1e-8, worst
assert max(abs(float(r["drive_work"])) for r in rows) > 1, "the drive did work"
for k in ("drive_work", "damping_loss"): assert k in d["error_estimates"], d["error_estimates"]
PY
expect2 "--method symplectic: allowed: auto, dopri5, dop853, rkf78, bulirsch-stoer, rk4 (symplectic needs a conserved" simulate "${bg[@]}" --drive 1 --method symplectic --t-end 1 --samples 2
expect2 "--method rosenbrock4: allowed: .*autonomous" simulate "${bg[@]}" --drive 1 --method rosenbrock4 --t-end 1 --samples 2
expect2 "--method exact: allowed: .*no closed form" simulate "${bg[@]}" --drive 1 --method exact --t-end 1 --samples 2
expect2 "--drive 1: allowed: 0 for the damped model" simulate --model damped --c 0.5 --drive 1 --t-end 1 --samples 2
expect2 "--omega-drive 2: allowed: only with --model driven or linear-driven" simulate --omega-drive 2 --t-end 1 --samples 2
expect2 "--model 'driven': allowed: linear, linear-damped, simple, damped, double$" stability --model driven
# The undriven models' output does not change with the new options present.
"$k" simulate --model damped --c 0.3 --phi0 1 --t-end 5 --samples 6 | head -1 | grep -qx "t,phi,dphi,energy" && ok || bad "damped columns"

# --- bifurcation: Baker and Gollub's period 1 at A = 0.9 and 1.35, chaos at 1.5
"$k" bifurcation "${bg[@]}" --param drive --from 0.9 --to 1.5 --steps 3 --points 16 -o "$tmp/b.csv" || bad "bifurcation ran"
"$k" bifurcation "${bg[@]}" --param drive --from 0.9 --to 1.5 --steps 3 --points 16 --threads 1 -o "$tmp/b1.csv" || bad "bifurcation on one thread"
cmp -s "$tmp/b.csv" "$tmp/b1.csv" && ok || bad "bifurcation differs with the thread count"
python3 - "$tmp/b.csv" <<'PY' && ok || bad "bifurcation numbers"
import csv, math, sys
rows = list(csv.reader(open(sys.argv[1])))
assert rows[0] == ["drive", "phi", "dphi"], rows[0]
cols = {}
for a, phi, dphi in rows[1:]:
    assert -math.pi <= float(phi) < math.pi
    cols.setdefault(float(a), []).append((float(phi), float(dphi)))
assert sorted(cols) == [0.9, 1.2, 1.5] and all(len(c) == 16 for c in cols.values()), cols.keys()
spread = lambda c: max(max(p[0] for p in c) - min(p[0] for p in c), max(p[1] for p in c) - min(p[1] for p in c))
assert spread(cols[0.9]) < 1e-6 and spread(cols[1.5]) > 0.5, (spread(cols[0.9]), spread(cols[1.5]))
PY
expect2 "--model 'simple': allowed: driven" bifurcation --model simple --from 1 --to 2 --steps 3
expect2 "--to 0.5: allowed: a value above --from" bifurcation "${bg[@]}" --from 1 --to 0.5 --steps 3
expect2 "--param 'g': allowed: drive, omega-drive, c" bifurcation "${bg[@]}" --param g --from 1 --to 2 --steps 3
expect2 "--steps 1: allowed: an integer from 2" bifurcation "${bg[@]}" --from 1 --to 2 --steps 1
expect2 "--from -1: allowed: a number from 0" bifurcation "${bg[@]}" --from -1 --to 2 --steps 3
expect2 "--method symplectic: allowed:" bifurcation "${bg[@]}" --from 1 --to 2 --steps 3 --method symplectic
echo keep >"$tmp/keep.csv"
"$k" bifurcation "${bg[@]}" --from 1 --to 0.5 --steps 3 -o "$tmp/keep.csv" 2>/dev/null
[ "$(cat "$tmp/keep.csv")" = keep ] && ok || bad "a refused bifurcation touched its output"

# --- lyapunov: negative on the period-1 orbit (-c/2), positive in chaos
"$k" lyapunov "${bg[@]}" --drive 0.9 --t-end 2000 --json >"$tmp/l1.json" &&
"$k" lyapunov "${bg[@]}" --drive 1.5 --t-end 2000 --json >"$tmp/l2.json" || bad "lyapunov driven ran"
python3 - "$tmp/l1.json" "$tmp/l2.json" <<'PY' && ok || bad "driven exponents"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:])
assert abs(a["lambda_max"] + 0.25) < 2e-3, a
assert b["lambda_max"] > 0.05, b
assert a["transient_periods"] == 300 and a["periods"] == round(2000 / (3 * 3.141592653589793)), a
PY
expect2 "--transient 5: allowed: only with --model driven" lyapunov --transient 5
expect2 "--transient 5: allowed: only with --model driven" lyapunov --model double --transient 5
expect2 "--renormalise 1: allowed: the default" lyapunov "${bg[@]}" --drive 1 --renormalise 1

# --- linear-driven: its closed form is the automatic method; at resonance from rest
# phi = A t sin(t) / 2 (w = 1), 1 rad at t = 200 s
"$k" simulate --model linear-driven --l 9.8 --g 9.8 --drive 0.01 --t-end 200 --samples 401 -o "$tmp/r.json" &&
"$k" simulate --model linear-driven --l 9.8 --g 9.8 --drive 0.01 --t-end 200 --samples 401 -o "$tmp/r.csv" || bad "simulate linear-driven ran"
python3 - "$tmp/r.json" "$tmp/r.csv" <<'PY' && ok || bad "linear-driven at resonance"
import csv, json, math, sys
d = json.load(open(sys.argv[1]))
assert d["model"] == "linear-driven" and d["method"] == "exact", (d["model"], d["method"])
rows = list(csv.DictReader(open(sys.argv[2])))
worst = max(abs(float(r["phi"]) - 0.005 * float(r["t"]) * math.sin(float(r["t"]))) for r in rows)
assert worst < 1e-13, worst
PY
expect2 "--method rosenbrock4: allowed: auto, exact, dopri5" simulate --model linear-driven --drive 1 --method rosenbrock4 --t-end 1 --samples 2

finish driven
