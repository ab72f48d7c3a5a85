#!/usr/bin/env python3
"""3D periodic slot started from rest: proppant (peer_periodic_channel) against OpenFOAM v1912 pimpleFoam.

The problem: no-slip walls at y = 0 and y = H, x and z periodic, fluid at rest at t = 0, driven by
a constant mean pressure gradient G (density 1, so the body force per unit mass is G). Its exact
solution is the start-up of plane Poiseuille flow (a Fourier sine series; Batchelor 1967, 4.3;
every mode n odd decays as exp(-n^2 pi^2 nu t / H^2)):

    u(y, t) = G/(2 nu) y (H - y) - sum_{n odd} 4 G H^2/(nu pi^3 n^3) sin(n pi y / H) exp(-n^2 pi^2 nu t / H^2)

Both codes run the same grid (default 128 x 64 x 32 cells on 2 x 1 x 0.5, h = 1/64), the same
fixed dt and the same number of steps to the same end time. The error of each is
max over all cells |u_x(cell centre) - u(y, t_end)| (u_x at cell centres: ours averages the two
x faces; OpenFOAM's cell values), printed with the profile's largest value for scale.

OpenFOAM set-up, as its users run a laminar transient periodic channel (the channel395 tutorial's
shape): pimpleFoam in PISO mode (nOuterCorrectors 1, nCorrectors 2), laminar, cyclic patches,
Gauss linear advection and Laplacian, the drive as an fvOptions vectorSemiImplicitSource
(specific volume mode, explicit (G 0 0)), pressure GAMG (GaussSeidel smoother) at the tutorial
tolerances p 1e-6 relTol 0.05, pFinal relTol 0, U smoothSolver symGaussSeidel 1e-5;
time scheme --ddt backward (second order, default, as channel395) or Euler. --pressure-solver
PCG switches the pressure to DIC-PCG at the same tolerances.

Timing: whole process of each code (ours: construction, FFTW planning, stepping, output; OpenFOAM:
blockMesh + pimpleFoam), wall and CPU (user + sys of the children); the speedup is the CPU-time
ratio. The last line reads
    speedup=X error_ours=Y error_openfoam=Z

Usage: slot_vs_openfoam.py --ours <path to peer_periodic_channel> [--cells 128 64 32]
       [--lengths 2 1 0.5] [--nu 0.01] [--gradient 0.08] [--dt 0.0078125] [--t-end 2]
       [--ddt backward|Euler] [--pressure-solver GAMG|PCG] [--work DIR]
"""
import argparse
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile


PRESSURE_SOLVERS = {
    "GAMG": "solver GAMG; smoother GaussSeidel; tolerance 1e-06; relTol 0.05;",
    "PCG": "solver PCG; preconditioner DIC; tolerance 1e-06; relTol 0.05;",
}


def exact_u(y, t, height, nu, g, terms=2001):
    """Start-up of plane Poiseuille flow under the constant gradient g (per unit mass)."""
    u = g / (2.0 * nu) * y * (height - y)
    for n in range(1, terms + 1, 2):
        a = 4.0 * g * height ** 2 / (nu * math.pi ** 3 * n ** 3)
        u -= a * math.sin(n * math.pi * y / height) * math.exp(-(n * math.pi / height) ** 2 * nu * t)
    return u


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from peer_timing import run_timed  # noqa: E402  (bench/peers/peer_timing.py)
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_io import read_internal_field, write_case_files  # noqa: E402  (foam_io.py)

