#!/usr/bin/env python3
"""Periodic channel at constant flow rate: proppant (peer_periodic_channel) against CaNS v1.3.1.

CaNS (Costa 2018, Comput. Math. Appl. 76; github.com/CaNS-World/CaNS) is the FFT-based DNS code of
many channel-flow studies. This script exports its v1.3.1 source from the git mirror into a
scratch folder outside the repository (never into it), builds it as its README says
(`make library && make`, gfortran + OpenMPI + FFTW; only build.conf flags are touched, and only with
--cans-opt-max), and runs both codes on one problem, one process each (CaNS: one MPI rank).

Problem (CaNS's frame: walls normal to z). 100 x 100 x 50 cells on 1 x 1 x 0.5 (uniform spacing
h = 0.01), x and y periodic, bulk velocity U_b = 1 held by each code's flow-rate forcing,
Re = U_b H / nu = 1250 with H = 0.5 the wall distance (CaNS's convention for rey; nu = 4e-4), laminar.
Start: the impulsively started channel, u = U_b everywhere off the walls (CaNS `inivel uni`; ours
--initial uniform). Its exact solution (computed here; eta = 2z/H - 1, delta = H/2) is

    u = 1.5 U_b (1 - eta^2) + U_b sum_k 2 cos k / sin^2 k (cos k eta - cos k) exp(-k^2 nu t / delta^2)

over the roots k of tan k = k (the symmetric eigenmodes of the constant-flux problem; the mean
of each mode is zero, and with tan k = k the coefficients reduce to that closed form).

Time stepping as each code's users run it: CaNS low-storage RK3 with explicit diffusion
(IMPDIFF=0, the shipped build.conf) at its CFL 0.95 (dt = 0.95 min(sqrt(3)/max(sum |u_i|/h_i),
1.65 h^2/(12 nu)), re-evaluated every 10 steps as in its examples); ours at its adaptive step of
Courant number --cfl (default 0.5). CaNS stops at the first step past --t-end; ours then runs to
exactly that time.

Reported: whole-process wall and CPU time (user + sys) of each code, CaNS's own mean time per step
(its TIMING output), time per unit of bulk Courant number t U_b / h, the max error of u against
the exact solution over all cells (CaNS: u at its x faces, which do not vary along x here; ours:
cell-centred), and the last line

    ratio=X error_ours=Y error_cans=Z

with X = CaNS CPU time / ours CPU time for the same simulated time (X > 1: ours is faster).

Usage: channel_vs_cans.py --ours <path to peer_periodic_channel> [--t-end 2] [--cfl 0.5]
       [--mirror /work/.mirror/CaNS-World+CaNS/repo] [--scratch DIR] [--reuse-build] [--cans-opt-max]
"""
import argparse
import csv
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time

MIRROR = "/work/.mirror/CaNS-World+CaNS/repo"
TAG = "v1.3.1"
ROOT = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", ".."))

NX, NY, NZ = 100, 100, 50
LX, LY, LZ = 1.0, 1.0, 0.5
UB, RE = 1.0, 1250.0
NU = UB * LZ / RE


sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from peer_timing import run_timed  # noqa: E402  (bench/peers/peer_timing.py)

def tan_roots(count):
    """The first `count` positive roots of tan k = k (one in each (n pi, (n + 1/2) pi))."""
    out = []
    for n in range(1, count + 1):
        lo, hi = n * math.pi + 1e-12, (n + 0.5) * math.pi - 1e-12
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            if (math.sin(lo) - lo * math.cos(lo)) * (math.sin(mid) - mid * math.cos(mid)) <= 0.0:
                hi = mid
            else:
                lo = mid
        out.append(0.5 * (lo + hi))
    return out


def exact_u(z, t, roots):
    delta = 0.5 * LZ
    eta = z / delta - 1.0
    u = 1.5 * (1.0 - eta * eta)
    tau = NU * t / delta ** 2
    for k in roots:
        e = math.exp(-k * k * tau)
        if e < 1e-18:
            break
        u += 2.0 * math.cos(k) / math.sin(k) ** 2 * (math.cos(k * eta) - math.cos(k)) * e
    return UB * u


