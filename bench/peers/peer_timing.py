"""Timing shared by the peer scripts in bench/peers/*/: wall and CPU time of one child process."""
import os
import subprocess
import time


def run_timed(cmd, **kw):
    """Run cmd; return (wall seconds, CPU seconds user + sys of the child)."""
    r0 = os.times()
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, **kw)
    wall = time.perf_counter() - t0
    r1 = os.times()
    return wall, (r1.children_user - r0.children_user) + (r1.children_system - r0.children_system)
