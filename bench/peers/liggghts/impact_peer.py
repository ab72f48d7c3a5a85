#!/usr/bin/env python3
"""Chung & Ooi (2011) sphere-on-plane impacts in LIGGGHTS 3.8 and in proppant, side by side.

The reference for the contact law itself (issue 10, DEM item 5): Debian's LIGGGHTS 3.8.0 with
`pair_style gran model hertz tangential history`, `fix wall/gran ... primitive type 1 zplane 0`,
`hard_particles yes` (the test materials exceed LIGGGHTS' default stiffness limit), no gravity;
the plane is LIGGGHTS atom type 2 with 1000 E (a rigid plane to 0.1 % in E*, as in the paper;
--wall-stiffness 1 makes it type 1, the sphere's own material, which halves E* and G* but keeps
G*/E*, so the dimensionless results change only through dt/t_c),
runs the impacts that examples/02_dem_impact_benchmarks runs with the default law
(HertzMindlin, tensile damped tail, LIGGGHTS' Coulomb cap), with proppant's
`Params::contact_lever = ContactLever::liggghts` (lever arm r - delta/2, as LIGGGHTS has it;
--contact-lever full_radius compares the engine's default lever r instead):
  test 4: |v| = 3.9 m/s at 0-90 deg (Al oxide and the Al alloy), R = 2.5 mm, mu 0.092, e 0.98;
  test 5: Vn = 5 m/s, Vt = 0.1-70 m/s (steel, polyethylene), R = 10 um, mu 0.3, e 1;
  test 6: Vn = 0.2 m/s, spin w_y = 0.5-40 rad/s (Al alloy, nylon), R = 0.1 m, mu 0.4, e 0.5.
All spheres of one group are in one LIGGGHTS run, 4 R apart (they never touch each other), with
dt = t_c / 1000 of the group's largest normal speed (proppant uses t_c/1000 of each impact's own
speed; the O(dt^2) difference is ~1e-6). Each sphere starts 3.5 v_n dt above the plane, as in
proppant.

Compares e_t = v_x'/v_x and |w'| (test 4), v_x' and w_y' (tests 5, 6) and the rebound angle of the
contact point (test 4) with proppant's CSVs: the relative difference must be below 3 %, against
the larger of |LIGGGHTS value| and a floor of 5 % of the quantity's range over the sweep (the
rebound angle crosses zero in the micro-slip regime and w' starts at zero, where a relative
measure is meaningless). Prints the largest difference per quantity, exits 1 above 3 %.

Also the two-sphere tests 6 and 8 (the suite's form, as examples/02 runs them: sphere a, R = 0.1 m,
+0.2 m/s, spin w about z, meets sphere b, -0.2 m/s, of R (test 6, spinning w too) or 5R (test 8,
free, no spin); Al alloy, mu 0.4, e 0.5) with `pair_style gran model hertz tangential history`,
dt = t_c/1000; compared quantities v_y' and w_z' of sphere a, same 3 % limit.

Usage: impact_peer.py [--example build/examples/02_dem_impact_benchmarks/example_02_dem_impact_benchmarks]
                      [--liggghts /usr/bin/liggghts] [--work DIR] [--write-reference FILE]
                      [--paper [--write-paper-reference FILE] [--check-paper-reference FILE]]
--write-reference writes LIGGGHTS' values as the CSV that tests/dem/chung_ooi_full_range.test.cpp reads.
--paper runs LIGGGHTS at every digitised point of Chung & Ooi's curves
(tests/dem/reference/chung_ooi_2011_paper_curves.csv) and prints the distance (max, RMS, and both
relative to the curve's range) of proppant's default law, its LIGGGHTS lever, its
Mindlin-Deresiewicz policy (from the example's --paper-curves) and LIGGGHTS 3.8 from each curve;
--write-paper-reference records LIGGGHTS' values (read by tests/dem/chung_ooi_paper.test.cpp),
--check-paper-reference exits 1 unless a recorded file holds this run's values (to 1e-6).
"""
import argparse
import csv
import math
import os
import subprocess
import sys

