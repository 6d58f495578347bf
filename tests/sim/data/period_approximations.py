#!/usr/bin/env python3
"""Writes period_approximations.csv: every approximation of kyvadlo period (sim/period.cpp) as
T/T0, its published formula evaluated with mpmath at 50 digits, at a sweep of double amplitudes
from 1e-8 rad to the double just below pi. The amplitude is taken exactly as the double it is
(the CLI's deg is v * (pi/180) rounded once, as here). Rerun after adding an approximation:

    python3 tests/sim/data/period_approximations.py > tests/sim/data/period_approximations.csv
"""
import math

import mpmath as mp

mp.mp.dps = 50


def series(n_terms):
    # T/T0 = sum_n [(2n)! / (2^n n!)^2]^2 sin^(2n)(phi0/2), the first n_terms terms.
    def ratio(phi):
        k2 = mp.sin(phi / 2) ** 2
        return mp.fsum((mp.factorial(2 * n) / (2**n * mp.factorial(n)) ** 2) ** 2 * k2**n for n in range(n_terms))
    return ratio


def lima_arun(phi):  # T/T0 = -ln a / (1 - a), a = cos(phi0/2)
    a = mp.cos(phi / 2)
    return mp.mpf(1) if a == 1 else -mp.log(a) / (1 - a)


def ganley(phi):  # sqrt(x / sin x), x = (sqrt(3)/2) phi0
    x = mp.sqrt(3) / 2 * phi
    return mp.mpf(1) if x == 0 else mp.sqrt(x / mp.sin(x))


def molina(phi):  # (sin phi0 / phi0)^(-3/8)
    return mp.mpf(1) if phi == 0 else (mp.sin(phi) / phi) ** mp.mpf(-0.375)


def agm2(phi):  # 1 / ((a1 + b1)/2), a1 = (1 + a)/2, b1 = sqrt(a)
    a = mp.cos(phi / 2)
    return 1 / (((1 + a) / 2 + mp.sqrt(a)) / 2)


FORMULAS = {
    "T0": lambda phi: mp.mpf(1),
    "bernoulli": lambda phi: 1 + phi**2 / 16,
    "lima-arun": lima_arun,
    "series-2": series(2),
    "series-3": series(3),
    "series-5": series(5),
    "series-10": series(10),
    "kidd-fogg": lambda phi: 1 / mp.sqrt(mp.cos(phi / 2)),
    "ganley": ganley,
    "molina": molina,
    "agm-1": lambda phi: 1 / ((1 + mp.cos(phi / 2)) / 2),
    "agm-2": agm2,
    "log-asymptote": lambda phi: 2 / mp.pi * mp.log(4 / mp.cos(phi / 2)),
}


def amplitudes():
    deg = math.pi / 180
    centres = [1e-8, 1 * deg, 10 * deg, 90 * deg, 150 * deg, 170 * deg, 179 * deg, 179.9 * deg,
               179.99999 * deg, 179.9999999999 * deg, 179.9999999999999 * deg]
    out = []
    for c in centres:
        out += [math.nextafter(c, 0), c, math.nextafter(c, 4)]
    below_pi = math.nextafter(math.pi, 0)
    out += [math.nextafter(below_pi, 0), below_pi]
    out += [-170 * deg, -179.9999999999999 * deg, -below_pi]  # T/T0 is even in phi0
    return out


def main():
    print("name,phi0,ratio")
    for phi in amplitudes():
        for name, f in FORMULAS.items():
            r = f(mp.mpf(phi))  # mp.mpf of a float is exact
            print(f"{name},{phi!r},{mp.nstr(r, 40)}")


if __name__ == "__main__":
    main()
