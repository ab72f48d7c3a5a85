#!/usr/bin/env python3
"""Branched slot without particles: proppant's examples/09_branched_slot against OpenFOAM v1912 pimpleFoam.

The flow of the Table 6.1 case (dissertation 6.2.1: W1 = 10 d, W2 = 5 d, theta = 60 deg, H = 2 d
periodic, d = 0.4 mm, mu 1e-3, rho 1000, beta = 0.2) with no particles: ours runs
    example_09_branched_slot --beta B --c 0 --re-s Re_s / (1 - c) ...
(c = 0 inserts nothing; Re_s / (1 - c) keeps Table 6.1's inlet mean velocity <u_f,x> =
Re_s mu / (2 W1 rho (1 - c)) = 0.147 m/s). Both codes get the same box (ours: 68 x 58 x 8 cells of
h = d / 4; the branch leaves the upper slot wall at theta and ends on the box top y = 58 h),
the same boundary conditions (the laminar profile (3.1) at the inlet, (1 - beta) of it at outlet 1
on the face centres, p = 0 at the branch end, no slip on the walls, periodic z), the same start
(the inlet profile in the main slot, rest in the branch) and the same end time.

OpenFOAM as its users set up such a case: blockMesh from four hex blocks (three along the main
slot, one sheared block for the 60 deg branch: body-fitted branch walls, where ours has the
staircase of the solid mask), 24+23+21 cells along x, 40 across W1, 18 up the branch, 8 in z
(cyclic); pimpleFoam in PISO mode (nOuterCorrectors 1, nCorrectors 2, nNonOrthogonalCorrectors 1
for the sheared block), laminar, ddt backward, div(phi,U) Gauss linearUpwind grad(U), laplacian
Gauss linear corrected, adjustable time step at maxCo 0.5 (ours: Courant 0.5), p by GAMG
(GaussSeidel smoother, tolerance 1e-6, relTol 0.05; pFinal relTol 0), U smoothSolver
symGaussSeidel 1e-6. The inlet and outlet-1 face values and the start field are written from the
mesh's face and cell centres (postProcess -func writeCellCentres).

Compared: the flow split (branch outflow / inflow, from the face fluxes at t_end), u_x across the
main slot 1 d before the branch (x = 5 d, z-averaged; OpenFOAM: the mean of the two cell columns
either side of the face), and CPU time (user + sys of the whole processes: ours one process;
OpenFOAM blockMesh + postProcess + pimpleFoam). Last line:
    speedup=X split_ours=Y split_openfoam=Z
(speedup = OpenFOAM CPU / ours CPU).

Usage: branched_slot_vs_openfoam.py --example <path to example_09_branched_slot> [--t-end 0.5]
                                    [--beta 0.2] [--cells-per-diameter 4] [--work DIR]
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile


D = 4e-4
RHO = 1000.0
MU = 1e-3
C = 0.15
RE_S = 1000.0


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from peer_timing import run_timed  # noqa: E402  (bench/peers/peer_timing.py)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_io import write_case_files, write_foam_file  # noqa: E402  (foam_io.py)

class Geometry:
    """The branched slot of geometry/branched_slot.hpp with Table 6.1's defaults."""

    def __init__(self, beta, cells_per_d):
        self.beta = beta
        self.h = D / cells_per_d
        self.w1 = 10 * D
        self.w2 = 5 * D
        self.th = math.radians(60.0)
        self.hz = 2 * D
        self.x0 = 6 * D
        self.x1 = self.x0 + self.w2 / math.sin(self.th)
        lean = 5 * D * math.cos(self.th)
        lx = self.x1 + max(5 * D, lean + D)
        ly = self.w1 + 5 * D * math.sin(self.th)
        self.nx = math.ceil(lx / self.h - 1e-9)
        self.ny = math.ceil(ly / self.h - 1e-9)
        self.nz = round(2 * cells_per_d)
        self.lx = self.nx * self.h
        self.ly = self.ny * self.h
        self.u_mean = RE_S * MU / (2 * self.w1 * RHO * (1 - C))  # (6.9), Newtonian

    def inlet(self, y, fraction=1.0):
        if y < 0 or y > self.w1:
            return 0.0
        return fraction * 1.5 * self.u_mean * (1 - ((2 * y - self.w1) / self.w1) ** 2)


