#!/usr/bin/env python3
"""Radial viscosity-dominated hydraulic fracture: proppant's example 10 against PyFrac 1.1.1, side by side.

Both codes run PyFrac's radial M benchmark (41 x 41 cells on +-0.3 m, nu 0.4, E 3.3e10 Pa,
Q0 1e-3 m^3/s, mu 1.1e-3 Pa s, K_Ic 0.5 Pa m^0.5, no leak-off, explicit front, M tip asymptote,
remeshing, to 1e5 s, outputs at t = 2, 200, 5000, 30000, 1e5 s) on one thread each
(OMP/OPENBLAS/MKL threads = 1), one after the other on this machine. For each code the script
measures the CPU time (user + sys, from getrusage of the child process: start-up, set-up and
output included) and the wall time, and the relative error of the mean front radius against the
analytical M-vertex solution (Savitski & Detournay, Int. J. Solids Struct. 39 (2002) 6311-6337):

    R(t) = gamma_m (E' Q0^3 t^4 / mu')^(1/9),  E' = E/(1 - nu^2),  mu' = 12 mu,  gamma_m = 0.6976

(gamma_m: the numerical zero-toughness constant as quoted in Detournay, Annu. Rev. Fluid Mech. 48
(2016) 311; 0.6955 is the value of the first-order closed form of Savitski & Detournay 2002; the
0.3 % between them is well inside the 5 % tolerance.) The radius error of a run is the largest
relative error over the five output times. PyFrac's radius is the mean distance of the front's
cell-edge intersections from the source-cell centre (the measure of its own benchmark test);
ours is the `radius` column of front.csv (columns t,radius,w0,p_net).

PyFrac's source is exported from the git mirror (tag v1.1.1) into a scratch folder outside this
repository (never commit it) and run on Debian's python3-numpy/scipy/matplotlib (+ python3-dill,
which PyFrac imports) with the NumPy aliases it still uses restored (numpy_alias_shim.py).

Usage:
    radial_m_vs_pyfrac.py [--ours build/examples/10_planar_fracture/example_10_planar_fracture]
                          [--work DIR] [--mirror DIR] [--tag v1.1.1] [--repeat-ours 3]
                          [--pyfrac-only] [--pyfrac-json FILE]
Last line:  speedup=X radius_error_ours=Y radius_error_pyfrac=Z   (speedup = PyFrac CPU / ours CPU)
With --pyfrac-only (until example 10 exists) the last line is
            pyfrac_cpu_s=X radius_error_pyfrac=Z
Without --pyfrac-only the script stops at once, with status 2, when our binary is missing.
"""
import argparse
import csv
import json
import math
import os
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
DEFAULT_OURS = os.path.join(ROOT, "build", "examples", "10_planar_fracture", "example_10_planar_fracture")
DEFAULT_MIRROR = "/work/.mirror/GeoEnergyLab-EPFL+PyFrac/repo"
OUTPUT_TIMES = [2.0, 200.0, 5000.0, 30000.0, 100000.0]

# The benchmark's material and injection (benchmarks/simulparam_and_tolerances.py, radial_M).
NU, YOUNGS, Q0, MU = 0.4, 3.3e10, 1e-3, 1.1e-3
GAMMA_M = 0.6976


def m_vertex_radius(t):
    """Savitski & Detournay (2002) zero-toughness radial fracture radius [m] at time t [s]."""
    e_prime = YOUNGS / (1.0 - NU * NU)
    mu_prime = 12.0 * MU
    return GAMMA_M * (e_prime * Q0 ** 3 * t ** 4 / mu_prime) ** (1.0 / 9.0)


def single_thread_env():
    env = dict(os.environ)
    for k in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
        env[k] = "1"
    env["MPLBACKEND"] = "Agg"
    return env


