#!/usr/bin/env python3
"""High-precision states of the simple pendulum near its separatrix, for the closed-form tests.

Writes closed_form_hard.csv beside this script: for each case (a start phi0, v0 and w^2 = g/l,
all doubles taken as exact) the angle and rate at the times kyvadlo samples, t_end i / (n - 1)
in double arithmetic, evaluated with mpmath at 80 digits from Jacobi's elliptic functions:
  libration  phi = 2 atan2(k sn u, dn u),  v = 2 k w cn u,   u = w t + F(atan2(s, p) | k^2)
  rotation   phi = 2 sign am u,             v = 2 sign k w dn u,  u = k w t + F(sign phi0/2 | 1/k^2)
with s = sin(phi0/2), p = v0/(2w), k^2 = s^2 + p^2 (DLMF 22.19.2 and 22.19.3). For n = 100 001
every 211th sample and the last are kept. Run with python3 and mpmath; the output is committed.
"""
import math
import os

import mpmath as M

M.mp.dps = 80
W2 = 9.8
TWO_W = 2.0 * math.sqrt(W2)  # the double nearest the separatrix speed from phi = 0


def state(phi0, v0, w2, t):
    phi0, v0, w2, t = M.mpf(phi0), M.mpf(v0), M.mpf(w2), M.mpf(t)
    w = M.sqrt(w2)
    off = 2 * M.pi * M.nint(phi0 / (2 * M.pi))
    ph = phi0 - off
    s, c, p = M.sin(ph / 2), M.cos(ph / 2), v0 / (2 * w)
    k2 = s * s + p * p
    kp2 = (c - abs(p)) * (c + abs(p))
    if kp2 > 0:
        m = k2
        k = M.sqrt(k2)
        u = w * t + M.ellipf(M.atan2(s, p), m)
        sn, cn, dn = (M.ellipfun(f, u, m=m) for f in ("sn", "cn", "dn"))
        return 2 * M.atan2(k * sn, dn) + off, 2 * k * w * cn
    if kp2 == 0:
        raise ValueError("a start exactly on the separatrix")
    sg = 1 if v0 > 0 else -1
    kk = M.sqrt(k2)
    m = 1 / k2
    u = kk * w * t + M.ellipf(M.atan2(sg * s, c), m)
    big_k = M.ellipk(m)
    n = M.floor((u + big_k) / (2 * big_k))  # am(u + 2K) = am(u) + pi
    r = u - 2 * big_k * n
    sn, cn, dn = (M.ellipfun(f, r, m=m) for f in ("sn", "cn", "dn"))
    return sg * 2 * (M.atan2(sn, cn) + n * M.pi) + off, sg * 2 * kk * w * dn


CASES = [
    ("170deg", math.radians(170.0), 0.0),
    ("179.9deg", math.radians(179.9), 0.0),
    ("179.99999deg", math.radians(179.99999), 0.0),
    ("179.9999999999deg", math.radians(179.9999999999), 0.0),
    ("pi-1ulp", math.nextafter(math.pi, 0.0), 0.0),
    ("pi", math.pi, 0.0),
    ("v0=2w", 0.0, TWO_W),
    ("v0=2w-1e-9", 0.0, TWO_W * (1 - 1e-9)),
    ("v0=2w+1ulp", 0.0, math.nextafter(TWO_W, 7.0)),
    ("v0=2w+1e-12", 0.0, TWO_W * (1 + 1e-12)),
    ("v0=2w+1e-6", 0.0, TWO_W * (1 + 1e-6)),
    ("v0=-2w-1e-9", 0.0, -TWO_W * (1 + 1e-9)),
]
T_END = 100.0


def main():
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "closed_form_hard.csv")
    with open(out, "w") as f:
        f.write("case,phi0,v0,w2,t_end,n,i,t,phi,v\n")
        for name, phi0, v0 in CASES:
            for n in (401, 100001):
                keep = range(n) if n <= 401 else list(range(0, n, 211)) + [n - 1]
                for i in keep:
                    t = T_END * float(i) / float(n - 1)
                    if i == n - 1:
                        t = T_END
                    phi, v = state(phi0, v0, W2, t)
                    f.write(f"{name},{phi0!r},{v0!r},{W2!r},{T_END!r},{n},{i},{t!r},"
                            f"{M.nstr(phi, 25)},{M.nstr(v, 25)}\n")


if __name__ == "__main__":
    main()
