"""Settling velocity and gap of the ten Cate sphere, with the experiment's measured peak velocity."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
with open(os.path.join(out, "trajectory.csv")) as f:
    rows = list(csv.DictReader(f))
t = [float(r["t"]) for r in rows]
gap = [float(r["gap_over_d"]) for r in rows]
v = [float(r["settling_velocity"]) for r in rows]
with open(os.path.join(out, "reference.csv")) as f:
    ref = list(csv.DictReader(f))[0]
u_inf = float(ref["terminal_velocity"])
u_peak = float(ref["measured_peak"])
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
ax[0].plot(t, v, "-", label="proppant")
ax[0].axhline(u_peak, color="k", ls="--", label="ten Cate et al. (2002), measured peak")
ax[0].axhspan(0.9 * u_peak, 1.1 * u_peak, color="0.9", label="$\\pm$10 %")
ax[0].axhline(u_inf, color="0.5", ls=":", label="$u_\\infty$ (unbounded)")
ax[0].set_xlabel("t [s]")
ax[0].set_ylabel("settling velocity [m/s]")
ax[0].legend()
ax[1].plot(t, gap, "-")
ax[1].set_xlabel("t [s]")
ax[1].set_ylabel("gap / D")
fig.tight_layout()
fig.savefig(os.path.join(out, "settling_sphere.png"), dpi=120)
