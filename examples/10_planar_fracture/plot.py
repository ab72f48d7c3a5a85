"""Figures of example 10 from its CSV files (argument: the output folder)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from plot_common import output_folder, plt, read_columns  # noqa: E402

out = output_folder()


def read(name):
    return read_columns(os.path.join(out, name))


def field_maps(name, fields, png, extra_title=""):
    d = read(name)
    if d is None:
        return
    xs = sorted(set(d["x"]))
    zs = sorted(set(d["z"]))
    nx, nz = len(xs), len(zs)
    fig, axes = plt.subplots(1, len(fields), figsize=(4.6 * len(fields), 4))
    if len(fields) == 1:
        axes = [axes]
    for ax, (key, label, scale) in zip(axes, fields):
        grid = [[0.0] * nx for _ in range(nz)]
        for x, z, v, s in zip(d["x"], d["z"], d[key], d["status"]):
            grid[zs.index(z)][xs.index(x)] = v * scale if s > 0 else float("nan")
        im = ax.imshow(grid, origin="lower", extent=[xs[0], xs[-1], zs[0], zs[-1]], aspect="auto", cmap="viridis")
        fig.colorbar(im, ax=ax, label=label)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("z [m]")
    fig.suptitle(extra_title)
    fig.tight_layout()
    fig.savefig(os.path.join(out, png), dpi=120)
    plt.close(fig)


front = read("front.csv")
comp = read("comparison.csv")
if front is not None and "radius" in front and "radius_mt" not in front:
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
    axes[0].loglog(front["t"], front["radius"], "-", label="simulated")
    axes[1].loglog(front["t"], front["w0"], "-", label="simulated")
    if comp is not None:
        axes[0].loglog(comp["t"], comp["radius_ref"], "ko", label="vertex solution")
        axes[1].loglog(comp["t"], comp["w0_ref"], "ko", label="vertex solution")
    axes[0].set_xlabel("t [s]")
    axes[0].set_ylabel("mean front radius [m]")
    axes[1].set_xlabel("t [s]")
    axes[1].set_ylabel("width at the injection point [m]")
    for ax in axes:
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "front.png"), dpi=120)
    plt.close(fig)

field_maps("field_final.csv", [("width", "width [mm]", 1e3), ("net_pressure", "net pressure [MPa]", 1e-6)],
           "maps_final.png", "final state")

if front is not None and "half_length" in front:  # --case pkn
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
    axes[0].loglog(front["t"], front["half_length"], "o-", label="simulated")
    axes[0].loglog(front["t"], front["length_pkn"], "k--", label="PKN (Nordgren)")
    axes[1].loglog(front["t"], front["w0"], "o-", label="simulated")
    axes[1].loglog(front["t"], front["w0_pkn"], "k--", label="PKN (Nordgren)")
    axes[0].set_ylabel("half-length [m]")
    axes[1].set_ylabel("width at the well [m]")
    for ax in axes:
        ax.set_xlabel("t [s]")
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "pkn.png"), dpi=120)
    plt.close(fig)

if front is not None and "radius_mt" in front:  # --case radial-mt
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.8))
    axes[0].loglog(front["t"], front["radius"], "o-", label="simulated")
    axes[0].loglog(front["t"], front["radius_mt"], "k--", label="M~ (Carter)")
    axes[0].loglog(front["t"], front["radius_m"], "k:", label="M vertex")
    axes[1].semilogx(front["t"], front["efficiency"], "o-")
    axes[0].set_ylabel("mean front radius [m]")
    axes[1].set_ylabel("fluid efficiency [-]")
    axes[0].legend(fontsize=8)
    for ax in axes:
        ax.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "radial_mt.png"), dpi=120)
    plt.close(fig)

pmap = read("proppant_map.csv")
if pmap is not None:  # --case table-5-1 (Figures 5.3-5.6)
    xs = sorted(set(pmap["x"]))
    zs = sorted(set(pmap["z"]))
    fig, axes = plt.subplots(2, 1, figsize=(10, 6))
    for ax, (key, label, scale) in zip(axes, [("concentration", "proppant concentration [-]", 1.0),
                                             ("pack_width", "propped width m/c_max [mm]", 1e3)]):
        grid = [[float("nan")] * len(xs) for _ in zs]
        for x, z, w, v in zip(pmap["x"], pmap["z"], pmap["width"], pmap[key]):
            if w > 0:
                grid[zs.index(z)][xs.index(x)] = v * scale
        im = ax.imshow(grid, origin="lower", extent=[xs[0], xs[-1], zs[0], zs[-1]], aspect="auto", cmap="viridis")
        fig.colorbar(im, ax=ax, label=label)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("z [m]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "proppant_map.png"), dpi=120)
    plt.close(fig)
    pw = read("propped_width.csv")
    if pw is not None:
        # A threshold-free summary beside summary.csv's propped length: the distance from the well
        # of the proppant's centroid, sum |x| w_avg / sum w_avg (w_avg the pay-height average).
        tot = sum(pw["propped_width_height_avg"])
        with open(os.path.join(out, "propped_stats.csv"), "w") as f:
            f.write("proppant_centroid_distance\n%.6g\n" % (
                sum(abs(x) * v for x, v in zip(pw["x"], pw["propped_width_height_avg"])) / tot if tot > 0 else 0.0))
        fig, ax = plt.subplots(figsize=(6, 3.5))
        ax.plot(pw["x"], [v * 1e3 for v in pw["propped_width_height_avg"]])
        ax.set_xlabel("x [m]")
        ax.set_ylabel("height-averaged propped width [mm]")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "propped_width.png"), dpi=120)
        plt.close(fig)
