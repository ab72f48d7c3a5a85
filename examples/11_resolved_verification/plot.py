"""Figures of example 11: the case's value against its reference, and the error against h."""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

out = sys.argv[1]
names = {0: "DirectForcing", 1: "FictitiousDomain<WithRotation>", 2: "FictitiousDomain<WithoutRotation>"}
labels = {
    "faxen": ("d / W", "F / (3 pi mu d U)", "Faxen (two walls)"),
    "shear": ("d / W", "omega / (gamma_dot / 2)", "gamma_dot / 2"),
    "spin": ("-", "|T| / (8 pi mu a^3 omega)", "8 pi mu a^3 omega"),
    "approach": ("gap / a", "F / (6 pi mu a U)", "Brenner (1961)"),
    "poiseuille": ("y / H", "U / U_max", "Faxen, small sphere (upper bound)"),
}
for case, (xl, yl, ref_label) in labels.items():
    path = os.path.join(out, case + ".csv")
    if not os.path.exists(path):
        continue
    with open(path) as f:
        rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    refs = sorted({(r["parameter"], r["reference"]) for r in rows})
    ax[0].plot([x for x, _ in refs], [y for _, y in refs], "k--", label=ref_label)
    for s in sorted({int(r["scheme"]) for r in rows}):
        for lub in sorted({int(r["lubrication"]) for r in rows}):
            for n in sorted({round(r["cells_per_d"], 2) for r in rows if r["scheme"] == s}):
                sel = [r for r in rows if r["scheme"] == s and round(r["cells_per_d"], 2) == n
                       and int(r["lubrication"]) == lub]
                ax[0].plot([r["parameter"] for r in sel], [r["value"] for r in sel], "o-",
                           label="%s, d/h = %.1f%s" % (names[s], n, ", lubrication" if lub else ""))
        for dw in sorted({r["parameter"] for r in rows if r["scheme"] == s}):
            sel = [r for r in rows if r["scheme"] == s and r["parameter"] == dw and r["error"] != 0.0
                   and int(r["lubrication"]) == 0]
            ax[1].loglog([1.0 / r["cells_per_d"] for r in sel], [abs(r["error"]) for r in sel], "o-",
                         label="%s, %s = %.2f" % (names[s], xl, dw))
    if case == "approach":
        ax[0].set_xscale("log")
        ax[0].set_yscale("log")
    ax[0].set_xlabel(xl)
    ax[0].set_ylabel(yl)
    ax[0].legend(fontsize=7)
    ax[1].axhline(0.03, color="0.6", ls=":", label="3 %")
    ax[1].set_xlabel("h / d")
    ax[1].set_ylabel("|relative error|")
    ax[1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out, case + ".png"), dpi=120)
