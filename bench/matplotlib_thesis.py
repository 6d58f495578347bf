#!/usr/bin/env python3
"""Peer benchmark: the thesis's ten kinds of figure made with matplotlib, each saved as SVG,
PDF and PNG (300 dpi), for timing against `kyvadlo gallery thesis`.

    python3 bench/matplotlib_thesis.py OUT_DIR [FIGURE ...]    (default: all ten)

The physics is computed with numpy the straightforward way (closed forms, the AGM for the
period); the point is the cost of making and saving the figures. Needs matplotlib and numpy
(Debian: python3-matplotlib).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

G, L = 9.8, 1.0
W2 = G / L
W = np.sqrt(W2)
SIZE = (15 / 2.54, 9 / 2.54)
plt.rcParams.update({"font.family": "serif", "font.size": 10, "axes.grid": True, "grid.color": "#d4d4d4"})


def pi_ticks(ax, lo, hi, axis="x"):
    ks = np.arange(np.ceil(lo / np.pi), np.floor(hi / np.pi) + 1)
    labels = ["0" if k == 0 else ("π" if k == 1 else "−π" if k == -1 else f"{int(k)}π".replace("-", "−")) for k in ks]
    (ax.set_xticks if axis == "x" else ax.set_yticks)(ks * np.pi, labels)


def period_ratio(phi0):
    a, b = np.ones_like(phi0), np.cos(phi0 / 2)
    for _ in range(30):
        a, b = (a + b) / 2, np.sqrt(a * b)
    return 1 / a


def fig_2_1(ax):
    phi = np.radians(35)
    x, y = np.sin(phi), -np.cos(phi)
    ax.plot([0, x], [0, y], "k-", lw=1.5)
    ax.plot([0, 0], [0, -1.1], "k--", lw=0.6)
    ax.add_patch(plt.Circle((x, y), 0.05, color="#1f4e9c"))
    for dx, dy, name in [(0, -0.55, "$F_g$"), (0.55 * np.cos(phi) * x, 0.55 * np.cos(phi) * y, "$F_{gR}$"),
                         (-0.55 * np.sin(phi) * np.cos(phi), -0.55 * np.sin(phi) ** 2, "$F_{gT}$"),
                         (-0.45 * x, -0.45 * y, "$T$")]:
        ax.annotate("", (x + dx, y + dy), (x, y), arrowprops=dict(arrowstyle="->"))
        ax.text(x + dx * 1.1, y + dy * 1.1, name)
    for t, p in [("O", (-0.08, 0.02)), ("R", (-0.08, -1.0)), ("$l$", (0.15, -0.5)), ("$m$", (x + 0.07, y + 0.05))]:
        ax.text(*p, t)
    ax.set_aspect("equal")
    ax.axis("off")


def fig_5_1(ax):
    p, g = np.radians(30), np.radians(55)
    x1, y1 = np.sin(p), -np.cos(p)
    x2, y2 = x1 + 0.8 * np.sin(g), y1 - 0.8 * np.cos(g)
    ax.plot([0, x1, x2], [0, y1, y2], "k-", lw=1.5)
    ax.plot([0, 0], [0, -1.05], "k--", [x1, x1], [y1, y1 - 0.8], "k--", lw=0.6)
    for (xx, yy), t in [((x1, y1), "$m_1$"), ((x2, y2), "$m_2$")]:
        ax.add_patch(plt.Circle((xx, yy), 0.05, color="#1f4e9c"))
        ax.text(xx + 0.08, yy, t)
    ax.set_aspect("equal")
    ax.axis("off")


def levels_plot(ax, h, levels, xr, arrows=True):
    phi = np.linspace(*xr, 400)
    v = np.linspace(-8, 8, 400)
    P, V = np.meshgrid(phi, v)
    ax.contour(P, V, h(P, V), levels=levels, colors="k", linewidths=0.9)
    if arrows:
        ax.quiver(P[::40, ::40], V[::40, ::40], V[::40, ::40], -W2 * np.sin(P[::40, ::40]), alpha=0.4)
    pi_ticks(ax, *xr)


def fig_3_1(ax):
    levels_plot(ax, lambda p, v: v ** 2 / 2 + W2 * p ** 2 / 2 - W2, [-9, -7.5, -5.5, -3, 0, 3.5, 8, 13, 19], (-np.pi, np.pi))


def fig_3_2(ax):
    t = np.linspace(0, 12, 4000)
    a = 0.3
    b = np.sqrt(W2 - a * a)
    for p0, v0 in [(np.radians(170), 0), (-np.radians(170), 0), (0, 7.5), (0, -7.5)]:
        p = np.exp(-a * t) * (p0 * np.cos(b * t) + (v0 + a * p0) / b * np.sin(b * t))
        v = np.gradient(p, t)
        ax.plot(p, v, "k-", lw=0.9)
    pi_ticks(ax, -np.pi, np.pi)


def fig_4_1(ax):
    levels_plot(ax, lambda p, v: v ** 2 / 2 - W2 * np.cos(p), [-9, -7, -4.5, -2, 1, 4.5, 7.5, 14, 20, 27], (-3 * np.pi, 3 * np.pi))
    phi = np.linspace(-3 * np.pi, 3 * np.pi, 1000)
    ax.plot(phi, 2 * W * np.abs(np.cos(phi / 2)), "r-", phi, -2 * W * np.abs(np.cos(phi / 2)), "r-", lw=1.5)


def fig_4_2(fig):
    ax = fig.add_subplot(projection="3d")
    P, V = np.meshgrid(np.linspace(-2 * np.pi, 2 * np.pi, 61), np.linspace(-7, 7, 41))
    ax.plot_surface(P, V, V ** 2 / 2 - W2 * np.cos(P), cmap="viridis", rstride=1, cstride=1, edgecolor="k", linewidth=0.1)
    ax.plot_surface(P, V, np.full_like(P, W2), color="grey", alpha=0.4)


def fig_4_3(ax):
    a = np.linspace(1e-6, np.pi / 2, 400)
    t0 = 2 * np.pi * np.sqrt(L / G)
    c = np.cos(a / 2)
    ax.plot(a, t0 * period_ratio(a), "k-", label="$T$")
    ax.plot(a, np.full_like(a, t0), "--", label="$T_0$")
    ax.plot(a, -t0 * np.log(c) / (1 - c), ":", label="$T_{log}$")
    ax.plot(a, t0 * (1 + a ** 2 / 16), "-.", label="$T_{BR}$")
    ax.legend()


def fig_4_4(ax):
    a = np.linspace(1e-6, np.pi / 2, 400)
    c = np.cos(a / 2)
    t = period_ratio(a)
    for r, lab in [(1, "$T_0$"), (-np.log(c) / (1 - c), "$T_{log}$"), (1 + a ** 2 / 16, "$T_{BR}$")]:
        ax.plot(a, (r - t) / t, label=lab)
    ax.legend()


def linearized(ax, c):
    for k in range(-2, 3):
        x0 = k * np.pi
        J = np.array([[0, 1], [-W2 * np.cos(x0), -c]])
        lam, vec = np.linalg.eig(J)
        for r in np.linspace(0.2, 1.4, 5):
            ts = np.linspace(0, 6, 600)
            start = np.array([r, 0.0])
            coef = np.linalg.solve(vec, start.astype(complex))
            traj = np.real(vec @ (coef[:, None] * np.exp(np.outer(lam, ts))))
            keep = (np.abs(traj[0]) < np.pi / 2) & (np.abs(traj[1]) < 8)
            ax.plot(x0 + traj[0][keep], traj[1][keep], "k-", lw=0.9)
    pi_ticks(ax, -2.5 * np.pi, 2.5 * np.pi)


def fig_4_5(ax):
    linearized(ax, 0.0)


def fig_4_6(ax):
    linearized(ax, 0.8)


FIGURES = {"fig-2-1": fig_2_1, "fig-3-1": fig_3_1, "fig-3-2": fig_3_2, "fig-4-1": fig_4_1, "fig-4-2": fig_4_2,
           "fig-4-3": fig_4_3, "fig-4-4": fig_4_4, "fig-4-5": fig_4_5, "fig-4-6": fig_4_6, "fig-5-1": fig_5_1}


def main():
    out = sys.argv[1]
    names = sys.argv[2:] or list(FIGURES)
    os.makedirs(out, exist_ok=True)
    for name in names:
        fig = plt.figure(figsize=SIZE)
        if name == "fig-4-2":
            FIGURES[name](fig)
        else:
            FIGURES[name](fig.add_subplot())
        for ext in ("svg", "pdf", "png"):
            fig.savefig(os.path.join(out, f"{name}.{ext}"), dpi=300)
        plt.close(fig)


if __name__ == "__main__":
    main()