def write_case(case, g, t_end):
    for sub in ("system", "constant", "0"):
        os.makedirs(os.path.join(case, sub))
    n_main = round(g.w1 / g.h)
    n_up = round(g.x0 / g.h)
    n_open = round((g.x1 - g.x0) / g.h)
    n_down = round((g.lx - g.x1) / g.h)
    n_branch = round((g.ly - g.w1) / g.h)
    shift = (g.ly - g.w1) / math.tan(g.th)
    pts2 = [(0, 0), (g.x0, 0), (g.x1, 0), (g.lx, 0), (0, g.w1), (g.x0, g.w1), (g.x1, g.w1), (g.lx, g.w1),
            (g.x0 + shift, g.ly), (g.x1 + shift, g.ly)]
    verts = " ".join(f"({x!r} {y!r} 0)" for x, y in pts2) + " " + " ".join(
        f"({x!r} {y!r} {g.hz!r})" for x, y in pts2)

    def hexb(a, b, c, d):
        return f"{a} {b} {c} {d} {a + 10} {b + 10} {c + 10} {d + 10}"

    def quad(a, b):
        return f"({a} {b} {b + 10} {a + 10})"

    files = {
        "system/blockMeshDict": ("dictionary", "blockMeshDict", f"""
scale 1;
vertices ( {verts} );
blocks
(
    hex ({hexb(0, 1, 5, 4)}) ({n_up} {n_main} {g.nz}) simpleGrading (1 1 1)
    hex ({hexb(1, 2, 6, 5)}) ({n_open} {n_main} {g.nz}) simpleGrading (1 1 1)
    hex ({hexb(2, 3, 7, 6)}) ({n_down} {n_main} {g.nz}) simpleGrading (1 1 1)
    hex ({hexb(5, 6, 9, 8)}) ({n_open} {n_branch} {g.nz}) simpleGrading (1 1 1)
);
edges ();
boundary
(
    inlet {{ type patch; faces ({quad(4, 0)}); }}
    outlet1 {{ type patch; faces ({quad(3, 7)}); }}
    outlet2 {{ type patch; faces ({quad(9, 8)}); }}
    walls {{ type wall; faces ({quad(0, 1)} {quad(1, 2)} {quad(2, 3)} {quad(5, 4)} {quad(7, 6)}
                               {quad(8, 5)} {quad(6, 9)}); }}
    front {{ type cyclic; neighbourPatch back; faces ((0 4 5 1) (1 5 6 2) (2 6 7 3) (5 8 9 6)); }}
    back {{ type cyclic; neighbourPatch front; faces ((10 11 15 14) (11 12 16 15) (12 13 17 16) (15 16 19 18)); }}
);
mergePatchPairs ();
"""),
        "system/controlDict": ("dictionary", "controlDict", f"""
application pimpleFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime {t_end};
deltaT 1e-5; adjustTimeStep yes; maxCo 0.5; maxDeltaT 1e-3;
writeControl adjustableRunTime; writeInterval {t_end};
purgeWrite 0; writeFormat ascii; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 8; runTimeModifiable false;
"""),
        "system/fvSchemes": ("dictionary", "fvSchemes", """
ddtSchemes { default backward; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linearUpwind grad(U); div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
"""),
        "system/fvSolution": ("dictionary", "fvSolution", """
solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-06; relTol 0.05; }
    pFinal { $p; relTol 0; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-06; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 1; }
"""),
        "constant/transportProperties": ("dictionary", "transportProperties", f"""
transportModel Newtonian;
nu [0 2 -1 0 0 0 0] {MU / RHO!r};
"""),
        "constant/turbulenceProperties": ("dictionary", "turbulenceProperties", """
simulationType laminar;
"""),
    }
    write_case_files(case, files)


def foam_list(text, key_pos, parse):
    """The list following 'N (' after key_pos in an OpenFOAM ascii file."""
    m = re.compile(r"\n\s*(\d+)\s*\n\s*\(").search(text, key_pos)
    n = int(m.group(1))
    body = text[m.end():]
    if parse == "vector":
        vals = re.findall(r"\(([^()]*)\)", body)[:n]
        return [tuple(float(t) for t in v.split()) for v in vals]
    if parse == "face":
        vals = re.findall(r"\d+\(([^()]*)\)", body)[:n]
        return [tuple(int(t) for t in v.split()) for v in vals]
    toks = body.split(")")[0].split()
    return [float(t) for t in toks[:n]]