DNS_IN = """{nx} {ny} {nz}                 ! itot, jtot, ktot
{lx!r} {ly!r} {lz!r}                ! lx, ly, lz
0.                       ! gr
.95 1.e5                 ! cfl, dtmin
{ub!r} {lref!r} {re!r}            ! uref, lref, rey
uni                      ! inivel
F                        ! is_wallturb
100000000 {t_end!r} 0.5     ! nstep,time_max,tw_max
F T F                    ! stop_type(1:3)
F T 0                    ! restart,is_overwrite_save,nsaves_max
10 10 100000000 100000000 100000000 100000000   ! icheck, iout0d, iout1d, iout2d, iout3d, isave
P P  P P  D D            ! cbcvel(0:1,1:3,1) [u BC type]
P P  P P  D D            ! cbcvel(0:1,1:3,2) [v BC type]
P P  P P  D D            ! cbcvel(0:1,1:3,3) [w BC type]
P P  P P  N N            ! cbcpre(0:1,1:3  ) [p BC type]
0. 0.  0. 0.  0. 0.      !  bcvel(0:1,1:3,1) [u BC value]
0. 0.  0. 0.  0. 0.      !  bcvel(0:1,1:3,2) [v BC value]
0. 0.  0. 0.  0. 0.      !  bcvel(0:1,1:3,3) [w BC value]
0. 0.  0. 0.  0. 0.      !  bcpre(0:1,1:3  ) [p BC value]
0. 0. 0.                 ! bforce(1:3)
T F F                    ! is_forced(1:3)
{ub!r} 0. 0.                 ! velf(1:3)
1 1                      ! dims(1:2)
"""


def build_cans(args):
    src = os.path.join(args.scratch, "CaNS-" + TAG)
    exe = os.path.join(src, "run", "cans")
    if args.reuse_build and os.path.exists(exe):
        return src, exe
    if os.path.commonpath([os.path.abspath(args.scratch), ROOT]) == ROOT:
        sys.exit("--scratch must lie outside the repository (CaNS code is never put into it)")
    if os.path.exists(src):
        shutil.rmtree(src)
    os.makedirs(src)
    archive = subprocess.run(["git", "--git-dir", args.mirror, "archive", TAG], check=True, stdout=subprocess.PIPE)
    subprocess.run(["tar", "-x", "-C", src], input=archive.stdout, check=True)
    if args.cans_opt_max:
        conf = os.path.join(src, "build.conf")
        text = open(conf).read()
        text = re.sub(r"^FFLAGS_OPT=1", "FFLAGS_OPT=0", text, flags=re.M)
        text = re.sub(r"^FFLAGS_OPT_MAX=0", "FFLAGS_OPT_MAX=1", text, flags=re.M)
        open(conf, "w").write(text)
    with open(os.path.join(args.scratch, "cans_build.log"), "w") as log:
        subprocess.run(["make", "library"], cwd=src, check=True, stdout=log, stderr=subprocess.STDOUT)
        subprocess.run(["make", "-j2"], cwd=src, check=True, stdout=log, stderr=subprocess.STDOUT)
    if not os.path.exists(exe):
        sys.exit("CaNS did not build; see " + os.path.join(args.scratch, "cans_build.log"))
    return src, exe


