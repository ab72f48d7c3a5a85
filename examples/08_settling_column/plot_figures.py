"""Example 08, figure mode: fig4_N.png from each fig4_N.csv present in the output folder
(Figures 4.2-4.9 of the dissertation's chapter 4)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from plot_common import plt, read_rows  # noqa: E402

out = sys.argv[1]


def rows(name):
    return read_rows(os.path.join(out, name))


def faxen_centre(b):
    """Faxen's two-wall series at the centre plane (shared/reference/wall_corrections.md)."""
    return 1.0 / (1 - 1.004 * b + 0.418 * b**3 + 0.21 * b**4 - 0.169 * b**5)


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def series(data, group, x="d_over_w", y="settling_velocity", where=None):
    """{group value: (xs, ys)} sorted by x, rows filtered by `where`."""
    out_ = {}
    for r in data:
        if where and not where(r):
            continue
        out_.setdefault(r[group], []).append((r[x], r[y]))
    return {g: tuple(zip(*sorted(v))) for g, v in sorted(out_.items())}


# Figure 4.2: single particle F_t against Faxen's centre series and the one-wall bound.
d = rows("fig4_2.csv")
if d:
    fig, ax = plt.subplots(figsize=(5.5, 4))
    bs = [0.3 + 0.005 * i for i in range(111)]
    ax.plot([b for b in bs if b <= 0.5], [faxen_centre(b) for b in bs if b <= 0.5], "k-",
            label="Faxen two-wall series, centre")
    ax.plot([b for b in bs if b >= 0.5], [faxen_centre(b) for b in bs if b >= 0.5], "k--",
            label="same, beyond its range (d/W > 0.5)")
    ax.axhline(2.3603, color="grey", ls=":", label="Faxen one wall, 1.1 radii (lower bound)")
    for off, m, lab in [(0.0, "o", "centre"), (1.1, "s", "1.1 radii from a wall")]:
        for length, fill in [(5.0, "none"), (15.0, None)]:
            s = [r for r in d if abs(r["wall_offset"] - off) < 1e-9 and r["length_d"] == length]
            if s:
                ax.plot([r["d_over_w"] for r in s], [r["force_coefficient"] for r in s], m, mfc=fill,
                        color="C0" if off == 0 else "C1", label="proppant, %s, L = %gd" % (lab, length))
    ax.set_xlabel("d/W")
    ax.set_ylabel("F_t = u_Stokes / u (4.3)")
    ax.set_title("Figure 4.2: single particle, mu 0.1 Pa s, %d cells/d" % d[0]["cells"])
    ax.legend(fontsize=7)
    save(fig, "fig4_2.png")

# Figure 4.3: transient of the d/W 0.8, c 0.15 case, open and closed.
d = rows("fig4_3_transient.csv")
if d:
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for closed, lab in [(0.0, "open"), (1.0, "closed")]:
        s = [r for r in d if r["closed"] == closed]
        if not s:
            continue
        t = [r["t"] for r in s]
        ax[0].plot(t, [r["settling_velocity"] for r in s], label=lab + " column")
        ax[1].plot(t, [r["fluid_w_particle_region"] for r in s], label=lab + " column")
    ax[0].set_ylabel("mean particle settling velocity -<u_p,z> [m/s]")
    ax[1].set_ylabel("<u_f,z> in the particle region (4.9) [m/s]")
    for a in ax:
        a.set_xlabel("t [s]")
        a.legend(fontsize=8)
    ax[0].set_title("Figure 4.3: d/W 0.8, c 0.15")
    save(fig, "fig4_3.png")

# Figures 4.4 and 4.5: d/W and c, open (solid) and closed (dashed).
d = rows("fig4_4.csv")
if d:
    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    cs = sorted({r["c_target"] for r in d})
    dws = sorted({r["d_over_w"] for r in d})
    for closed, ls in [(0.0, "-"), (1.0, "--")]:
        lab = "closed" if closed else "open"
        for c, (x, y) in series(d, "c_target", where=lambda r: r["closed"] == closed).items():
            ax[0].plot(x, y, "o" + ls, color="C%d" % cs.index(c), label="c %.2f, %s" % (c, lab))
        for dw, (x, y) in series(d, "d_over_w", x="c", where=lambda r: r["closed"] == closed).items():
            ax[1].plot(x, y, "o" + ls, color="C%d" % dws.index(dw), label="d/W %.2f, %s" % (dw, lab))
    liu = series(d, "c_target", y="u_liu_5_1", where=lambda r: r["closed"] == 0.0)
    for c, (x, y) in liu.items():
        ax[0].plot(x, y, "k:", lw=0.8)
    ax[0].plot([], [], "k:", lw=0.8, label="Liu (5.1)")
    ax[0].set_xlabel("d/W")
    ax[1].set_xlabel("c")
    for a in ax:
        a.set_ylabel("settling velocity [m/s]")
        a.legend(fontsize=6, ncol=2)
    ax[0].set_title("Figure 4.4: d 0.4 mm, water")
    save(fig, "fig4_4.png")
    fig, ax = plt.subplots(figsize=(5.5, 4))
    for closed, ls in [(0.0, "-")]:  # (4.9) needs the top-face inflow: open columns only
        lab = "closed" if closed else "open"
        for dw, (x, y) in series(d, "d_over_w", x="c", y="fluid_w_particle_region",
                                 where=lambda r: r["closed"] == closed).items():
            ax.plot(x, y, "o" + ls, color="C%d" % dws.index(dw), label="d/W %.2f, %s" % (dw, lab))
    ax.set_xlabel("c")
    ax.set_ylabel("<u_f,z> in the particle region (4.9) [m/s]")
    ax.set_title("Figure 4.5")
    ax.legend(fontsize=6, ncol=2)
    save(fig, "fig4_5.png")

# Figures 4.6-4.9: one parameter varied, settling velocity and a force coefficient vs d/W.
for name, key, fmt, coefs in [("fig4_6", "d", "d %.2f mm", [("force_coefficient_bird", "F_t,B (4.4)", "fig4_6"),
                                                              ("force_coefficient", "F_t,S (4.2)", "fig4_7")]),
                              ("fig4_8", "rho_p", "rho_p %.0f", [("force_coefficient", "F_t,S (4.2)", "fig4_8")]),
                              ("fig4_9", "mu", "mu %.1f mPa s", [("force_coefficient_bird", "F_t,B (4.4)",
                                                                  "fig4_9")])]:
    d = rows(name + ".csv")
    if not d:
        continue
    scale = 1e3 if key in ("d", "mu") else 1.0
    for coef, clabel, png in coefs:
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for g, (x, y) in series(d, key).items():
            ax[0].plot(x, y, "o-", label=fmt % (g * scale))
        for g, (x, y) in series(d, key, y=coef).items():
            ax[1].plot(x, y, "o-", label=fmt % (g * scale))
        ax[0].set_ylabel("settling velocity [m/s]")
        ax[1].set_ylabel("<%s> = u_ref / <u>" % clabel)
        for a in ax:
            a.set_xlabel("d/W")
            a.legend(fontsize=8)
        ax[0].set_title("Figure %s: c 0.15, open column" % png[3:].replace("_", "."))
        save(fig, png + ".png")
