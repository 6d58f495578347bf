#!/usr/bin/env python3
"""Peer benchmark for teaching scene 1: the pendulum at 160 deg beside its phase point, made with
matplotlib's FuncAnimation and FFMpegWriter (libx264, yuv420p), for timing against
`kyvadlo render scenes/teaching/01-large-amplitude.toml`.

    /usr/bin/python3 bench/matplotlib_anim.py OUT.mp4 [SECONDS] [PRESET] [CRF]

The motion is integrated once with numpy (RK4, small steps) at the frame times; the point is
the cost of drawing and encoding. Needs Debian's python3-matplotlib and ffmpeg.
"""
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.animation as animation  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

out = sys.argv[1]
seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 3.0
preset = sys.argv[3] if len(sys.argv) > 3 else "veryfast"
crf = sys.argv[4] if len(sys.argv) > 4 else "20"
fps, w2 = 60, 9.8
n = int(round(seconds * fps))

# The trajectory at the frame times: RK4 with 20 substeps a frame.
state = np.array([np.radians(160.0), 0.0])
f = lambda s: np.array([s[1], -w2 * np.sin(s[0])])  # noqa: E731
traj = []
h = 1.0 / fps / 20
for _ in range(n):
    traj.append(state.copy())
    for _ in range(20):
        k1 = f(state); k2 = f(state + h / 2 * k1); k3 = f(state + h / 2 * k2); k4 = f(state + h * k3)
        state = state + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
traj = np.array(traj)

plt.style.use("dark_background")
fig = plt.figure(figsize=(19.2, 10.8), dpi=100)
ax1 = fig.add_axes([0.02, 0.05, 0.38, 0.9]); ax1.set_xlim(-1.2, 1.2); ax1.set_ylim(-1.2, 1.2); ax1.set_aspect("equal"); ax1.axis("off")
ax2 = fig.add_axes([0.47, 0.08, 0.5, 0.88]); ax2.set_xlim(-np.pi, np.pi); ax2.set_ylim(-7, 7); ax2.grid(alpha=0.2)
phi = np.linspace(-np.pi, np.pi, 400)
ax2.plot(phi, 2 * np.sqrt(w2) * np.abs(np.cos(phi / 2)), "r--", phi, -2 * np.sqrt(w2) * np.abs(np.cos(phi / 2)), "r--", lw=1)
P, V = np.meshgrid(np.linspace(-np.pi, np.pi, 300), np.linspace(-7, 7, 200))
ax2.contour(P, V, V ** 2 / 2 - w2 * np.cos(P), levels=[-w2 * np.cos(np.radians(160))], colors="grey")
rod, = ax1.plot([], [], "w-", lw=3)
bob, = ax1.plot([], [], "o", color="#4fa3ff", ms=30)
trail, = ax1.plot([], [], "-", color="#4fa3ff", lw=2, alpha=0.6)
point, = ax2.plot([], [], "o", color="#4fa3ff", ms=8)
ptrail, = ax2.plot([], [], "-", color="#4fa3ff", lw=2)
label = ax1.text(-1.1, 1.05, "", fontsize=16)


def update(k):
    p, v = traj[k]
    x, y = np.sin(p), -np.cos(p)
    rod.set_data([0, x], [0, y]); bob.set_data([x], [y])
    a = max(0, k - 48)
    trail.set_data(np.sin(traj[a:k + 1, 0]), -np.cos(traj[a:k + 1, 0]))
    point.set_data([p], [v]); ptrail.set_data(traj[max(0, k - 90):k + 1, 0], traj[max(0, k - 90):k + 1, 1])
    label.set_text(f"t = {k / fps:.2f} s")
    return rod, bob, trail, point, ptrail, label


t0 = time.perf_counter()
anim = animation.FuncAnimation(fig, update, frames=n, blit=True)
writer = animation.FFMpegWriter(fps=fps, codec="libx264", extra_args=["-preset", preset, "-crf", crf, "-pix_fmt", "yuv420p"])
anim.save(out, writer=writer)
print(f"matplotlib FuncAnimation: {n} frames in {time.perf_counter() - t0:.2f} s: {n / (time.perf_counter() - t0):.1f} frames/s")
