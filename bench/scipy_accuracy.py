#!/usr/bin/python3
"""scipy's peer points for `kyvadlo bench accuracy`: solve_ivp (RK45, DOP853, LSODA) on the
same cases, tolerances and sample times, its error measured against kyvadlo's exported
reference the same way (largest angle error over the samples), its time the median of
in-process repeats of the solve_ivp call. The long energy run is left out (minutes per point).

  build/release/src/kyvadlo bench accuracy --export DIR
  /usr/bin/python3 bench/scipy_accuracy.py DIR scipy.csv [REPEAT]   (Debian python3-scipy)
  build/release/src/kyvadlo bench accuracy --peer scipy.csv
  /usr/bin/python3 bench/scipy_accuracy.py --one DIR/case-NN.json METHOD TOL   (one solve)
"""
import glob
import json
import math
import statistics
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp


def rhs_for(c):
    w2, damp = c["w2"], c["c"]
    if c["kind"] in ("simple", "damped"):
        def f(t, x):
            return [x[1], -w2 * math.sin(x[0]) - damp * x[1]]
        return f
    if c["kind"] in ("linear", "linear-damped"):
        def f(t, x):
            return [x[1], -w2 * x[0] - damp * x[1]]
        return f
    m1, m2, l1, l2, g = c["m1"], c["m2"], c["l1"], c["l2"], c["g"]

    def f(t, x):  # the thesis's (5.17), as kyvadlo's double_rhs
        phi, dphi, gam, dgam = x
        d = gam - phi
        sd, cd = math.sin(d), math.cos(d)
        den = 2 * m1 + m2 - m2 * math.cos(2 * d)
        a1 = -(g * (2 * m1 + m2) * math.sin(phi) - g * m2 * math.sin(2 * gam - phi)
               - 2 * m2 * sd * (l1 * dphi * dphi * cd + l2 * dgam * dgam)) / (l1 * den)
        a2 = -(2 * sd * ((m1 + m2) * (g * math.cos(phi) + l1 * dphi * dphi) + l2 * m2 * dgam * dgam * cd)) / (l2 * den)
        return [dphi, a1, dgam, a2]
    return f


def one(path, method, tol):
    """One solve of one case, for whole-process timing; prints its error."""
    with open(path) as fh:
        c = json.load(fh)
    double = c["kind"] == "double"
    times = np.array(c["times"])
    ref = np.array(c["ref"])
    sol = solve_ivp(rhs_for(c), (0.0, times[-1]), c["x0"] if double else c["x0"][:2], method=method, t_eval=times,
                    rtol=max(tol, 2.3e-14), atol=tol)
    err = float(np.max(np.abs(sol.y[0] - ref[:, 0])))
    if double:
        err = max(err, float(np.max(np.abs(sol.y[2] - ref[:, 2]))))
    print(f"{c['name']}: {method} at {tol:g}: error {err:.2e} rad")


def main():
    if sys.argv[1] == "--one":
        one(sys.argv[2], sys.argv[3], float(sys.argv[4]))
        return
    folder, out = sys.argv[1], sys.argv[2]
    repeat = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    rows = ["tool,case,method,param,error,ms,rhs_evals"]
    for path in sorted(glob.glob(folder + "/case-*.json")):
        with open(path) as fh:
            c = json.load(fh)
        if c["energy"]:
            continue
        double = c["kind"] == "double"
        x0 = c["x0"] if double else c["x0"][:2]
        times = np.array(c["times"])
        ref = np.array(c["ref"])
        f = rhs_for(c)
        for method in ("RK45", "DOP853", "LSODA"):
            for tol in (1e-4, 1e-6, 1e-8, 1e-10, 1e-12):
                rtol = max(tol, 2.3e-14)
                ms = []
                for _ in range(repeat):
                    t0 = time.perf_counter()
                    sol = solve_ivp(f, (0.0, times[-1]), x0, method=method, t_eval=times, rtol=rtol, atol=tol)
                    ms.append(1e3 * (time.perf_counter() - t0))
                if not sol.success or sol.y.shape[1] != len(times):
                    err = math.inf
                else:
                    err = float(np.max(np.abs(sol.y[0] - ref[:, 0])))
                    if double:
                        err = max(err, float(np.max(np.abs(sol.y[2] - ref[:, 2]))))
                rows.append(f"scipy,{c['name']},{method},tol {tol:g},{err:.3e},{statistics.median(ms):.5g},{sol.nfev}")
                print(rows[-1], flush=True)
    with open(out, "w") as fh:
        fh.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
