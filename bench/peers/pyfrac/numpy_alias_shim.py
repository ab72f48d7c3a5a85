"""Restore the NumPy aliases that PyFrac 1.1.1 still uses and NumPy 1.24 removed.

np.int, np.float and np.bool were deprecated in NumPy 1.20 and removed in 1.24 (Debian 12 ships
1.24.2). They were plain aliases of the Python built-ins, so restoring them changes nothing else.
PyFrac fixed this after 1.1.1 (GeoEnergyLab-EPFL/PyFrac PR #4 and #26). Import this module before
any PyFrac module; it touches only attributes that are absent.
"""
import numpy as np

for _name, _builtin in (("int", int), ("float", float), ("bool", bool)):
    if not hasattr(np, _name):
        setattr(np, _name, _builtin)