def read_cans_u(path):
    """u (Fortran order, x fastest) and the final time from a CaNS checkpoint."""
    n = NX * NY * NZ
    with open(path, "rb") as f:
        data = f.read()
    if len(data) != 8 * (4 * n + 2):
        sys.exit(f"unexpected CaNS checkpoint size {len(data)}")
    u = struct.unpack_from(f"<{n}d", data, 0)
    t, istep = struct.unpack_from("<2d", data, 8 * 4 * n)
    return u, t, int(round(istep))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ours", required=True, help="path to the peer_periodic_channel executable")
    ap.add_argument("--t-end", type=float, default=2.0, help="simulated time (CaNS stops at the first step past it)")
    ap.add_argument("--cfl", type=float, default=0.5, help="Courant number of our adaptive step")
    ap.add_argument("--mirror", default=MIRROR, help="git directory of the CaNS mirror")
    ap.add_argument("--scratch", default=None, help="scratch folder outside the repository (default: a new temporary one)")
    ap.add_argument("--reuse-build", action="store_true", help="reuse a CaNS build already in --scratch")
    ap.add_argument("--cans-opt-max", action="store_true", help="build CaNS with FFLAGS_OPT_MAX (-Ofast -march=native)")
    args = ap.parse_args()
    for tool in ("mpifort", "mpirun", "make", "git"):
        if shutil.which(tool) is None:
            sys.exit(f"{tool} not found (Debian packages gfortran, libopenmpi-dev, openmpi-bin, libfftw3-dev, git)")
    args.scratch = os.path.abspath(args.scratch or tempfile.mkdtemp(prefix="cans_peer_"))
    os.makedirs(args.scratch, exist_ok=True)
    src, exe = build_cans(args)
    h = LX / NX
    print(f"# channel {NX}x{NY}x{NZ} on {LX}x{LY}x{LZ} (h = {h}), walls normal to z, U_b = {UB}, Re = {RE}, "
          f"nu = {NU!r}; impulsive start; CaNS {TAG} RK3 CFL 0.95 (one rank, build "
          f"{'FFLAGS_OPT_MAX' if args.cans_opt_max else 'as shipped, -O3'}); ours CFL {args.cfl}; scratch {args.scratch}")
    print(f"# load average before: {os.getloadavg()[0]:.2f}")

    # CaNS
    run = os.path.join(args.scratch, "cans_run")
    if os.path.exists(run):
        shutil.rmtree(run)
    os.makedirs(os.path.join(run, "data"))
    shutil.copy(exe, run)
    with open(os.path.join(run, "dns.in"), "w") as f:
        f.write(DNS_IN.format(nx=NX, ny=NY, nz=NZ, lx=LX, ly=LY, lz=LZ, ub=UB, lref=LZ, re=RE, t_end=args.t_end))
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1", OMP_NUM_THREADS="1")
    with open(os.path.join(run, "log"), "w") as log:
        w_cans, c_cans = run_timed(["mpirun", "-np", "1", "./cans"], cwd=run, stdout=log, stderr=subprocess.STDOUT,
                                   env=env)
    text = open(os.path.join(run, "log")).read()
    per_step = [float(m.split()[0]) for m in re.findall(r"Avrg, min & max elapsed time:\s*\n\s*(\S+\s+\S+\s+\S+)", text)]
    u_cans, t_cans, steps_cans = read_cans_u(os.path.join(run, "data", "fld.bin"))
    roots = tan_roots(400)
    dz = LZ / NZ
    ue = [exact_u((k + 0.5) * dz, t_cans, roots) for k in range(NZ)]
    e_cans = 0.0
    for q, v in enumerate(u_cans):
        e_cans = max(e_cans, abs(v - ue[q // (NX * NY)]))

    # ours, to exactly the time CaNS reached
    out = os.path.join(args.scratch, "ours")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "log"), "w") as log:
        w_ours, c_ours = run_timed([args.ours, "--nx", str(NX), "--ny", str(NY), "--nz", str(NZ), "--lx", repr(LX),
                                    "--ly", repr(LY), "--lz", repr(LZ), "--wall-axis", "2", "--viscosity", repr(NU),
                                    "--bulk", repr(UB), "--initial", "uniform", "--cfl", repr(args.cfl), "--t-end",
                                    repr(t_cans), "--out", out], stdout=log, env=dict(os.environ, OMP_NUM_THREADS="1"))
    m = re.search(r"steps=(\d+) time=(\S+) wall_s=(\S+)", open(os.path.join(out, "log")).read())
    steps_ours, t_ours, stepping_ours = int(m.group(1)), float(m.group(2)), float(m.group(3))
    with open(os.path.join(out, "profile.csv")) as f:
        rows = list(csv.reader(f))[1:]
    e_ours = 0.0
    for k, r in enumerate(rows):
        z, umin, umax = (float(x) for x in r)
        assert abs(z - (k + 0.5) * dz) < 1e-9
        e_ours = max(e_ours, abs(umin - ue[k]), abs(umax - ue[k]))

    units = t_cans * UB / h  # simulated time in units of h / U_b
    print("code,steps,sim_time,wall_s,cpu_s,mean_step_ms,cpu_ms_per_bulk_courant_unit,max_error")
    print(f"cans,{steps_cans},{t_cans:.6f},{w_cans:.3f},{c_cans:.3f},"
          f"{1e3 * sum(per_step) / max(len(per_step), 1):.2f},{1e3 * c_cans / units:.2f},{e_cans:.3e}")
    print(f"ours,{steps_ours},{t_ours:.6f},{w_ours:.3f},{c_ours:.3f},{1e3 * stepping_ours / steps_ours:.2f},"
          f"{1e3 * c_ours / units:.2f},{e_ours:.3e}")
    print(f"# exact u_max at t = {t_cans:.4f}: {max(ue):.6f}; load average after: {os.getloadavg()[0]:.2f}")
    print(f"ratio={c_cans / c_ours:.3f} error_ours={e_ours:.3e} error_cans={e_cans:.3e}")


if __name__ == "__main__":
    main()