PI = math.pi
WALL_STIFFNESS = 1000.0  # --wall-stiffness


def hertz_tc(E, nu, rho, R, vn):
    Es = E / (1 - nu * nu)  # rigid plane
    m = rho * 4.0 / 3.0 * PI * R ** 3
    d = (15.0 * m * vn * vn / (16.0 * Es * math.sqrt(R))) ** 0.4
    return 2.9432 * d / vn


MATERIALS = {  # E, nu, rho
    "al_oxide": (3.8e11, 0.23, 4000.0),
    "al_alloy_test4": (7.0e10, 0.33, 2700.0),
    "steel": (2.08e11, 0.30, 7850.0),
    "polyethylene": (1.0e9, 0.40, 1400.0),
    "al_alloy": (7.0e10, 0.30, 2699.0),
    "nylon": (2.5e9, 0.40, 1000.0),
}


def test4_angles():
    a = [2.5 * k for k in range(37)]
    a[0] = 1e-3
    a[-1] = 90.0 - 1e-3
    return a


TEST5_SPEEDS = [0.1, 0.2, 0.5, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0, 15.0, 20.0, 30.0, 40.0, 50.0,
                60.0, 70.0]
TEST6_SPINS = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0, 8.0, 10.0, 15.0, 20.0, 30.0, 40.0]


def groups():
    """(name, material, R, mu, e, list of (x, v, w)) with x the sweep variable."""
    g = []
    for mat, csvname in (("al_oxide", "test4.csv"), ("al_alloy_test4", "test4_al_alloy.csv")):
        rows = []
        for deg in test4_angles():
            th = math.radians(deg)
            rows.append((deg, (3.9 * math.sin(th), 0.0, -3.9 * math.cos(th)), (0.0, 0.0, 0.0)))
        g.append(("test4", mat, csvname, 0.0025, 0.092, 0.98, rows))
    for mat, csvname in (("steel", "test5.csv"), ("polyethylene", "test5_polyethylene.csv")):
        g.append(("test5", mat, csvname, 1e-5, 0.3, 1.0, [(vt, (vt, 0.0, -5.0), (0.0, 0.0, 0.0)) for vt in TEST5_SPEEDS]))
    for mat, csvname in (("al_alloy", "test6.csv"), ("nylon", "test6_nylon.csv")):
        g.append(("test6", mat, csvname, 0.1, 0.4, 0.5, [(w, (0.0, 0.0, -0.2), (0.0, w, 0.0)) for w in TEST6_SPINS]))
    return g


INPUT = """# generated by bench/peers/liggghts/impact_peer.py
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
hard_particles yes
read_data impact.data
neighbor {skin} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype {E} {Ewall}
fix m2 all property/global poissonsRatio peratomtype {nu} {nu}
fix m3 all property/global coefficientRestitution peratomtypepair 2 {e} {e} {e} {e}
fix m4 all property/global coefficientFriction peratomtypepair 2 {mu} {mu} {mu} {mu}
pair_style gran model hertz tangential history
pair_coeff * *
timestep {dt}
fix w all wall/gran model hertz tangential history primitive type {walltype} zplane 0.0
fix integr all nve/sphere
dump d all custom {steps} impact.dump id vx vy vz omegax omegay omegaz
dump_modify d format "%d %.15g %.15g %.15g %.15g %.15g %.15g"
run {steps}
"""


