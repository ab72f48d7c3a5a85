#!/usr/bin/env python3
"""Lid-driven cavity, Re = 100: proppant's examples/04_cavity against OpenFOAM v1912 icoFoam.

Runs both codes on the same unit cavity (lid speed 1, nu = 1/Re, N x N cells, one cell in z),
to the same end time with the same fixed time step dt = courant / N (lid Courant number), from one invocation; prints each one's wall
time, its maximum absolute error against Ghia, Ghia & Shin (1982) Tables I and II (u on the
vertical and v on the horizontal centreline), and the time ratio. For Re = 100 it also gives
both codes' maximum error against the grid-converged centrelines of Marchi, Suero & Araki
(2009) (tests/cfd/data; Ghia's Re = 100 v line is up to 0.009 off them, so the Ghia error of a
well-resolved run is mostly Ghia's), on the line before the last:
    converged_reference=marchi2009 error_ours=Y error_openfoam=Z
The last line reads
    speedup=X error_ours=Y error_openfoam=Z
for the largest N (errors against Ghia: max over both centrelines; the rows give u and v too).

Pressure solver of icoFoam (--pressure-solver, one or more): GAMG (default; what an OpenFOAM user
picks on a 128^2 mesh: GaussSeidel smoother, faceAreaPair agglomeration, the tutorials'
tolerances p 1e-6 relTol 0.05, pFinal relTol 0, U smoothSolver symGaussSeidel 1e-5) or PCG (DIC
preconditioner, same tolerances; the cavity tutorial's choice). With several solvers, one row per
(N, solver); the last lines refer to the first solver named.

Usage: cavity_vs_openfoam.py --example <path to example_04_cavity> [--n 64 128] [--t-end 10]
                             [--courant 0.5] [--pressure-solver GAMG PCG] [--work DIR]
Both codes are timed around the whole process (start-up, mesh and I/O included): wall time and
CPU time (user + sys of the child processes). The speedup is the CPU-time ratio (the machine is
shared; CPU time is the less noisy of the two for single-threaded runs); the wall ratio is in the row.
"""
import argparse
import csv
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", "..", ".."))
DATA = os.path.join(ROOT, "tests", "cfd", "data")



def read_ghia(name, col):
    xs, vs = [], []
    with open(os.path.join(DATA, name)) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    head = rows[0]
    j = head.index(col)
    for r in rows[1:]:
        xs.append(float(r[0]))
        vs.append(float(r[j]))
    return xs, vs


def interp(xs, vs, x):
    """Linear interpolation in sorted xs (extended by the end values)."""
    if x <= xs[0]:
        return vs[0]
    if x >= xs[-1]:
        return vs[-1]
    lo, hi = 0, len(xs) - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if xs[mid] <= x:
            lo = mid
        else:
            hi = mid
    w = (x - xs[lo]) / (xs[hi] - xs[lo])
    return vs[lo] + w * (vs[hi] - vs[lo])


def ghia_error(u_line, v_line, re):
    """(max |u - Ghia| on x = 0.5, max |v - Ghia| on y = 0.5); lines are (positions, values)."""
    eu = ev = 0.0
    gy, gu = read_ghia("ghia1982_cavity_u_vertical_centerline.csv", "u_re%d" % re)
    for y, u in zip(gy, gu):
        eu = max(eu, abs(interp(*u_line, y) - u))
    gx, gv = read_ghia("ghia1982_cavity_v_horizontal_centerline.csv", "v_re%d" % re)
    for x, v in zip(gx, gv):
        ev = max(ev, abs(interp(*v_line, x) - v))
    return eu, ev


def marchi_error(u_line, v_line):
    """Max |ours - Marchi et al. (2009)| over both centrelines (Re = 100 only)."""
    with open(os.path.join(DATA, "marchi2009_cavity_re100_centerlines.csv")) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    e = 0.0
    for r in rows[1:]:
        s, u, v = (float(t) for t in r)
        e = max(e, abs(interp(*u_line, s) - u), abs(interp(*v_line, s) - v))
    return e


