#!/usr/bin/env python3
"""Peer check of proppant's k-epsilon channel: OpenFOAM v1912 simpleFoam, kEpsilon, standard
wall functions, the same 1D-in-y grid and the same nondimensional channel as
`run_turbulent_channel` (cfd/turbulence/channel.hpp; tests/cfd/turbulence.test.cpp).

Channel: walls at y = 0 and 2 (h = 1), cyclic in x (one cell), empty in z, nu = 1/Re_tau,
driven by the meanVelocityForce fvOption at the DNS bulk velocity U_b+ (MKM 1999). u_tau is
sqrt(G h) from the driving gradient the fvOption reports (the last "pressure gradient = G"). The wall
function uses kappa 0.41 and E = exp(0.41 * 5.2) = 8.43 (B = 5.2, as proppant; OpenFOAM's
default E = 9.8 with --default-e). Schemes: bounded Gauss linear for U, bounded Gauss upwind for
k and epsilon (proppant's transport is first-order upwind too), linear diffusion.

With --model LaunderSharmaKE: the low-Re Launder-Sharma model integrated to the wall (k = 0,
epsilon~ = 0 and nut = 0 on the walls: fixedValue), the peer of proppant's
LaunderSharmaKEpsilon (cfd/turbulence/launder_sharma.hpp); k and epsilon bounded upwind, U
bounded linear as above.

Usage: channel_kepsilon.py [--re-tau 587.19] [--ub 18.654] [--n 20] [--default-e]
                           [--model kEpsilon|LaunderSharmaKE] [--work DIR]
Prints the profile (y+, u+ from the cell centres of the lower half, with the measured u_tau)
and a last line
    u_tau_openfoam=X y1_plus=Y wall_time_s=Z
"""
import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from foam_io import read_internal_field, write_foam_file  # noqa: E402  (foam_io.py)


