#!/usr/bin/env python3
"""Largest difference of the parcel velocities and positions of two runs of
the same cloud (parcels matched by origProcId, origId), relative to the
largest velocity and to the box size:

    compareParcels.py <caseA> <caseB> <time> <tol>

Exit status 1 when either difference exceeds tol."""
import os
import sys
import numpy as np
from blendedMPPIC import foamio


def load(case, time):
    c = foamio.read_parcels(case, time, ("U", "positions"))
    return c["key"], c["U"], c["positions"]


a, b, time, tol = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4])
ka, Ua, xa = load(a, time)
kb, Ub, xb = load(b, time)
if ka.size != kb.size or (ka != kb).any():
    print("different parcels: %d and %d" % (ka.size, kb.size))
    sys.exit(1)
dU = abs(Ua - Ub).max()/abs(Ua).max()
dx = abs(xa - xb).max()/abs(xa).max()
print("%d parcels: max |dU|/max|U| = %.3g, max |dx|/max|x| = %.3g (tolerance %.3g)"
      % (ka.size, dU, dx, tol))
sys.exit(0 if dU <= tol and dx <= tol else 1)