def read_mesh(case):
    pm = os.path.join(case, "constant", "polyMesh")
    with open(os.path.join(pm, "points")) as f:
        points = foam_list(f.read(), 0, "vector")
    with open(os.path.join(pm, "faces")) as f:
        faces = foam_list(f.read(), 0, "face")
    with open(os.path.join(pm, "boundary")) as f:
        text = f.read()
    patches = {}
    for m in re.finditer(r"(\w+)\s*\{([^}]*)\}", text):
        nf = re.search(r"nFaces\s+(\d+);", m.group(2))
        sf = re.search(r"startFace\s+(\d+);", m.group(2))
        if nf and sf:
            patches[m.group(1)] = (int(sf.group(1)), int(nf.group(1)))
    return points, faces, patches


def face_centre(points, face):
    n = len(face)
    return tuple(sum(points[i][a] for i in face) / n for a in range(3))


def nonuniform_vectors(vals):
    return "nonuniform List<vector> %d (%s)" % (len(vals), " ".join(f"({u!r} 0 0)" for u in vals))


def write_fields(case, g):
    points, faces, patches = read_mesh(case)
    s_in, n_in = patches["inlet"]
    s_o1, n_o1 = patches["outlet1"]
    u_in = [g.inlet(face_centre(points, faces[f])[1]) for f in range(s_in, s_in + n_in)]
    u_o1 = [g.inlet(face_centre(points, faces[f])[1], 1 - g.beta) for f in range(s_o1, s_o1 + n_o1)]
    with open(os.path.join(case, "0", "C")) as f:
        centres = foam_list(f.read(), 0, "vector")
    u0 = [g.inlet(c[1]) if c[1] < g.w1 else 0.0 for c in centres]
    u_text = f"""
dimensions [0 1 -1 0 0 0 0];
internalField {nonuniform_vectors(u0)};
boundaryField
{{
    inlet {{ type fixedValue; value {nonuniform_vectors(u_in)}; }}
    outlet1 {{ type fixedValue; value {nonuniform_vectors(u_o1)}; }}
    outlet2 {{ type zeroGradient; }}
    walls {{ type noSlip; }}
    front {{ type cyclic; }}
    back {{ type cyclic; }}
}}
"""
    p_text = """
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet { type zeroGradient; }
    outlet1 { type zeroGradient; }
    outlet2 { type fixedValue; value uniform 0; }
    walls { type zeroGradient; }
    front { type cyclic; }
    back { type cyclic; }
}
"""
    write_foam_file(os.path.join(case, "0", "U"), "volVectorField", "U", u_text)
    write_foam_file(os.path.join(case, "0", "p"), "volScalarField", "p", p_text)
    return centres


def patch_flux(text, patch):
    """Sum of phi over a patch's faces (boundaryField entry)."""
    bf = text.index("boundaryField")
    pos = re.compile(r"\b%s\b\s*\{" % patch).search(text, bf).end()
    block = text[pos:text.index("}", pos)]
    m = re.search(r"value\s+uniform\s+([-0-9.eE+]+)", block)
    if m:
        raise RuntimeError(f"phi on {patch} is uniform: unexpected")
    return sum(foam_list(text, pos, "scalar"))


