"""Example 09, Figure 6.7 (dissertation 6.3.3): the particles at counter 1, from figure_6.7.csv
(one row per counter-1 crossing): x and y velocity versus the lateral position y, one row of
panes per beta, filled where the particle went on into the branch (counter 3). As the
dissertation, the first 200 particles with a known fate are drawn, and their PTC
(fraction into the branch / beta) is compared with the run's PTC (6.8).
Writes figure_6.7.png and figure_6.7_summary.csv (beta, seed, counted, branch, subset_ptc, ptc)."""
import csv
import os
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

FIRST = 200
path = sys.argv[1]
name = os.path.splitext(os.path.basename(path))[0]
with open(path) as f:
    rows = list(csv.DictReader(f))
if not rows:
    sys.exit(0)
cases = defaultdict(list)
for r in rows:
    cases[(float(r["beta"]), int(float(r["seed"])))].append(r)
keys = sorted(cases, key=lambda k: (-k[0], k[1]))
fig, axes = plt.subplots(len(keys), 2, figsize=(9, 3.2 * len(keys)), squeeze=False)
summary = []
for row, key in enumerate(keys):
    rs = sorted(cases[key], key=lambda r: int(float(r["order"])))
    known = [r for r in rs if int(float(r["fate"])) != 0][:FIRST]
    into = [r for r in known if int(float(r["fate"])) == 1]
    past = [r for r in known if int(float(r["fate"])) == 2]
    beta = key[0]
    sub = len(into) / len(known) / beta if known else 0.0
    ptc = float(rs[0]["ptc"])
    summary.append((beta, key[1], len(known), len(into), sub, ptc))
    w1 = 4e-3  # W1 = 10 d (Table 6.1), to label y / W1
    for col, comp in enumerate(("vx", "vy")):
        ax = axes[row][col]
        ax.plot([float(r[comp]) for r in past], [float(r["y"]) / w1 for r in past], "o", mfc="none",
                color="0.4", ms=4, label="main slot (%d)" % len(past))
        ax.plot([float(r[comp]) for r in into], [float(r["y"]) / w1 for r in into], "o", color="C3", ms=4,
                label="into the branch (%d)" % len(into))
        ax.set_xlabel("particle %s velocity at counter 1 [m/s]" % comp[1])
        ax.set_ylabel("y / W1 (1: branch side)")
        ax.set_ylim(0, 1)
        ax.set_title("beta %g, seed %d: first %d, PTC %.2f (run %.2f)" % (beta, key[1], len(known), sub, ptc),
                     fontsize=9)
        ax.legend(fontsize=7)
fig.tight_layout()
fig.savefig(os.path.join(os.path.dirname(path), name + ".png"), dpi=120)
with open(os.path.join(os.path.dirname(path), name + "_summary.csv"), "w") as f:
    w = csv.writer(f)
    w.writerow(["beta", "seed", "counted", "branch", "subset_ptc", "ptc"])
    w.writerows(summary)
