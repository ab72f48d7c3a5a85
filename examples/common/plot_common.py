"""What the examples' plot scripts share: matplotlib without a display, the output folder from the
command line (the examples run `/usr/bin/python3 SCRIPT OUT_DIR`), and CSV readers.

A script in examples/NN_name/ imports it with

    sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
    from plot_common import plt, output_folder, read_columns  # noqa: E402
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported)


def output_folder():
    """The folder named by the first argument ('.' without one)."""
    return sys.argv[1] if len(sys.argv) > 1 else "."


def read_columns(path):
    """A numeric CSV as {column: [values]}; None when the file is missing or has no rows."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else None


def read_rows(path):
    """A numeric CSV as a list of {column: value}; None when the file is missing."""
    if not os.path.exists(path):
        return None
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(f)]
