"""Settling velocity and gap of the ten Cate sphere, with the experiment's terminal velocity."""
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
    u_inf = float(list(csv.DictReader(f))[0]["terminal_velocity"])
fig, ax = plt.subplots(1, 2, figsize=(10, 4))
ax[0].plot(t, v, "-", label="proppant")
ax[0].axhline(u_inf, color="k", ls="--", label="ten Cate et al. (2002) $u_\\infty$")
ax[0].axhspan(0.9 * u_inf, 1.1 * u_inf, color="0.9", label="$\\pm$10 %")
ax[0].set_xlabel("t [s]")
ax[0].set_ylabel("settling velocity [m/s]")
ax[0].legend()
ax[1].plot(t, gap, "-")
ax[1].set_xlabel("t [s]")
ax[1].set_ylabel("gap / D")
fig.tight_layout()
fig.savefig(os.path.join(out, "settling_sphere.png"), dpi=120)
