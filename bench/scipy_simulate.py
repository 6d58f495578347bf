#!/usr/bin/python3
"""scipy's side of bench/simulate.sh: the simple pendulum (g = 9.8, l = 1) from PHI0 rad at
rest to T_END, SAMPLES equally spaced samples, solve_ivp DOP853 at atol TOL (rtol at its floor,
so that the absolute tolerance governs as kyvadlo's does), and the samples written as CSV with
numpy.savetxt. In-process: Python's start and imports are not counted. Prints the medians of
REPEAT runs, in seconds, one per line: the solve's wall time, the writing's, then the solve's
CPU time and the writing's (time.process_time: the steadier figure on a shared machine).

  /usr/bin/python3 bench/scipy_simulate.py PHI0 T_END SAMPLES TOL OUT.csv [REPEAT]
"""
import math
import statistics
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp


def main():
    phi0, t_end, samples, tol, out = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
    repeat = int(sys.argv[6]) if len(sys.argv) > 6 else 5
    w2 = 9.8 / 1.0

    def f(t, x):
        return [x[1], -w2 * math.sin(x[0])]

    times = np.linspace(0.0, t_end, samples)
    runs = []  # wall and CPU times of the solve and of the writing
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        sol = solve_ivp(f, (0.0, t_end), [phi0, 0.0], method="DOP853", t_eval=times, rtol=2.3e-14, atol=tol)
        t1, c1 = time.perf_counter(), time.process_time()
        np.savetxt(out, np.column_stack([sol.t, sol.y[0], sol.y[1]]), delimiter=",", header="t,phi,omega", comments="")
        t2, c2 = time.perf_counter(), time.process_time()
        runs.append((t1 - t0, t2 - t1, c1 - c0, c2 - c1))
    for k in range(4):
        print(f"{statistics.median(r[k] for r in runs):.4f}")


main()
