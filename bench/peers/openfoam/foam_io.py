"""OpenFOAM ascii files for the peer scripts of this folder: the FoamFile header, writing a case's
dictionaries and fields, and reading an internalField back. Imported by cavity_vs_openfoam.py,
slot_vs_openfoam.py, channel_kepsilon.py and branched_slot_vs_openfoam.py."""
import os
import re

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    object      {obj};
}}
"""


def write_foam_file(path, cls, obj, body):
    """One OpenFOAM file (header + body); its folder is created if missing."""
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, obj=obj) + body)


def write_case_files(case, files):
    """files: {path relative to the case: (class, object, body)}."""
    for rel, (cls, obj, body) in files.items():
        write_foam_file(os.path.join(case, rel), cls, obj, body)


def read_internal_field(path, count=None):
    """The cells' values of a nonuniform internalField, in the mesh's cell order (blockMesh: x
    fastest, then y, then z): tuples for a vector field, floats for a scalar one. With count, the
    number of cells is checked."""
    with open(path) as f:
        txt = f.read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\((.*?)\)\s*;", txt, re.S)
    if not m:
        raise RuntimeError("no nonuniform internalField in " + path)
    kind, n, body = m.group(1), int(m.group(2)), m.group(3)
    if kind == "vector":
        vals = [tuple(float(x) for x in v.split()) for v in re.findall(r"\(([^()]*)\)", body)]
    else:
        vals = [float(x) for x in body.split()]
    if len(vals) != n or (count is not None and n != count):
        raise RuntimeError(f"{path}: internalField has {len(vals)} of {n} values, expected {count or n}")
    return vals