def write_case(case, cells, lengths, nu, g, dt, t_end, ddt, pressure_solver):
    for d in ("system", "constant", "0"):
        os.makedirs(os.path.join(case, d))
    lx, ly, lz = lengths
    nx, ny, nz = cells
    files = {
        "system/blockMeshDict": ("dictionary", "blockMeshDict", f"""
convertToMeters 1;
vertices ( (0 0 0) ({lx} 0 0) ({lx} {ly} 0) (0 {ly} 0) (0 0 {lz}) ({lx} 0 {lz}) ({lx} {ly} {lz}) (0 {ly} {lz}) );
blocks ( hex (0 1 2 3 4 5 6 7) ({nx} {ny} {nz}) simpleGrading (1 1 1) );
edges ();
boundary
(
    walls {{ type wall; faces ((0 1 5 4) (3 7 6 2)); }}
    left  {{ type cyclic; neighbourPatch right; faces ((0 4 7 3)); }}
    right {{ type cyclic; neighbourPatch left;  faces ((1 2 6 5)); }}
    back  {{ type cyclic; neighbourPatch front; faces ((0 3 2 1)); }}
    front {{ type cyclic; neighbourPatch back;  faces ((4 5 6 7)); }}
);
mergePatchPairs ();
"""),
        "system/controlDict": ("dictionary", "controlDict", f"""
application pimpleFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime {t_end};
deltaT {dt}; adjustTimeStep no; writeControl runTime; writeInterval {t_end};
purgeWrite 0; writeFormat ascii; writePrecision 12; writeCompression off;
timeFormat general; timePrecision 8; runTimeModifiable false;
"""),
        "system/fvSchemes": ("dictionary", "fvSchemes", f"""
ddtSchemes {{ default {ddt}; }}
gradSchemes {{ default Gauss linear; }}
divSchemes {{ default none; div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }}
laplacianSchemes {{ default Gauss linear corrected; }}
interpolationSchemes {{ default linear; }}
snGradSchemes {{ default corrected; }}
"""),
        "system/fvSolution": ("dictionary", "fvSolution", """
solvers
{
    p { """ + PRESSURE_SOLVERS[pressure_solver] + """ }
    pFinal { $p; relTol 0; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-05; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 0; pRefCell 0; pRefValue 0; }
"""),
        "constant/transportProperties": ("dictionary", "transportProperties", f"""
transportModel Newtonian;
nu [0 2 -1 0 0 0 0] {nu!r};
"""),
        "constant/turbulenceProperties": ("dictionary", "turbulenceProperties", """
simulationType laminar;
"""),
        "constant/fvOptions": ("dictionary", "fvOptions", f"""
momentumSource
{{
    type            vectorSemiImplicitSource;
    active          yes;
    vectorSemiImplicitSourceCoeffs
    {{
        selectionMode   all;
        volumeMode      specific;
        injectionRateSuSp
        {{
            U           (({g!r} 0 0) 0);
        }}
    }}
}}
"""),
        "0/U": ("volVectorField", "U", """
dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    walls { type noSlip; }
    ".*" { type cyclic; }
}
"""),
        "0/p": ("volScalarField", "p", """
dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    walls { type zeroGradient; }
    ".*" { type cyclic; }
}
"""),
    }
    write_case_files(case, files)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ours", required=True, help="path to the peer_periodic_channel executable")
    ap.add_argument("--cells", type=int, nargs=3, default=[128, 64, 32])
    ap.add_argument("--lengths", type=float, nargs=3, default=[2.0, 1.0, 0.5])
    ap.add_argument("--nu", type=float, default=0.01, help="kinematic viscosity [m^2/s]")
    ap.add_argument("--gradient", type=float, default=0.08, help="-dp/dx per unit density [m/s^2]")
    ap.add_argument("--dt", type=float, default=None, help="fixed step (default: 0.5 h / u_max steady)")
    ap.add_argument("--t-end", type=float, default=2.0)
    ap.add_argument("--ddt", choices=["backward", "Euler"], default="backward")
    ap.add_argument("--pressure-solver", choices=sorted(PRESSURE_SOLVERS), default="GAMG")
    ap.add_argument("--work", default=None, help="folder for the cases (default: a temporary one)")
    args = ap.parse_args()
    for tool in ("blockMesh", "pimpleFoam"):
        if shutil.which(tool) is None:
            sys.exit(f"{tool} not found (Debian package openfoam)")
    nx, ny, nz = args.cells
    lx, ly, lz = args.lengths
    height, nu, g = ly, args.nu, args.gradient
    u_steady_max = g * height ** 2 / (8.0 * nu)
    hx = lx / nx
    dt = args.dt if args.dt else 0.5 * hx / u_steady_max
    steps = round(args.t_end / dt)
    dt = args.t_end / steps
    work = args.work or tempfile.mkdtemp(prefix="slot_peer_")
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    print(f"# periodic slot from rest: {nx}x{ny}x{nz} cells on {lx}x{ly}x{lz}, nu={nu}, G={g}, "
          f"dt={dt!r}, steps={steps}, t_end={args.t_end}; steady u_max={u_steady_max}; "
          f"OpenFOAM pimpleFoam ddt {args.ddt}, p {args.pressure_solver}; work folder {work}")
    print(f"# load average before: {os.getloadavg()[0]:.2f}")
    ys = [(j + 0.5) * height / ny for j in range(ny)]
    ue = [exact_u(y, args.t_end, height, nu, g) for y in ys]
    print(f"# exact u_max at t_end: {max(ue):.6f}")

    # ours
    out = os.path.join(work, "ours")
    os.makedirs(out, exist_ok=True)
    w_ours, c_ours = run_timed([args.ours, "--nx", str(nx), "--ny", str(ny), "--nz", str(nz),
                                "--lx", repr(lx), "--ly", repr(ly), "--lz", repr(lz), "--wall-axis", "1",
                                "--viscosity", repr(nu), "--gradient", repr(g), "--dt", repr(dt),
                                "--t-end", repr(args.t_end), "--out", out],
                               stdout=open(os.path.join(out, "log"), "w"))
    with open(os.path.join(out, "profile.csv")) as f:
        rows = list(csv.reader(f))[1:]
    e_ours = 0.0
    for j, r in enumerate(rows):
        s, umin, umax = (float(t) for t in r)
        assert abs(s - ys[j]) < 1e-9 * height
        e_ours = max(e_ours, abs(umin - ue[j]), abs(umax - ue[j]))

    # OpenFOAM
    case = os.path.join(work, "openfoam")
    if os.path.exists(case):
        shutil.rmtree(case)
    write_case(case, args.cells, args.lengths, nu, g, dt, args.t_end, args.ddt, args.pressure_solver)
    w_of = c_of = 0.0
    for tool in ("blockMesh", "pimpleFoam"):
        with open(os.path.join(case, f"log.{tool}"), "w") as log:
            w, c = run_timed([tool, "-case", case], stdout=log, stderr=subprocess.STDOUT, env=env)
        w_of += w
        c_of += c
    tdirs = [d for d in os.listdir(case) if d not in ("0", "system", "constant")]
    tdir = max(tdirs, key=lambda d: float(d) if d.replace(".", "").replace("e-", "").isdigit() else -1)
    if abs(float(tdir) - args.t_end) > 1e-6 * args.t_end:
        sys.exit(f"OpenFOAM did not reach t_end (last time folder {tdir})")
    vals = read_internal_field(os.path.join(case, tdir, "U"), nx * ny * nz)
    e_of = 0.0
    for q, v in enumerate(vals):
        j = (q // nx) % ny
        e_of = max(e_of, abs(v[0] - ue[j]))
    print("ours_wall_s,ours_cpu_s,openfoam_wall_s,openfoam_cpu_s,speedup_cpu,speedup_wall,error_ours,error_openfoam")
    print(f"{w_ours:.3f},{c_ours:.3f},{w_of:.3f},{c_of:.3f},{c_of / c_ours:.2f},{w_of / w_ours:.2f},"
          f"{e_ours:.3e},{e_of:.3e}")
    print(f"# load average after: {os.getloadavg()[0]:.2f}")
    print(f"speedup={c_of / c_ours:.2f} error_ours={e_ours:.3e} error_openfoam={e_of:.3e}")


if __name__ == "__main__":
    main()