def run_liggghts(exe, work, mat, R, mu, e, rows):
    E, nu, rho = MATERIALS[mat]
    vmax = max(-v[2] for _, v, _ in rows)
    vmin = min(-v[2] for _, v, _ in rows)
    dt = hertz_tc(E, nu, rho, R, vmax) / 1000.0
    # the slowest impact lasts t_c(vmin) = t_c(vmax) (vmax/vmin)^(1/5); run 1.5x that plus the gap
    steps = int(1.5 * 1000 * (vmax / vmin) ** 0.2) + 50
    n = len(rows)
    L = 4 * R * (n + 2)
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(work, "impact.data"), "w") as f:
        f.write("LIGGGHTS data file (proppant impact_peer.py)\n\n%d atoms\n2 atom types\n\n" % n)
        f.write("%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n"
                % (-L, L, -L, L, -10 * R, L))
        for i, (_, v, _) in enumerate(rows):
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n"
                    % (i + 1, 2 * R, rho, 0.0, (i - n / 2) * 4 * R, R + 3.5 * (-v[2]) * dt))
        f.write("\nVelocities\n\n")
        for i, (_, v, w) in enumerate(rows):
            f.write("%d %.17g %.17g %.17g %.17g %.17g %.17g\n" % ((i + 1,) + tuple(v) + tuple(w)))
    with open(os.path.join(work, "in.impact"), "w") as f:
        f.write(INPUT.format(skin=0.2 * R, E=E, Ewall=E * WALL_STIFFNESS, nu=nu, e=e, mu=mu, dt=dt, steps=steps,
                            walltype=1 if WALL_STIFFNESS == 1 else 2))
    subprocess.run([exe, "-in", "in.impact", "-log", "log.impact"], cwd=work, check=True,
                   stdout=subprocess.DEVNULL, env=dict(os.environ, OMP_NUM_THREADS="1"))
    lines = open(os.path.join(work, "impact.dump")).read().splitlines()
    last = [i for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")][-1]
    if int(lines[last + 1]) != steps:
        sys.exit("LIGGGHTS did not reach step %d in %s" % (steps, work))
    out = {}
    for l in lines[last + 9:last + 9 + n]:
        p = l.split()
        out[int(p[0])] = [float(x) for x in p[1:]]
    return [out[i + 1] for i in range(n)]


PAIR_INPUT = """# generated by bench/peers/liggghts/impact_peer.py (two spheres)
atom_style granular
atom_modify map array
boundary f f f
newton off
communicate single vel yes
units si
hard_particles yes
read_data pair.data
neighbor {skin} bin
neigh_modify delay 0
fix m1 all property/global youngsModulus peratomtype {E}
fix m2 all property/global poissonsRatio peratomtype {nu}
fix m3 all property/global coefficientRestitution peratomtypepair 1 {e}
fix m4 all property/global coefficientFriction peratomtypepair 1 {mu}
pair_style gran model hertz tangential history
pair_coeff * *
timestep {dt}
fix integr all nve/sphere
dump d all custom {steps} pair.dump id vx vy vz omegax omegay omegaz
dump_modify d format "%d %.15g %.15g %.15g %.15g %.15g %.15g"
run {steps}
"""

# Two-sphere impacts (the suite's form of test 6 and test 8, as examples/02 runs them): sphere a
# (R = 0.1 m) at -x moving +0.2 m/s spinning w about z, sphere b at +x moving -0.2 m/s, spinning w
# too (test 6, R = 0.1 m) or not (test 8, R = 0.5 m, free); Al alloy, mu 0.4, e 0.5.
PAIR_SPINS = [1.0, 2.0, 4.0, 6.0, 8.0, 10.0, 15.0, 20.0, 30.0, 40.0]


def run_liggghts_pairs(exe, work, test):
    E, nu, rho = MATERIALS["al_alloy"]
    r1, r2 = 0.1, (0.1 if test == "test6" else 0.5)
    m1, m2 = rho * 4.0 / 3.0 * PI * r1 ** 3, rho * 4.0 / 3.0 * PI * r2 ** 3
    ms, rs = m1 * m2 / (m1 + m2), r1 * r2 / (r1 + r2)
    Es = E / (2 * (1 - nu * nu))
    vn = 0.4
    d = (15.0 * ms * vn * vn / (16.0 * Es * math.sqrt(rs))) ** 0.4
    dt = 2.9432 * d / vn / 1000.0
    steps = 1600
    gap = 3.5 * vn * dt
    n = len(PAIR_SPINS)
    pitch = 4 * (r1 + r2)
    os.makedirs(work, exist_ok=True)
    with open(os.path.join(work, "pair.data"), "w") as f:
        f.write("LIGGGHTS data file (proppant impact_peer.py, pairs)\n\n%d atoms\n1 atom types\n\n" % (2 * n))
        L = pitch * (n + 2)
        f.write("%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms\n\n"
                % (-4 * r2, 4 * r2, -L, L, -4 * r2, 4 * r2))
        for k in range(n):
            y = (k - n / 2) * pitch
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % (2 * k + 1, 2 * r1, rho, -r1 - 0.5 * gap, y, 0.0))
            f.write("%d 1 %.17g %.17g %.17g %.17g %.17g\n" % (2 * k + 2, 2 * r2, rho, r2 + 0.5 * gap, y, 0.0))
        f.write("\nVelocities\n\n")
        for k, w in enumerate(PAIR_SPINS):
            wb = w if test == "test6" else 0.0
            f.write("%d 0.2 0 0 0 0 %.17g\n" % (2 * k + 1, w))
            f.write("%d -0.2 0 0 0 0 %.17g\n" % (2 * k + 2, wb))
    with open(os.path.join(work, "in.pair"), "w") as f:
        f.write(PAIR_INPUT.format(skin=0.2 * r1, E=E, nu=nu, e=0.5, mu=0.4, dt=dt, steps=steps))
    subprocess.run([exe, "-in", "in.pair", "-log", "log.pair"], cwd=work, check=True,
                   stdout=subprocess.DEVNULL, env=dict(os.environ, OMP_NUM_THREADS="1"))
    lines = open(os.path.join(work, "pair.dump")).read().splitlines()
    last = [i for i, l in enumerate(lines) if l.startswith("ITEM: TIMESTEP")][-1]
    if int(lines[last + 1]) != steps:
        sys.exit("LIGGGHTS did not reach step %d in %s" % (steps, work))
    out = {}
    for l in lines[last + 9:last + 9 + 2 * n]:
        p = l.split()
        out[int(p[0])] = [float(x) for x in p[1:]]
    # sphere a's v_y' and w_z' (the quantities of test6_two_spheres.csv / test8.csv)
    return [{"velocity_t_m_s": out[2 * k + 1][1], "angular_velocity_rad_s": out[2 * k + 1][5]}
            for k in range(n)]