def openfoam_results(case, g, centres, t_end):
    tdirs = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d) and float(d) > 0]
    tdir = max(tdirs, key=float)
    with open(os.path.join(case, tdir, "phi")) as f:
        phi = f.read()
    q_in = -patch_flux(phi, "inlet")
    q_b = patch_flux(phi, "outlet2")
    with open(os.path.join(case, tdir, "U")) as f:
        u = foam_list(f.read(), 0, "vector")
    x_p = g.x0 - D
    prof = {}
    for c, v in zip(centres, u):
        if abs(c[0] - x_p) < g.h and c[1] < g.w1:
            key = round(c[1] / g.h - 0.5)
            prof.setdefault(key, []).append(v[0])
    ys = sorted(prof)
    return q_b / q_in, [((j + 0.5) * g.h, sum(prof[j]) / len(prof[j])) for j in ys], float(tdir)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--example", required=True, help="path to the example_09_branched_slot executable")
    ap.add_argument("--t-end", type=float, default=0.5)
    ap.add_argument("--beta", type=float, default=0.2)
    ap.add_argument("--cells-per-diameter", type=int, default=4)
    ap.add_argument("--work", default=None, help="folder for the cases (default: a temporary one)")
    args = ap.parse_args()
    for tool in ("blockMesh", "pimpleFoam", "postProcess"):
        if shutil.which(tool) is None:
            sys.exit(f"{tool} not found (Debian package openfoam)")
    g = Geometry(args.beta, args.cells_per_diameter)
    work = args.work or tempfile.mkdtemp(prefix="branched_peer_")
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    print(f"# branched slot without particles, beta {args.beta}, {args.cells_per_diameter} cells/d "
          f"({g.nx} x {g.ny} x {g.nz} box), <u_f,x> {g.u_mean:.6g} m/s, t_end {args.t_end} s; work {work}")
    print(f"# load average before: {os.getloadavg()[0]:.2f}")
    # ours
    out = os.path.join(work, "ours")
    os.makedirs(out, exist_ok=True)
    w_ours, c_ours = run_timed([args.example, "--beta", repr(args.beta), "--c", "0", "--re-s",
                                repr(RE_S / (1 - C)), "--t-end", repr(args.t_end), "--cells-per-diameter",
                                str(args.cells_per_diameter), "--no-plot", "--out", out],
                               stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "run_summary.csv")) as f:
        summary = next(csv.DictReader(f))
    split_ours = float(summary["split"])
    with open(os.path.join(out, "profile_before_branch.csv")) as f:
        prof_ours = [(float(r["y"]), float(r["u"])) for r in csv.DictReader(f)]
    # OpenFOAM
    case = os.path.join(work, "openfoam")
    if os.path.exists(case):
        shutil.rmtree(case)
    write_case(case, g, args.t_end)
    w_of = c_of = 0.0
    logs = os.path.join(case, "log.")
    for tool, extra in (("blockMesh", []), ("postProcess", ["-func", "writeCellCentres", "-time", "0"])):
        with open(logs + tool, "w") as log:
            w, c = run_timed([tool, "-case", case] + extra, stdout=log, stderr=subprocess.STDOUT, env=env)
        w_of += w
        c_of += c
    centres = write_fields(case, g)
    with open(logs + "pimpleFoam", "w") as log:
        w, c = run_timed(["pimpleFoam", "-case", case], stdout=log, stderr=subprocess.STDOUT, env=env)
    w_of += w
    c_of += c
    with open(logs + "pimpleFoam") as f:
        n_steps_of = sum(1 for line in f if line.startswith("Time = "))
    split_of, prof_of, t_of = openfoam_results(case, g, centres, args.t_end)
    umax = max(u for _, u in prof_ours)
    of_at = dict((round(y / g.h - 0.5), u) for y, u in prof_of)
    diffs = [abs(u - of_at[round(y / g.h - 0.5)]) for y, u in prof_ours if round(y / g.h - 0.5) in of_at]
    exact = [abs(u - g.inlet(y)) for y, u in prof_ours]
    exact_of = [abs(u - g.inlet(y)) for y, u in prof_of]
    print("code,wall_s,cpu_s,steps,split,split_minus_beta,profile_max_dev_from_poiseuille_rel")
    print(f"ours,{w_ours:.2f},{c_ours:.2f},{summary['steps']},{split_ours:.6f},{split_ours - args.beta:+.2e},"
          f"{max(exact) / umax:.4f}")
    print(f"openfoam,{w_of:.2f},{c_of:.2f},{n_steps_of},{split_of:.6f},{split_of - args.beta:+.2e},"
          f"{max(exact_of) / umax:.4f}")
    print(f"# profile at x = {g.x0 - D:.4g} m (1 d before the branch): max |u_ours - u_openfoam| / u_max = "
          f"{max(diffs) / umax:.4f} over {len(diffs)} points; OpenFOAM end time {t_of}")
    print("# y_m,u_ours,u_openfoam,u_poiseuille")
    for y, u in prof_ours:
        j = round(y / g.h - 0.5)
        print(f"# {y:.6g},{u:.6g},{of_at.get(j, float('nan')):.6g},{g.inlet(y):.6g}")
    print(f"# load average after: {os.getloadavg()[0]:.2f}")
    print(f"speedup={c_of / c_ours:.2f} split_ours={split_ours:.5f} split_openfoam={split_of:.5f}")


if __name__ == "__main__":
    main()