def case_files(case, re_tau, ub, n, e_wall, model="kEpsilon"):
    nu = 1.0 / re_tau
    write_foam_file(os.path.join(case, "system", "blockMeshDict"), "dictionary", "blockMeshDict", f"""
convertToMeters 1;
vertices ( (0 0 0) (1 0 0) (1 2 0) (0 2 0) (0 0 1) (1 0 1) (1 2 1) (0 2 1) );
blocks ( hex (0 1 2 3 4 5 6 7) (1 {n} 1) simpleGrading (1 1 1) );
boundary
(
    bottom {{ type wall; faces ((0 1 5 4)); }}
    top {{ type wall; faces ((3 7 6 2)); }}
    inlet {{ type cyclic; neighbourPatch outlet; faces ((0 4 7 3)); }}
    outlet {{ type cyclic; neighbourPatch inlet; faces ((1 2 6 5)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
""")
    write_foam_file(os.path.join(case, "system", "controlDict"), "dictionary", "controlDict", """
application simpleFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime 20000; deltaT 1;
writeControl timeStep; writeInterval 20000; purgeWrite 0; writeFormat ascii; writePrecision 10;
writeCompression off; timeFormat general; timePrecision 6; runTimeModifiable false;
""")
    write_foam_file(os.path.join(case, "system", "fvSchemes"), "dictionary", "fvSchemes", """
ddtSchemes { default steadyState; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(phi,U) bounded Gauss linear;
    div(phi,k) bounded Gauss upwind;
    div(phi,epsilon) bounded Gauss upwind;
    div((nuEff*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
wallDist { method meshWave; }
""")
    write_foam_file(os.path.join(case, "system", "fvSolution"), "dictionary", "fvSolution", """
solvers
{
    p { solver PCG; preconditioner DIC; tolerance 1e-12; relTol 0.01; }
    "(U|k|epsilon)" { solver PBiCGStab; preconditioner DILU; tolerance 1e-12; relTol 0.01; }
}
SIMPLE
{
    nNonOrthogonalCorrectors 0; consistent yes;
    pRefCell 0; pRefValue 0;
    residualControl { p 1e-10; U 1e-10; "(k|epsilon)" 1e-10; }
}
relaxationFactors { equations { U 0.9; ".*" 0.8; } }
""")
    write_foam_file(os.path.join(case, "constant", "fvOptions"), "dictionary", "fvOptions", f"""
momentumSource
{{
    type meanVelocityForce;
    selectionMode all;
    fields (U);
    Ubar ({ub} 0 0);
    relaxation 1.0;
}}
""")
    write_foam_file(os.path.join(case, "constant", "transportProperties"), "dictionary", "transportProperties",
          f"transportModel Newtonian;\nnu {nu!r};\n")
    write_foam_file(os.path.join(case, "constant", "turbulenceProperties"), "dictionary", "turbulenceProperties",
          "simulationType RAS;\nRAS { RASModel %s; turbulence on; printCoeffs on; }\n" % model)
    k0 = 1.0 / math.sqrt(0.09)
    eps0 = 0.09 ** 0.75 * k0 ** 1.5 / 0.2
    wall = {
        "U": "type noSlip;",
        "p": "type zeroGradient;",
        "k": "type kqRWallFunction; value uniform %r;" % k0,
        "epsilon": "type epsilonWallFunction; value uniform %r;" % eps0,
        "nut": "type nutkWallFunction; Cmu 0.09; kappa 0.41; E %r; value uniform 0;" % e_wall,
    }
    if model != "kEpsilon":  # low-Re: integrated to the wall
        wall.update({"k": "type fixedValue; value uniform 1e-14;",
                     "epsilon": "type fixedValue; value uniform 1e-14;",
                     "nut": "type fixedValue; value uniform 0;"})
    fields = {
        "U": ("volVectorField", "[0 1 -1 0 0 0 0]", "(%r 0 0)" % ub),
        "p": ("volScalarField", "[0 2 -2 0 0 0 0]", "0"),
        "k": ("volScalarField", "[0 2 -2 0 0 0 0]", repr(k0)),
        "epsilon": ("volScalarField", "[0 2 -3 0 0 0 0]", repr(eps0)),
        "nut": ("volScalarField", "[0 2 -1 0 0 0 0]", "0"),
    }
    for name, (cls, dim, val) in fields.items():
        body = f"""
dimensions {dim};
internalField uniform {val};
boundaryField
{{
    bottom {{ {wall[name]} }}
    top {{ {wall[name]} }}
    inlet {{ type cyclic; }}
    outlet {{ type cyclic; }}
    frontAndBack {{ type empty; }}
}}
"""
        write_foam_file(os.path.join(case, "0", name), cls, name, body)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--re-tau", type=float, default=587.19)
    ap.add_argument("--ub", type=float, default=18.654)
    ap.add_argument("--n", type=int, default=20)
    ap.add_argument("--default-e", action="store_true")
    ap.add_argument("--model", default="kEpsilon", choices=["kEpsilon", "LaunderSharmaKE"])
    ap.add_argument("--work", default=None)
    a = ap.parse_args()
    work = a.work or tempfile.mkdtemp(prefix="proppant_of_channel_")
    case = os.path.join(work, "channel_n%d" % a.n)
    shutil.rmtree(case, ignore_errors=True)
    e_wall = 9.8 if a.default_e else math.exp(0.41 * 5.2)
    case_files(case, a.re_tau, a.ub, a.n, e_wall, a.model)
    env = dict(os.environ)
    env.setdefault("WM_PROJECT_DIR", "/usr/share/openfoam")
    t0 = time.time()
    with open(os.path.join(case, "log"), "w") as log:
        subprocess.run(["blockMesh", "-case", case], check=True, stdout=log, stderr=subprocess.STDOUT, env=env)
        subprocess.run(["simpleFoam", "-case", case], check=True, stdout=log, stderr=subprocess.STDOUT, env=env)
    wall = time.time() - t0
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.e+-]+", d) and d != "0"]
    last = max(times, key=float)
    # meanVelocityForce prints "pressure gradient = G" every iteration: the last one.
    grads = re.findall(r"pressure gradient = ([-0-9.eE+]+)", open(os.path.join(case, "log")).read())
    if not grads:
        raise RuntimeError("no pressure gradient in " + os.path.join(case, "log"))
    g = float(grads[-1])
    u_tau = math.sqrt(g * 1.0)
    u = read_internal_field(os.path.join(case, last, "U"))
    hy = 2.0 / a.n
    print("# OpenFOAM simpleFoam %s, %d cells across, E = %.4f, iterations %s" % (a.model, a.n, e_wall, last))
    print("y_plus,u_plus")
    for j in range(a.n // 2):
        y = (j + 0.5) * hy
        print("%.4f,%.5f" % (y * u_tau * a.re_tau, u[j][0] / u_tau))
    print("u_tau_openfoam=%.5f y1_plus=%.3f wall_time_s=%.2f" % (u_tau, 0.5 * hy * u_tau * a.re_tau, wall))


if __name__ == "__main__":
    main()