PRESSURE_SOLVERS = {
    "GAMG": "solver GAMG; smoother GaussSeidel; tolerance 1e-06; relTol 0.05;",
    "PCG": "solver PCG; preconditioner DIC; tolerance 1e-06; relTol 0.05;",
}


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from peer_timing import run_timed  # noqa: E402  (bench/peers/peer_timing.py)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_io import read_internal_field, write_case_files  # noqa: E402  (foam_io.py)

def write_case(case, n, re, t_end, courant, pressure_solver="GAMG"):
    os.makedirs(os.path.join(case, "system"))
    os.makedirs(os.path.join(case, "constant"))
    os.makedirs(os.path.join(case, "0"))
    dz = 1.0 / n
    dt = courant / n
    files = {
        "system/blockMeshDict": ("dictionary", "blockMeshDict", f"""
convertToMeters 1;
vertices ( (0 0 0) (1 0 0) (1 1 0) (0 1 0) (0 0 {dz}) (1 0 {dz}) (1 1 {dz}) (0 1 {dz}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({n} {n} 1) simpleGrading (1 1 1) );
edges ();
boundary
(
    movingWall {{ type wall; faces ((3 7 6 2)); }}
    fixedWalls {{ type wall; faces ((0 4 7 3) (2 6 5 1) (1 5 4 0)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
mergePatchPairs ();
"""),
        "system/controlDict": ("dictionary", "controlDict", f"""
application icoFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime {t_end};
deltaT {dt}; writeControl runTime; writeInterval {t_end};
purgeWrite 0; writeFormat ascii; writePrecision 10; writeCompression off;
timeFormat general; timePrecision 6; runTimeModifiable false;
"""),
        "system/fvSchemes": ("dictionary", "fvSchemes", """
ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; grad(p) Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; }
laplacianSchemes { default Gauss linear orthogonal; }
interpolationSchemes { default linear; }
snGradSchemes { default orthogonal; }
"""),
        "system/fvSolution": ("dictionary", "fvSolution", """
solvers
{
    p { """ + PRESSURE_SOLVERS[pressure_solver] + """ }
    pFinal { $p; relTol 0; }
    U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0; }
}
PISO { nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
"""),
        "constant/transportProperties": ("dictionary", "transportProperties", f"""
nu [0 2 -1 0 0 0 0] {1.0 / re};
"""),
        "0/U": ("volVectorField", "U", """
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    movingWall { type fixedValue; value uniform (1 0 0); }
    fixedWalls { type noSlip; }
    frontAndBack { type empty; }
}
"""),
        "0/p": ("volScalarField", "p", """
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    movingWall { type zeroGradient; }
    fixedWalls { type zeroGradient; }
    frontAndBack { type empty; }
}
"""),
    }
    write_case_files(case, files)


def openfoam_lines(vals, n):
    h = 1.0 / n
    m = n // 2
    ys = [0.0] + [(j + 0.5) * h for j in range(n)] + [1.0]
    us = [0.0] + [0.5 * (vals[m - 1 + n * j][0] + vals[m + n * j][0]) for j in range(n)] + [1.0]
    xs = [0.0] + [(i + 0.5) * h for i in range(n)] + [1.0]
    vs = [0.0] + [0.5 * (vals[i + n * (m - 1)][1] + vals[i + n * m][1]) for i in range(n)] + [0.0]
    return (ys, us), (xs, vs)


