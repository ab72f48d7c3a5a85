#!/usr/bin/env python3
"""Run PyFrac 1.1.1's radial viscosity-dominated (M) benchmark and write what it measured as JSON.

This is the set-up of PyFrac's own benchmark case `radial_M_explicit_newfront`
(benchmarks/simulparam_and_tolerances.py and benchmarks/test_simulations.py of the v1.1.1 tag),
re-typed here: 41 x 41 cells on [-0.3, 0.3]^2 m, nu = 0.4, E = 3.3e10 Pa, K_Ic = 0.5 Pa m^0.5,
no leak-off, Q0 = 1e-3 m^3/s, mu = 1.1e-3 Pa s, start from the analytical M solution at R = 0.1 m,
M tip asymptote, explicit front advance, the default front reconstruction of 1.1.1
(LS_continousfront), remeshing on (PyFrac's default, factor 2), final time 1e5 s, output times
2, 200, 5000, 30000, 1e5 s, a snapshot saved every 5 steps (as the benchmark does).

Usage (called by radial_m_vs_pyfrac.py, which exports PyFrac's source outside the repository):
    pyfrac_radial_m.py --pyfrac-src DIR/src --out DIR [--final-time 1e5]
Writes DIR/pyfrac_result.json with the CPU and wall time of Controller.run(), the step counts and,
for every saved snapshot, t and the mean/min/max distance of the front's cell-edge intersections
from the source-cell centre (the radius measure of PyFrac's own benchmark test).
"""
import argparse
import json
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import numpy_alias_shim  # noqa: E402,F401  (must precede every PyFrac import)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--pyfrac-src", required=True, help="PyFrac's src/ folder (exported v1.1.1)")
    ap.add_argument("--out", required=True, help="folder for PyFrac's snapshots and the JSON result")
    ap.add_argument("--final-time", type=float, default=1e5)
    a = ap.parse_args()

    os.environ.setdefault("MPLBACKEND", "Agg")
    sys.path.insert(0, os.path.abspath(a.pyfrac_src))
    import numpy as np
    from mesh import CartesianMesh
    from properties import MaterialProperties, FluidProperties, InjectionProperties, SimulationProperties
    from fracture import Fracture
    from controller import Controller
    from fracture_initialization import Geometry, InitializationParameters
    from visualization import load_fractures

    sim_folder = os.path.join(os.path.abspath(a.out), "radial_M_explicit_newfront")
    mesh = CartesianMesh(0.3, 0.3, 41, 41)
    nu, youngs = 0.4, 3.3e10
    e_prime = youngs / (1.0 - nu ** 2)
    solid = MaterialProperties(mesh, e_prime, 0.5, Carters_coef=0.0)
    injection = InjectionProperties(1e-3, mesh)
    fluid = FluidProperties(viscosity=1.1e-3)
    prop = SimulationProperties()
    prop.finalTime = a.final_time
    prop.set_tipAsymptote("M")
    prop.frontAdvancing = "explicit"
    prop.plotFigure = False
    out_times = [t for t in (2.0, 200.0, 5000.0, 30000.0, 100000.0) if t <= a.final_time]
    prop.set_solTimeSeries(np.asarray(out_times))
    prop.saveTSJump, prop.plotTSJump = 5, 5
    prop.set_outputFolder(sim_folder)
    prop.projMethod = "LS_continousfront"
    prop.log2file = False

    init = InitializationParameters(Geometry("radial", radius=0.1), regime="M")
    fr = Fracture(mesh, init, solid, fluid, injection, prop)
    controller = Controller(fr, solid, fluid, injection, prop)

    wall0, cpu0 = time.perf_counter(), time.process_time()
    ok = controller.run()
    wall, cpu = time.perf_counter() - wall0, time.process_time() - cpu0

    snapshots = []
    fr_list, _ = load_fractures(address=sim_folder)
    for f in fr_list:
        src = f.mesh.CenterCoor[f.source[0]]
        d = np.sqrt((f.Ffront[:, [0, 2]].flatten() - src[0]) ** 2 + (f.Ffront[:, [1, 3]].flatten() - src[1]) ** 2)
        snapshots.append({"t": float(f.time), "r_mean": float(np.mean(d)), "r_min": float(np.min(d)),
                          "r_max": float(np.max(d)), "cells": int(len(f.EltCrack))})
    result = {"ok": bool(ok), "run_wall_s": wall, "run_cpu_s": cpu,
              "successful_steps": int(controller.successfulTimeSteps),
              "failed_steps": int(controller.failedTimeSteps), "remeshings": int(controller.remeshings),
              "output_times": out_times, "snapshots": snapshots,
              "numpy": np.__version__, "settings": {
                  "mesh": "41x41 on [-0.3,0.3]^2", "front_advancing": "explicit",
                  "projMethod": "LS_continousfront", "tip_asymptote": "M", "saveTSJump": 5,
                  "final_time": a.final_time}}
    with open(os.path.join(a.out, "pyfrac_result.json"), "w") as fh:
        json.dump(result, fh, indent=1)
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