def run_timed(cmd, log_path, cwd=None):
    """Run cmd; return (status, wall s, CPU s of the child = user + sys)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    with open(log_path, "w") as log:
        status = subprocess.call(cmd, stdout=log, stderr=subprocess.STDOUT, env=single_thread_env(), cwd=cwd)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return status, wall, cpu


def at_output_times(rows, label):
    """rows: list of (t, r). Value at each output time: exact row (1e-6 relative) or log-log interpolation."""
    rows = sorted((t, r) for t, r in rows if t > 0 and r > 0)
    out = []
    for t_out in OUTPUT_TIMES:
        exact = [r for t, r in rows if abs(t - t_out) <= 1e-6 * t_out]
        if exact:
            out.append((t_out, exact[-1], "exact"))
            continue
        lo = [(t, r) for t, r in rows if t < t_out]
        hi = [(t, r) for t, r in rows if t > t_out]
        if not lo or not hi:
            raise SystemExit("%s: no front row brackets t = %g s (rows span %g ... %g s)"
                             % (label, t_out, rows[0][0] if rows else float("nan"),
                                rows[-1][0] if rows else float("nan")))
        (t1, r1), (t2, r2) = lo[-1], hi[0]
        w = (math.log(t_out) - math.log(t1)) / (math.log(t2) - math.log(t1))
        out.append((t_out, math.exp(math.log(r1) + w * (math.log(r2) - math.log(r1))), "interpolated"))
    return out


def radius_error(values):
    return max(abs(r - m_vertex_radius(t)) / m_vertex_radius(t) for t, r, _ in values)


def export_pyfrac(mirror, tag, dest):
    if not os.path.isdir(mirror):
        raise SystemExit("PyFrac mirror %s not found (a git directory of GeoEnergyLab-EPFL/PyFrac)" % mirror)
    os.makedirs(dest, exist_ok=True)
    archive = subprocess.Popen(["git", "--git-dir=" + mirror, "archive", "--format=tar", tag, "src"],
                               stdout=subprocess.PIPE)
    subprocess.check_call(["tar", "-x", "-C", dest], stdin=archive.stdout)
    if archive.wait() != 0:
        raise SystemExit("git archive of %s at %s failed" % (mirror, tag))
    commit = subprocess.check_output(["git", "--git-dir=" + mirror, "rev-list", "-n", "1", tag]).decode().strip()
    return os.path.join(dest, "src"), commit


def run_pyfrac(args, work):
    for mod in ("numpy", "scipy", "matplotlib", "dill"):
        if subprocess.call([sys.executable, "-c", "import " + mod], stderr=subprocess.DEVNULL) != 0:
            raise SystemExit("Python module %s missing: apt-get install python3-%s" % (mod, mod))
    src, commit = export_pyfrac(args.mirror, args.tag, os.path.join(work, "pyfrac-" + args.tag))
    out = os.path.join(work, "pyfrac-run")
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    cmd = [sys.executable, os.path.join(HERE, "pyfrac_radial_m.py"), "--pyfrac-src", src, "--out", out]
    print("PyFrac %s (%s): running the radial M benchmark, one thread ..." % (args.tag, commit[:10]), flush=True)
    status, wall, cpu = run_timed(cmd, os.path.join(work, "pyfrac.log"), cwd=out)
    if status != 0:
        raise SystemExit("PyFrac failed with status %d; see %s" % (status, os.path.join(work, "pyfrac.log")))
    with open(os.path.join(out, "pyfrac_result.json")) as fh:
        res = json.load(fh)
    res.update({"process_wall_s": wall, "process_cpu_s": cpu, "tag": args.tag, "commit": commit})
    with open(os.path.join(work, "pyfrac_measured.json"), "w") as fh:
        json.dump(res, fh, indent=1)
    return res


def run_ours(args, work):
    rows_by_run, cpus, walls = None, [], []
    for k in range(args.repeat_ours):
        out = os.path.join(work, "ours-run")
        shutil.rmtree(out, ignore_errors=True)
        status, wall, cpu = run_timed([args.ours, "--case", "radial-m", "--out", out],
                                      os.path.join(work, "ours.log"))
        if status != 0:
            raise SystemExit("our example failed with status %d; see %s" % (status, os.path.join(work, "ours.log")))
        cpus.append(cpu)
        walls.append(wall)
        with open(os.path.join(out, "front.csv")) as fh:
            rd = csv.DictReader(r for r in fh if not r.startswith("#"))
            missing = {"t", "radius", "w0", "p_net"} - set(rd.fieldnames or [])
            if missing:
                raise SystemExit("front.csv lacks columns %s (has %s)" % (sorted(missing), rd.fieldnames))
            rows_by_run = [(float(r["t"]), float(r["radius"])) for r in rd]
    return {"rows": rows_by_run, "cpu_s": statistics.median(cpus), "wall_s": statistics.median(walls),
            "cpu_all": cpus}


def write_figure(work, pyfrac_rows, ours_rows):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    ts = [10 ** (k / 20.0) for k in range(-60, 101)]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.loglog(ts, [m_vertex_radius(t) for t in ts], "k-", label="M vertex (Savitski & Detournay 2002)")
    if pyfrac_rows:
        ax.loglog(*zip(*sorted(pyfrac_rows)), "o", ms=3, label="PyFrac 1.1.1")
    if ours_rows:
        ax.loglog(*zip(*sorted(r for r in ours_rows if r[0] > 0)), "s", ms=3, mfc="none", label="proppant example 10")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("mean front radius [m]")
    ax.legend()
    fig.tight_layout()
    path = os.path.join(work, "radial_m_radius.png")
    fig.savefig(path, dpi=120)
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ours", default=DEFAULT_OURS, help="example_10_planar_fracture binary")
    ap.add_argument("--work", default=None, help="scratch folder outside the repository (default: a new temp dir)")
    ap.add_argument("--mirror", default=DEFAULT_MIRROR, help="git directory of the PyFrac mirror")
    ap.add_argument("--tag", default="v1.1.1")
    ap.add_argument("--repeat-ours", type=int, default=3, help="runs of ours; the median CPU time is reported")
    ap.add_argument("--pyfrac-only", action="store_true", help="measure PyFrac alone (our binary not needed)")
    ap.add_argument("--pyfrac-json", default=None,
                    help="reuse a PyFrac measurement (pyfrac_measured.json of an earlier run) instead of running it")
    args = ap.parse_args()

    if not args.pyfrac_only and not (os.path.isfile(args.ours) and os.access(args.ours, os.X_OK)):
        print("error: our binary %s is missing. It is example 10 (examples/10_planar_fracture, the fracture "
              "branch): build it with `cmake --build build --target example_10_planar_fracture`, pass --ours PATH, "
              "or run with --pyfrac-only to measure PyFrac alone." % args.ours, file=sys.stderr)
        return 2
    work = os.path.abspath(args.work or tempfile.mkdtemp(prefix="pyfrac-vs-proppant-"))
    if os.path.commonpath([work, ROOT]) == ROOT:
        print("error: --work %s is inside the repository; PyFrac's code must stay outside it" % work, file=sys.stderr)
        return 2
    os.makedirs(work, exist_ok=True)
    print("work folder:", work, flush=True)

    if args.pyfrac_json:
        with open(args.pyfrac_json) as fh:
            pf = json.load(fh)
        print("PyFrac: measurement reused from", args.pyfrac_json)
    else:
        pf = run_pyfrac(args, work)
    pf_rows = [(s["t"], s["r_mean"]) for s in pf["snapshots"]]
    pf_vals = at_output_times(pf_rows, "PyFrac")
    err_pf = radius_error(pf_vals)
    err_pf_all = max(abs(r - m_vertex_radius(t)) / m_vertex_radius(t) for t, r in pf_rows if t > 0)
    print("PyFrac %s: %d steps (%d failed), %d remeshings; Controller.run %.1f s CPU (%.1f s wall); "
          "whole process %.1f s CPU (%.1f s wall)"
          % (pf.get("tag", "?"), pf["successful_steps"], pf["failed_steps"], pf["remeshings"], pf["run_cpu_s"],
             pf["run_wall_s"], pf["process_cpu_s"], pf["process_wall_s"]))
    print("%10s %12s %12s %9s" % ("t [s]", "R_exact [m]", "R_pyfrac", "error"))
    for t, r, how in pf_vals:
        print("%10g %12.6g %12.6g %9.4f %s" % (t, m_vertex_radius(t), r, (r - m_vertex_radius(t)) / m_vertex_radius(t),
                                              "" if how == "exact" else how))
    print("PyFrac radius error: %.4f at the output times, %.4f over all %d saved snapshots"
          % (err_pf, err_pf_all, len(pf_rows)))

    ours = None
    if not args.pyfrac_only:
        ours = run_ours(args, work)
        ours_vals = at_output_times(ours["rows"], "ours")
        err_ours = radius_error(ours_vals)
        print("ours: %.3f s CPU median of %d (%s), %.3f s wall"
              % (ours["cpu_s"], len(ours["cpu_all"]), ", ".join("%.3f" % c for c in ours["cpu_all"]), ours["wall_s"]))
        for t, r, how in ours_vals:
            print("%10g %12.6g %12.6g %9.4f %s" % (t, m_vertex_radius(t), r,
                                                  (r - m_vertex_radius(t)) / m_vertex_radius(t),
                                                  "" if how == "exact" else how))
    fig = write_figure(work, pf_rows, ours["rows"] if ours else None)
    if fig:
        print("figure:", fig)
    load = os.getloadavg()
    print("load average (1/5/15 min): %.2f %.2f %.2f" % load)
    if ours is None:
        print("pyfrac_cpu_s=%.1f radius_error_pyfrac=%.4f" % (pf["process_cpu_s"], err_pf))
    else:
        print("speedup=%.1f radius_error_ours=%.4f radius_error_pyfrac=%.4f"
              % (pf["process_cpu_s"] / ours["cpu_s"], err_ours, err_pf))
    return 0


if __name__ == "__main__":
    sys.exit(main())