def pair_tests(a, ours_dir):
    """LIGGGHTS vs proppant for the two-sphere tests 6 and 8; returns (rows, worst dict)."""
    rows, worst = [], {}
    for test, csvname in (("test6", "test6_two_spheres.csv"), ("test8", "test8.csv")):
        lig = run_liggghts_pairs(a.liggghts, os.path.join(a.work, test + "_pairs"), test)
        with open(os.path.join(ours_dir, csvname)) as f:
            ours = list(csv.DictReader(f))
        if [float(o["x"]) for o in ours] != PAIR_SPINS:
            sys.exit("%s: spins %s, expected %s" % (csvname, [o["x"] for o in ours], PAIR_SPINS))
        for w, q in zip(PAIR_SPINS, lig):
            rows.append([test + "_pair", "al_alloy", w] + [q[k] for k in sorted(q)] + [""])
        for key in lig[0]:
            vals = [q[key] for q in lig]
            floor = 0.05 * (max(vals) - min(vals))
            for w, q, o in zip(PAIR_SPINS, lig, ours):
                d = abs(float(o[key]) - q[key]) / max(abs(q[key]), floor)
                k = (test + "_pair", "al_alloy", key)
                if k not in worst or d > worst[k][0]:
                    worst[k] = (d, w, float(o[key]), q[key])
    return rows, worst


# ---- the paper's curves (--paper) ------------------------------------------------------------
def read_paper_curves(path):
    pts = []
    for l in open(path):
        if not l.strip() or l.startswith("#") or l.startswith("test,"):
            continue
        t, q, c, x, y = l.strip().split(",")
        pts.append((t, q, c, float(x), float(y)))
    return pts