def read_line(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    xs = [float(r[0]) for r in rows[1:]]
    vs = [float(r[1]) for r in rows[1:]]
    return xs, vs


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--example", required=True, help="path to the example_04_cavity executable")
    ap.add_argument("--n", type=int, nargs="+", default=[64, 128])
    ap.add_argument("--re", type=int, default=100)
    ap.add_argument("--t-end", type=float, default=10.0)
    ap.add_argument("--courant", type=float, default=0.5)
    ap.add_argument("--pressure-solver", nargs="+", choices=sorted(PRESSURE_SOLVERS), default=["GAMG"],
                    help="icoFoam pressure solver(s); the last lines refer to the first one")
    ap.add_argument("--work", default=None, help="folder for the cases (default: a temporary one)")
    args = ap.parse_args()
    for tool in ("blockMesh", "icoFoam"):
        if shutil.which(tool) is None:
            sys.exit(f"{tool} not found (Debian package openfoam)")
    work = args.work or tempfile.mkdtemp(prefix="cavity_peer_")
    # Debian's OpenFOAM binaries find their etc/ files through WM_PROJECT_DIR.
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    last = None
    print(f"# lid-driven cavity Re={args.re}, t_end={args.t_end}, Courant={args.courant}; work folder {work}")
    print(f"# load average before: {os.getloadavg()[0]:.2f}")
    print("n,pressure_solver,ours_wall_s,ours_cpu_s,openfoam_wall_s,openfoam_cpu_s,speedup_cpu,speedup_wall,"
          "error_ours,error_openfoam,error_u_ours,error_v_ours,error_u_openfoam,error_v_openfoam"
          + (",error_marchi_ours,error_marchi_openfoam" if args.re == 100 else ""))
    for n in args.n:
        # ours
        out = os.path.join(work, f"ours_{n}")
        os.makedirs(out, exist_ok=True)
        w_ours, c_ours = run_timed([args.example, "--n", str(n), "--re", str(args.re), "--t-end",
                                    str(args.t_end), "--dt", repr(args.courant / n), "--no-plot", "--out", out],
                                   stdout=subprocess.DEVNULL)
        lu = read_line(os.path.join(out, "u_vertical_centerline.csv"))
        lv = read_line(os.path.join(out, "v_horizontal_centerline.csv"))
        lu = ([0.0] + lu[0] + [1.0], [0.0] + lu[1] + [1.0])
        lv = ([0.0] + lv[0] + [1.0], [0.0] + lv[1] + [0.0])
        eu_ours, ev_ours = ghia_error(lu, lv, args.re)
        e_ours = max(eu_ours, ev_ours)
        for solver_i, solver in enumerate(args.pressure_solver):
            case = os.path.join(work, f"openfoam_{solver}_{n}")
            if os.path.exists(case):
                shutil.rmtree(case)
            write_case(case, n, args.re, args.t_end, args.courant, solver)
            w_of = c_of = 0.0
            for tool in ("blockMesh", "icoFoam"):
                with open(os.path.join(case, f"log.{tool}"), "w") as log:
                    w, c = run_timed([tool, "-case", case], stdout=log, stderr=subprocess.STDOUT, env=env)
                w_of += w
                c_of += c
            tdir = "%g" % args.t_end
            vals = [u[:2] for u in read_internal_field(os.path.join(case, tdir, "U"), n * n)]  # x fastest, then y
            ou, ov = openfoam_lines(vals, n)
            eu_of, ev_of = ghia_error(ou, ov, args.re)
            e_of = max(eu_of, ev_of)
            speedup = c_of / c_ours
            row = (f"{n},{solver},{w_ours:.3f},{c_ours:.3f},{w_of:.3f},{c_of:.3f},{speedup:.2f},"
                   f"{w_of / w_ours:.2f},{e_ours:.5f},{e_of:.5f},"
                   f"{eu_ours:.5f},{ev_ours:.5f},{eu_of:.5f},{ev_of:.5f}")
            conv = None
            if args.re == 100:
                conv = (marchi_error(lu, lv), marchi_error(ou, ov))
                row += f",{conv[0]:.5f},{conv[1]:.5f}"
            print(row, flush=True)
            if solver_i == 0:
                last = (speedup, e_ours, e_of, conv)
    print(f"# load average after: {os.getloadavg()[0]:.2f}")
    if last[3] is not None:
        print(f"converged_reference=marchi2009 error_ours={last[3][0]:.5f} error_openfoam={last[3][1]:.5f}")
    print(f"speedup={last[0]:.2f} error_ours={last[1]:.5f} error_openfoam={last[2]:.5f}")


if __name__ == "__main__":
    main()
