"""Figures of example 02: Chung & Ooi tests against theory (reads the CSVs in argv[1])."""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

out = sys.argv[1]


def load(name):
    return np.genfromtxt(os.path.join(out, name), delimiter=",", names=True)


def paper_figure():
    """--paper-curves: each paper curve (markers) with the three laws at its points."""
    import csv
    rows = list(csv.DictReader(open(os.path.join(out, "paper_points.csv"))))
    keys = []
    for r in rows:
        k = (r["test"], r["quantity"])
        if k not in keys:
            keys.append(k)
    fig, axs = plt.subplots(2, 4, figsize=(16, 7))
    for ax, (t, q) in zip(axs.flat, keys):
        curves = []
        for r in rows:
            if (r["test"], r["quantity"]) == (t, q) and r["curve"] not in curves:
                curves.append(r["curve"])
        for i, c in enumerate(curves):
            pts = [r for r in rows if (r["test"], r["quantity"], r["curve"]) == (t, q, c)]
            x = [float(r["x"]) for r in pts]
            col = "C%d" % i
            ax.plot(x, [float(r["paper"]) for r in pts], "o", color=col, mfc="none", label=c + " (paper)")
            ax.plot(x, [float(r["default"]) for r in pts], "-", color=col, lw=1, label=c + " default")
            ax.plot(x, [float(r["mindlin_deresiewicz"]) for r in pts], "--", color=col, lw=1, label=c + " MD")
        ax.set_title("%s %s" % (t, q), fontsize=8)
        ax.legend(fontsize=5)
    for ax in list(axs.flat)[len(keys):]:
        ax.axis("off")
    fig.suptitle("Chung & Ooi (2011) curves (markers) against the default law (-) and Mindlin-Deresiewicz (--)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "paper_curves.png"), dpi=110)


if os.path.exists(os.path.join(out, "paper_points.csv")) and not os.path.exists(os.path.join(out, "test3.csv")):
    paper_figure()
    sys.exit(0)


# Test 3: restitution
d = load("test3.csv")
fig, ax = plt.subplots(figsize=(5, 4))
for m, label in ((0, "Al oxide"), (1, "cast iron")):
    s = d[d["material"] == m]
    ax.plot(s["restitution_in"], s["restitution_out"], "o", label=label + " (F_n may be tensile)")
    ax.plot(s["restitution_in"], s["restitution_out_clamped"], "s", mfc="none", label=label + " (F_n >= 0)")
ax.plot([0, 1], [0, 1], "k-", lw=0.8, label="e_out = e_in")
ax.plot([0.2, 0.5, 0.9], [0.325, 0.550, 0.902], "kx", ms=9, label="clamped reference")
ax.set_xlabel("input restitution e")
ax.set_ylabel("rebound restitution")
ax.legend(fontsize=7)
ax.set_title("Chung & Ooi test 3")
fig.tight_layout()
fig.savefig(os.path.join(out, "test3.png"), dpi=120)

# Test 4
d = load("test4.csv")
th = np.linspace(32.6, 85, 200)
mu, e, R, v = 0.092, 0.98, 0.0025, 3.9
t = np.tan(np.radians(th))
fig, axs = plt.subplots(1, 3, figsize=(12, 3.6))
axs[0].plot(d["incident_angle_deg"], d["tangential_restitution"], "o", label="proppant")
axs[0].plot(th, 1 - mu * (1 + e) / t, "k-", label="sliding theory")
md = load("test4_mindlin_deresiewicz.csv")
md = md[md["material"] == 0]
axs[0].plot(md["incident_angle_deg"], md["tangential_restitution"], "x", label="Mindlin-Deresiewicz")
axs[1].plot(md["incident_angle_deg"], md["angular_velocity_rad_s"], "x")
axs[2].plot(md["incident_angle_deg"], md["rebound_angle_deg"], "x")
axs[0].set_ylabel("tangential restitution")
axs[1].plot(d["incident_angle_deg"], d["angular_velocity_rad_s"], "o")
axs[1].plot(th, 2.5 * mu * (1 + e) * v * np.cos(np.radians(th)) / R, "k-")
axs[1].set_ylabel("|omega'| [rad/s]")
axs[2].plot(d["incident_angle_deg"], d["rebound_angle_deg"], "o")
axs[2].plot(th, np.degrees(np.arctan((t - 3.5 * mu * (1 + e)) / e)), "k-")
axs[2].set_ylabel("rebound angle of contact point [deg]")
for a in axs:
    a.set_xlabel("incident angle [deg]")
axs[0].legend(fontsize=8)
fig.suptitle("Chung & Ooi test 4 (Al oxide)")
fig.tight_layout()
fig.savefig(os.path.join(out, "test4.png"), dpi=120)

# Tests 5, 6, 8: rigid-body sliding limit
fig, axs = plt.subplots(2, 3, figsize=(12, 6))
for col, (name, xl) in enumerate((("test5.csv", "V_t [m/s]"), ("test6.csv", "omega_0 [rad/s]"),
                                  ("test8.csv", "omega_0 [rad/s]"))):
    d = load(name)
    s = d["theory_slides"] > 0
    axs[0, col].plot(d["x"], d["velocity_t_m_s"], "o", label="proppant")
    axs[0, col].plot(d["x"][s], d["theory_velocity_t_m_s"][s], "k-", label="rigid-body sliding")
    axs[1, col].plot(d["x"], d["angular_velocity_rad_s"], "o")
    axs[1, col].plot(d["x"][s], d["theory_angular_velocity_rad_s"][s], "k-")
    axs[0, col].set_title(name.replace(".csv", ""))
    axs[1, col].set_xlabel(xl)
axs[0, 0].set_ylabel("rebound tangential velocity [m/s]")
axs[1, 0].set_ylabel("rebound angular velocity [rad/s]")
axs[0, 0].legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(out, "tests5_6_8.png"), dpi=120)

# Tests 1, 2: Hertz peaks (ratio to theory)
fig, ax = plt.subplots(figsize=(5, 3.5))
labels = []
for name in ("test1.csv", "test2.csv"):
    d = load(name)
    for row in np.atleast_1d(d):
        labels.append(int(row["case"]))
        i = len(labels) - 1
        ax.bar(i - 0.25, row["max_overlap_m"] / row["theory_max_overlap_m"], 0.25, color="C0")
        ax.bar(i, row["max_force_N"] / row["theory_max_force_N"], 0.25, color="C1")
        ax.bar(i + 0.25, row["contact_time_s"] / row["theory_contact_time_s"], 0.25, color="C2")
ax.set_xticks(range(len(labels)))
ax.set_xticklabels(["glass", "limestone", "Al alloy", "Mg alloy"])
ax.set_ylim(0.98, 1.02)
ax.axhline(1.0, color="k", lw=0.8)
ax.set_ylabel("simulated / Hertz theory")
ax.legend(["theory", "max overlap", "max force", "contact time"], fontsize=7)
ax.set_title("Chung & Ooi tests 1-2")
fig.tight_layout()
fig.savefig(os.path.join(out, "tests1_2.png"), dpi=120)
print("plots written to", out)
