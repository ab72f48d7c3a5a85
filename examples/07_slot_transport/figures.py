"""Example 07 figures: one PNG per figure CSV present in the output folder (chapter 3)."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from plot_common import plt, read_rows  # noqa: E402

out = sys.argv[1]


def rows(name):
    return read_rows(os.path.join(out, name))


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=90)
    plt.close(fig)


def by(rs, key):
    groups = {}
    for r in rs:
        groups.setdefault(key(r), []).append(r)
    return groups


r = rows("figure_3_2.csv")
if r:
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for pos, g in sorted(by(r, lambda q: q["position"]).items()):
        ax.plot([q["t"] for q in g], [q["up_over_uf_modified"] for q in g], label="centre" if pos == 0 else "wall")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("$u_p / U$")
    ax.set_title("Fig. 3.2: single particle, d/W 0.1, Re$_s$ 1")
    ax.legend()
    save(fig, "figure_3_2.png")

r = rows("figure_3_3.csv")
if r:
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for pos, g in sorted(by(r, lambda q: q["y0_over_d"] < 0).items()):
        lab = "centre" if pos else "near wall (y = 0.6 d)"
        ax.plot([q["d_over_w"] for q in g], [q["up_over_umax"] for q in g], "o-", label="ours, " + lab)
        ax.plot([q["d_over_w"] for q in g], [q["faxen_up_over_umax"] for q in g], "k--" if pos else "k:",
                label="Faxen free sphere, " + lab)
    ax.set_xlabel("d/W")
    ax.set_ylabel("$u_p / u_{max}$")
    ax.set_title("Fig. 3.3: single particle, Re$_s$ 1")
    ax.legend(fontsize=7)
    save(fig, "figure_3_3.png")


def series_label(q):
    if q["flow_index"] != 1:
        return "power law n %g, K %g" % (q["flow_index"], q["consistency"])
    if q["leak"] > 0:
        return "fluid loss a = %g m/s" % q["leak"]
    if q["diameter"] != 4e-4:
        return "d = %g mm" % (1e3 * q["diameter"])
    if q["consistency"] != 1e-3:
        return "mu = %g Pa s" % q["consistency"]
    if q["youngs"] != 5e6:
        return "E = %g MPa, nu %g" % (q["youngs"] / 1e6, q["poisson"] if "poisson" in q else 0.25)
    if q["rho_p"] != 2650:
        return "rho_p = %g" % q["rho_p"]
    return "Re$_s$ %g" % q["re"]


for name, title, ykey in [("3_4", "Fig. 3.4: single particle, centre plane", "up_over_uf_modified"),
                          ("3_5", "Fig. 3.5: power law, single particle", "up_over_umax"),
                          ("3_13", "Fig. 3.13: c 0.15, one parameter changed", "up_over_uf_modified"),
                          ("3_14", "Fig. 3.14: power law n 0.2, c 0.15", "up_over_uf_modified"),
                          ("3_15", "Fig. 3.15: particle properties, c 0.15", "up_over_uf_modified")]:
    r = rows("figure_%s.csv" % name)
    if not r:
        continue
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for lab, g in by(r, series_label).items():
        ax.plot([q["d_over_w"] for q in g], [q[ykey] for q in g], "o-", label=lab)
    if name in ("3_14", "3_15"):
        # the base case: figure 3.13's (same scale), else Figure 3.10's seed 1
        b13 = [q for q in (rows("figure_3_13.csv") or []) if series_label(q) == "Re$_s$ 1000"]
        base, lab = (b13, "base (Fig. 3.13 run)") if b13 else (rows("figure_3_10.csv") or [], "base (Fig. 3.10 seed 1)")
        g = [q for q in base if q["seed"] == 1 and q["d_over_w"] in {x["d_over_w"] for x in r}]
        if g:
            g = sorted(g, key=lambda q: q["d_over_w"])
            ax.plot([q["d_over_w"] for q in g], [q["up_over_uf_modified"] for q in g], "ks-", label=lab)
    if name == "3_4" or name == "3_5":
        ax.plot([q["d_over_w"] for q in r], [q["faxen_up_over_umax"] * (1.5 if ykey != "up_over_umax" else 1) for q in r],
                "k--", label="Faxen free sphere" + (" x 3/2" if ykey != "up_over_umax" else ""))
    ax.set_xlabel("d/W")
    ax.set_ylabel("$u_p/u_{max}$" if ykey == "up_over_umax" else "$\\langle u_p\\rangle / (\\langle u_f\\rangle(1-c))$")
    ax.set_title(title)
    ax.legend(fontsize=7)
    save(fig, "figure_%s.png" % name)

r = rows("figure_3_6.csv")
if r:
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    for re, g in sorted(by(r, lambda q: q["re"]).items()):
        ax[0].plot([q["c"] for q in g], [q["up_over_uf"] for q in g], "o-", label="Re$_p$ %g" % re)
        ax[1].plot([q["c"] for q in g], [q["up_over_uf_modified"] for q in g], "o-", label="Re$_p$ %g" % re)
    cs = [0, 0.3]
    ax[0].plot(cs, [1 - c for c in cs], "k--", label="1 - c (3.16)")
    ax[1].axhline(1.0, color="k", ls="--", label="(3.16)")
    for a in ax:
        a.set_xlabel("c")
        a.legend(fontsize=8)
    ax[0].set_ylabel("$\\langle u_p\\rangle / \\langle u_f\\rangle$")
    ax[1].set_ylabel("$\\langle u_p\\rangle / (\\langle u_f\\rangle(1-c))$")
    fig.suptitle("Fig. 3.6: uniform flow")
    save(fig, "figure_3_6.png")

r = rows("figure_3_8.csv")
if r:
    snaps = sorted({q["t"] for q in r if q["kind"] == 0})
    fig, ax = plt.subplots(1, len(snaps) + 1, figsize=(3.2 * (len(snaps) + 1), 3.2))
    for a, t in zip(ax, snaps):
        g = [q for q in r if q["kind"] == 0 and q["t"] == t]
        a.plot([q["y_over_w"] for q in g], [q["value"] for q in g], "o", ms=3)
        a.set_title("t = %.3f s" % t)
        a.set_xlabel("y/W")
        a.set_ylim(0, 1.8)
    ax[0].set_ylabel("$u_p / U$")
    tr = [q for q in r if q["kind"] == 2]
    ax[-1].plot([q["t"] for q in tr], [q["value"] for q in tr])
    ax[-1].set_xlabel("t [s]")
    ax[-1].set_title("mean $u_p/U$")
    fig.suptitle("Fig. 3.8: d/W 0.1, c 0.15, Re$_s$ 1000")
    save(fig, "figure_3_8.png")
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for t in snaps:
        g = [q for q in r if q["kind"] == 1 and q["t"] == t]
        ax.step([q["y_over_w"] for q in g], [q["value"] for q in g], where="mid", label="t = %.3f s" % t)
    ax.set_xlabel("y/W")
    ax.set_ylabel("c (9 bins)")
    ax.set_title("Fig. 3.9: concentration across the slot")
    ax.legend(fontsize=8)
    save(fig, "figure_3_9.png")

r10, r11 = rows("figure_3_10.csv"), rows("figure_3_11.csv")
if r10:
    fig, ax = plt.subplots(figsize=(5, 3.5))
    g = by(r10, lambda q: q["d_over_w"])
    xs = sorted(g)
    vals = [sorted(q["up_over_uf_modified"] for q in g[x]) for x in xs]
    ax.plot(xs, [v[0] for v in vals], "v-", label="min of seeds")
    ax.plot(xs, [v[len(v) // 2] for v in vals], "o-", label="middle")
    ax.plot(xs, [v[-1] for v in vals], "^-", label="max")
    c = sum(q["c"] for q in r10) / len(r10)
    ax.plot(xs, [r10[[q["d_over_w"] for q in r10].index(x)]["h_5_2"] / (1 - c) for x in xs], "k--", label="h (5.2) / (1 - c)")
    ax.plot(xs, [r10[[q["d_over_w"] for q in r10].index(x)]["slot_model_3_17"] / (1 - c) for x in xs], "k:", label="slot model (3.17) / (1 - c)")
    ax.set_xlabel("d/W")
    ax.set_ylabel("$\\langle u_p\\rangle / (\\langle u_f\\rangle(1-c))$")
    ax.set_title("Fig. 3.10: c 0.15, three seedings")
    ax.legend(fontsize=7)
    save(fig, "figure_3_10.png")
if r11 or r10:
    allr = (r10 or []) + (r11 or [])
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    for cn, g in sorted(by([q for q in allr if q["seed"] == 1], lambda q: q["c_nominal"]).items()):
        g = sorted(g, key=lambda q: q["d_over_w"])
        l = ax[0].plot([q["d_over_w"] for q in g], [q["up_over_uf"] for q in g], "o-", label="c %g" % cn)[0]
        ax[0].plot([q["d_over_w"] for q in g], [q["h_5_2"] for q in g], "--", color=l.get_color(), lw=0.8)
        ax[1].plot([q["d_over_w"] for q in g], [q["up_over_uf_modified"] for q in g], "o-", color=l.get_color(), label="c %g" % cn)
    ax[0].set_ylabel("$\\langle u_p\\rangle / \\langle u_f\\rangle$ (dashed: h (5.2))")
    ax[1].set_ylabel("$\\langle u_p\\rangle / (\\langle u_f\\rangle(1-c))$")
    for a in ax:
        a.set_xlabel("d/W")
        a.legend(fontsize=7)
    fig.suptitle("Fig. 3.11: concentration series (seed 1)")
    save(fig, "figure_3_11.png")

r = rows("combined.csv")
m = rows("combined_models.csv")
if r:
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    for c, g in sorted(by(r, lambda q: round(q["c"], 2)).items()):
        g = sorted(g, key=lambda q: q["d_over_w"])
        l = ax[0].plot([q["d_over_w"] for q in g], [q["up_x_over_uf"] for q in g], "o-", label="c %.2f" % c)[0]
        if m:
            gm = sorted([q for q in m if round(q["c"], 2) == c], key=lambda q: q["d_over_w"])
            ax[0].plot([q["d_over_w"] for q in gm], [q["h_5_2"] for q in gm], "--", color=l.get_color(), label="h (5.2)")
        ax[1].plot([q["d_over_w"] for q in g], [q["settling_velocity"] for q in g], "o-", color=l.get_color(), label="c %.2f" % c)
        ax[1].plot([q["d_over_w"] for q in g], [q["settling_velocity_liu"] for q in g], "--", color=l.get_color(), label="Liu (5.1)")
    ax[0].set_ylabel("$\\langle u_{p,x}\\rangle / \\langle u_f\\rangle$")
    ax[1].set_ylabel("settling velocity [m/s]")
    for a in ax:
        a.set_xlabel("d/W")
        a.legend(fontsize=7)
    fig.suptitle("Flow and gravity together (periodic slot)")
    save(fig, "combined.png")