def paper_impact(t, q, c, x):
    """(material, R, mu, e, v0, w0) of a paper point, as chung_ooi::paper_impact."""
    if t == "test4":
        th = math.radians(x)
        return ("al_alloy_test4" if c == "al_alloy_test4" else "al_oxide", 0.0025, 0.092, 0.98,
                (3.9 * math.sin(th), 0.0, -3.9 * math.cos(th)), (0.0, 0.0, 0.0))
    if t == "test5":
        return ("polyethylene" if c == "polyethylene" else "steel", 1e-5, 0.3, 1.0, (x * 1.5, 0.0, -5.0),
                (0.0, 0.0, 0.0))
    s0 = 3.5 * 0.4 * 1.5 * 0.2 / x if q == "contact_velocity_ratio_beta" else x * 0.2
    return ("nylon" if c == "nylon" else "al_alloy", 0.1, 0.4, 0.5, (0.0, 0.0, -0.2), (0.0, s0 / 0.1, 0.0))


def paper_quantity(q, R, v0, w0, vel):
    vx, vy, vz, wx, wy, wz = vel
    s0, s1 = v0[0] - R * w0[1], vx - R * wy
    return {"tangential_restitution": lambda: vx / v0[0], "angular_velocity_rad_s": lambda: -wy,
            "rebound_angle_deg": lambda: math.degrees(math.atan2(s1, vz)),
            "normalised_recoil_contact_velocity": lambda: s1 / (0.3 * vz),
            "normalised_angular_velocity": lambda: -R * wy / (0.3 * 5.0),
            "contact_velocity_ratio_beta": lambda: -s1 / s0, "tan_recoil_angle": lambda: -s1 / vz}[q]()


def distance(paper, model):
    d = [abs(m - p) for p, m in zip(paper, model)]
    rng = max(paper) - min(paper)
    mx, rms = max(d), math.sqrt(sum(e * e for e in d) / len(d))
    return mx, rms, rng


