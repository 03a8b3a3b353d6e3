#!/usr/bin/env python3
"""Does a parcel's displacement in a step agree with its velocity change,
in two runs of the same step (serial and -np 2)?  Parcels matched by
(origProcId, origId); for each, the residual

    r = |(x_a - x_b) - dt (U_a - U_b)|

is zero to round-off when both runs move every parcel by dt times the
velocity change they give it (the contact correction's UCorrect), whatever
UCorrect each run computed:

    transferCheck.py <caseA> <caseB> <time> <dt> <tol [m]>

Prints the largest |U_a - U_b|, |x_a - x_b| and r; exit status 1 when r
exceeds tol or the parcels differ."""
import sys
import numpy as np
from blendedMPPIC import foamio


def load(case, time):
    c = foamio.read_parcels(case, time, ("U", "positions"))
    return c["key"], c["U"], c["positions"]


a, b, time = sys.argv[1], sys.argv[2], sys.argv[3]
dt, tol = float(sys.argv[4]), float(sys.argv[5])
ka, Ua, xa = load(a, time)
kb, Ub, xb = load(b, time)
if ka.size != kb.size or (ka != kb).any():
    print("different parcels: %d and %d" % (ka.size, kb.size))
    sys.exit(1)
dU = np.linalg.norm(Ua - Ub, axis=1)
dx = np.linalg.norm(xa - xb, axis=1)
r = np.linalg.norm((xa - xb) - dt*(Ua - Ub), axis=1)
print("%d parcels: max |dU| = %.3g m/s, max |dx| = %.3g m, max r = %.3g m (tolerance %.3g m)"
      % (ka.size, dU.max(), dx.max(), r.max(), tol))
sys.exit(0 if r.max() <= tol else 1)
