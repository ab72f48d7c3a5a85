"""Figures 7.2 and 7.4-7.11 from the CSV files of example 05 (argument: the output folder)."""
import glob
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from plot_common import output_folder, plt, read_columns  # noqa: E402

out = output_folder()


def read(name):
    return read_columns(os.path.join(out, name))


# Figure 7.2 (or the single --case sneddon file).
files = sorted(glob.glob(os.path.join(out, "fig7_2_sneddon_n*.csv"))) or glob.glob(os.path.join(out, "sneddon.csv"))
if files:
    fig, ax = plt.subplots(figsize=(5, 4))
    for f in files:
        d = read(os.path.basename(f))
        ax.plot(d["z_over_half_height"], d["width_over_wmax"], "o", ms=3, label=os.path.basename(f)[:-4])
    zs = [k / 400 for k in range(401)]
    ax.plot(zs, [(1 - z * z) ** 0.5 for z in zs], "k-", label="Sneddon & Elliot (7.8)")
    ax.set_xlabel("Z / (H/2)")
    ax.set_ylabel("W / W_max")
    ax.set_xlim(0, 1)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig7_2_sneddon.png"), dpi=120)

d = read("fig7_4_width_vs_height.csv")
if d:
    fig, axs = plt.subplots(1, 2, figsize=(9, 4))
    for ax, key, title in ((axs[0], "W_nat", "natural fracture"), (axs[1], "W_hyd", "hydraulic fracture")):
        ax.plot([1e3 * w for w in d[key + "_unconstrained"]], d["z"], "o-", label="unconstrained")
        ax.plot([1e3 * w for w in d[key + "_constrained"]], d["z"], "s--", label="non-penetration")
        ax.set_xlabel(key + " [mm]")
        ax.set_ylabel("Z [m]")
        ax.set_title(title)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "fig7_4_width_vs_height.png"), dpi=120)


def sweep(name, xlabel, png, xscale=1.0, pressure=None):
    d = read(name)
    if not d:
        return
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    sHs = sorted(set(d["sigma_Hmax"]))
    for i, sH in enumerate(sHs):
        idx = [k for k in range(len(d["x"])) if d["sigma_Hmax"][k] == sH and
               (pressure is None or "pressure" not in d or abs(d["pressure"][k] - pressure) < 1)]
        x = [d["x"][k] * xscale for k in idx]
        c = "C%d" % i
        for ax, key in ((axs[0], "W_nat"), (axs[1], "W_hyd")):
            ax.plot(x, [1e3 * d[key + "_unconstrained"][k] for k in idx], "o-", color=c,
                    label="sHmax=%.4g MPa" % (sH / 1e6))
            ax.plot(x, [1e3 * d[key + "_constrained"][k] for k in idx], "s--", color=c, mfc="none")
        neg = [k for k in idx if d["unconstrained_W_nat_negative"][k] > 0]
        axs[0].plot([d["x"][k] * xscale for k in neg], [1e3 * d["W_nat_unconstrained"][k] for k in neg], "rx", ms=8)
    axs[0].axhline(0, color="k", ls=":", lw=1)
    for ax, key in ((axs[0], "W_nat"), (axs[1], "W_hyd")):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(key + " [mm]")
        ax.legend(fontsize=7)
    fig.suptitle("solid: unconstrained (as in the dissertation); dashed, open: non-penetration; "
                 "red x: unconstrained W_nat < 0", fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, png), dpi=120)


sweep("fig7_5_width_vs_pressure.csv", "p [MPa]", "fig7_5_width_vs_pressure.png", 1e-6)
sweep("fig7_6_width_vs_height.csv", "H1 = H2 [m] (p = 14.13 MPa)", "fig7_6_width_vs_height.png", pressure=1.413e7)
sweep("fig7_7_full_vs_partial_height.csv", "H2 [m]", "fig7_7_full_vs_partial_height.png")
sweep("fig7_8_width_vs_hf_length.csv", "L1 + L2 [m]", "fig7_8_width_vs_hf_length.png")
sweep("fig7_9_width_vs_nf_length.csv", "L3 [m]", "fig7_9_width_vs_nf_length.png")
sweep("fig7_10_width_vs_location.csv", "L1 / (L1 + L2)", "fig7_10_width_vs_location.png")
sweep("fig7_11_width_vs_orientation.csv", "theta [deg]", "fig7_11_width_vs_orientation.png")

d = read("fig7_5_width_vs_pressure.csv")
if d:
    fig, ax = plt.subplots(figsize=(5, 4))
    for dd, key in ((0.25, "d_over_W_nat_0_25mm"), (0.4, "d_over_W_nat_0_4mm")):
        pts = [(d["x"][k] / 1e6, d[key][k]) for k in range(len(d["x"])) if d[key][k] > 0]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], "o", label="d = %.2f mm" % dd)
    ax.axhline(1.0, color="k", ls=":", lw=1)
    ax.set_yscale("log")
    ax.set_xlabel("p [MPa]")
    ax.set_ylabel("d / W_nat (non-penetration; closed NF omitted)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sec7_4_d_over_w_nat.png"), dpi=120)