def paper_mode(a, root):
    curves_file = os.path.join(root, "tests", "dem", "reference", "chung_ooi_2011_paper_curves.csv")
    pts = read_paper_curves(curves_file)
    ours_dir = os.path.join(a.work, "proppant_paper")
    subprocess.run([a.example, "--out", ours_dir, "--paper-curves", curves_file], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(ours_dir, "paper_points.csv")) as f:
        ours = list(csv.DictReader(f))
    if len(ours) != len(pts):
        sys.exit("paper_points.csv: %d rows, %d paper points" % (len(ours), len(pts)))
    # one LIGGGHTS run per (test, material), the distinct impacts of its points
    groups_ = {}
    for t, q, c, x, y in pts:
        mat, R, mu, e, v0, w0 = paper_impact(t, q, c, x)
        groups_.setdefault((t, mat, R, mu, e), {})[(v0, w0)] = None
    lig = {}
    for (t, mat, R, mu, e), imp in groups_.items():
        keys = list(imp)
        vel = run_liggghts(a.liggghts, os.path.join(a.work, "paper_" + t + "_" + mat), mat, R, mu, e,
                           [(0.0, v0, w0) for v0, w0 in keys])
        for k, v in zip(keys, vel):
            lig[(t, mat) + k] = v
    lig_vals = []
    for t, q, c, x, y in pts:
        mat, R, mu, e, v0, w0 = paper_impact(t, q, c, x)
        lig_vals.append(paper_quantity(q, R, v0, w0, lig[(t, mat, v0, w0)]))
    # distances per curve
    order, by = [], {}
    for i, (t, q, c, x, y) in enumerate(pts):
        key = (t, q, c)
        if key not in by:
            order.append(key)
            by[key] = []
        by[key].append(i)
    print("distance from the paper's curves: max |d| (max/range) and rms |d| (rms/range)")
    print("%-6s %-35s %-18s %-20s %12s %8s %12s %8s" % ("test", "quantity", "curve", "model", "max", "rel",
                                                      "rms", "rel"))
    for key in order:
        idx = by[key]
        paper = [pts[i][4] for i in idx]
        models = [("default", [float(ours[i]["default"]) for i in idx]),
                  ("liggghts_lever", [float(ours[i]["liggghts_lever"]) for i in idx]),
                  ("mindlin_deresiewicz", [float(ours[i]["mindlin_deresiewicz"]) for i in idx]),
                  ("LIGGGHTS 3.8", [lig_vals[i] for i in idx])]
        for name, m in models:
            mx, rms, rng = distance(paper, m)
            print("%-6s %-35s %-18s %-20s %12.5g %8.4f %12.5g %8.4f" % (key + (name, mx, mx / rng, rms, rms / rng)))
    if a.write_paper_reference:
        with open(a.write_paper_reference, "w") as f:
            f.write("# LIGGGHTS 3.8.0 (Debian) at the abscissae of the digitised Chung & Ooi (2011) curves\n"
                    "# (chung_ooi_2011_paper_curves.csv; quantities as there), written by\n"
                    "# bench/peers/liggghts/impact_peer.py --paper --write-paper-reference FILE\n")
            f.write("test,quantity,curve,x,liggghts\n")
            for (t, q, c, x, y), v in zip(pts, lig_vals):
                f.write("%s,%s,%s,%.12g,%.12g\n" % (t, q, c, x, v))
    if a.check_paper_reference:
        # the recorded values (read by tests/dem/chung_ooi_paper.test.cpp) must be LIGGGHTS' own
        rec = [l.strip().split(",") for l in open(a.check_paper_reference)
               if l.strip() and not l.startswith("#") and not l.startswith("test,")]
        if len(rec) != len(pts):
            sys.exit("%s: %d rows, %d paper points" % (a.check_paper_reference, len(rec), len(pts)))
        worst = 0.0
        for r, (t, q, c, x, y), v in zip(rec, pts, lig_vals):
            if r[:3] != [t, q, c] or abs(float(r[3]) - x) > 1e-9 * max(1.0, abs(x)):
                sys.exit("%s: row %s does not match the paper point %s" % (a.check_paper_reference, r, (t, q, c, x)))
            worst = max(worst, abs(float(r[4]) - v) / max(abs(v), 1e-12))
        print("recorded LIGGGHTS values: largest relative difference from this run %.3g (limit 1e-6)" % worst)
        sys.exit(1 if worst > 1e-6 else 0)
    sys.exit(0)


def quantities(test, R, x, v0, vel):
    """The compared quantities of one impact from its outgoing (vx, vy, vz, wx, wy, wz)."""
    vx, vy, vz, wx, wy, wz = vel
    if test == "test4":
        # contact point velocity v + w x (-R e_z)
        cpx, cpz = vx - wy * R, vz
        return {"tangential_restitution": vx / v0[0], "angular_velocity_rad_s": abs(wy),
                "rebound_angle_deg": math.degrees(math.atan2(cpx, cpz))}
    return {"velocity_t_m_s": vx, "angular_velocity_rad_s": wy}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.abspath(os.path.join(here, "..", "..", ".."))
    ap = argparse.ArgumentParser()
    ap.add_argument("--example", default=os.path.join(root, "build", "examples", "02_dem_impact_benchmarks",
                                                      "example_02_dem_impact_benchmarks"))
    ap.add_argument("--liggghts", default="/usr/bin/liggghts")
    ap.add_argument("--work", default=os.path.join(root, "build", "peer_liggghts_impacts"))
    ap.add_argument("--write-reference", default=None)
    ap.add_argument("--paper", action="store_true",
                    help="distances of proppant's laws and LIGGGHTS from the paper's digitised curves")
    ap.add_argument("--check-paper-reference", default=None,
                    help="with --paper: exit 1 unless this recorded file holds this run's LIGGGHTS values")
    ap.add_argument("--write-paper-reference", default=None,
                    help="with --paper: write LIGGGHTS' values at the paper's points (tests/dem/reference/...)")
    ap.add_argument("--limit", type=float, default=0.03)
    ap.add_argument("--contact-lever", default="liggghts", choices=["liggghts", "full_radius"],
                    help="proppant's ContactLever: liggghts (r - delta/2, LIGGGHTS' own) or the default")
    ap.add_argument("--wall-stiffness", type=float, default=1000.0,
                    help="E of the wall's atom type / E of the sphere; 1 = the sphere's own type 1")
    a = ap.parse_args()
    global WALL_STIFFNESS
    WALL_STIFFNESS = a.wall_stiffness
    if a.paper:
        paper_mode(a, root)
    ours_dir = os.path.join(a.work, "proppant_" + a.contact_lever)
    subprocess.run([a.example, "--out", ours_dir, "--contact-lever", a.contact_lever], check=True,
                   stdout=subprocess.DEVNULL)
    ref_rows = []
    worst = {}
    for test, mat, csvname, R, mu, e, rows in groups():
        lig = run_liggghts(a.liggghts, os.path.join(a.work, test + "_" + mat), mat, R, mu, e, rows)
        with open(os.path.join(ours_dir, csvname)) as f:
            ours = list(csv.DictReader(f))
        if len(ours) != len(rows):
            sys.exit("%s: %d rows in proppant's CSV, %d impacts here" % (csvname, len(ours), len(rows)))
        ql = [quantities(test, R, x, v, vel) for (x, v, _), vel in zip(rows, lig)]
        for (x, v, _), q in zip(rows, ql):
            ref_rows.append([test, mat, x] + [q[k] for k in sorted(q)] + [""] * (3 - len(q)))
        for key in ql[0]:
            vals = [q[key] for q in ql]
            floor = 0.05 * (max(vals) - min(vals))
            for (x, _, _), q, o in zip(rows, ql, ours):
                if abs(float(o[list(o)[0]]) - x) > 1e-9 * max(1.0, abs(x)):
                    sys.exit("%s: sweep value %s in proppant's CSV, %s here" % (csvname, o[list(o)[0]], x))
                d = abs(float(o[key]) - q[key]) / max(abs(q[key]), floor)
                k = (test, mat, key)
                if k not in worst or d > worst[k][0]:
                    worst[k] = (d, x, float(o[key]), q[key])
    prow, pworst = pair_tests(a, ours_dir)
    ref_rows += prow
    worst.update(pworst)
    fail = False
    for (test, mat, key), (d, x, o, l) in sorted(worst.items()):
        flag = "" if d <= a.limit else "  > limit"
        fail = fail or d > a.limit
        print("%s %-15s %-24s max diff %.4f at x = %-8g (proppant %.6g, LIGGGHTS %.6g)%s"
              % (test, mat, key, d, x, o, l, flag))
    print("worst=%.4f limit=%.2f" % (max(w[0] for w in worst.values()), a.limit))
    if a.write_reference:
        with open(a.write_reference, "w") as f:
            f.write("# LIGGGHTS 3.8.0 (Debian) Chung & Ooi sphere-on-plane impacts, written by\n"
                    "# bench/peers/liggghts/impact_peer.py --write-reference; columns q1..q3 are the\n"
                    "# quantities in alphabetical order: test4 angular_velocity_rad_s, rebound_angle_deg,\n"
                    "# tangential_restitution; test5/test6 angular_velocity_rad_s (w_y'), velocity_t_m_s (v_x');\n"
                    "# test6_pair/test8_pair (two spheres, sphere a) angular_velocity_rad_s (w_z'), velocity_t_m_s (v_y')\n")
            f.write("test,material,x,q1,q2,q3\n")
            for r in ref_rows:
                f.write(",".join(r[:2] + ["%.12g" % r[2]] + [("%.12g" % v) if v != "" else "" for v in r[3:]]) + "\n")
    sys.exit(1 if fail else 0)


if __name__ == "__main__":
    main()
