#!/usr/bin/env python3
"""One step of a closed column whose only motion is the contact correction
(parcels at rest, no gravity, gas at rest and uncoupled): for each parcel
the start position z0 (constant/positions<i>, matched on x, y, which the
correction leaves alone), the end position z1 and velocity U1z at <time>.
A parcel that the correction move did not take to a wall moved straight:
z1 = z0 + dt U1z.  One that hit the bottom wall (rebound e) and kept the
rebound ends at z1 = dt U1z - e z0 with U1z > 0; if it lost the rebound
(v1912), U1z still points into the wall: z0 + dt U1z < 0; if the wall
absorbed the correction (wallImpulse absorb), it ends at the wall at rest,
z1 = 0 and U1z = 0.

    wallImpulseCheck.py <case> <time> <dt> <e> <tol>

Prints: parcels, straight, kept (mirror formula within tol), lost
(z0 + dt U1z < -tol), other, absorbed (|z1| and dt |U1z| within tol), and
the largest residual of each group."""
import sys
import os
import glob
import numpy as np
from blendedMPPIC import foamio

case, time = sys.argv[1], sys.argv[2]
dt, e, tol = (float(x) for x in sys.argv[3:6])
p0 = np.vstack([foamio.read_list(f) for f in
                sorted(glob.glob(os.path.join(case, "constant", "positions*")))])
c = foamio.read_cloud(case, time, ("positions", "U"))
p1, U1 = c["positions"], c["U"]
if len(p0) != len(p1):
    sys.exit("wallImpulseCheck: %d parcels injected, %d at t = %s" % (len(p0), len(p1), time))
# match on (x, y): random, so unique
order0 = np.lexsort((p0[:, 1], p0[:, 0]))
order1 = np.lexsort((p1[:, 1], p1[:, 0]))
p0, p1, U1 = p0[order0], p1[order1], U1[order1]
dxy = np.abs(p0[:, :2] - p1[:, :2]).max()
if dxy > 1e-9:
    sys.exit("wallImpulseCheck: parcels moved sideways by %.3g m: cannot match" % dxy)
z0, z1, u = p0[:, 2], p1[:, 2], U1[:, 2]
rStraight = np.abs(z1 - (z0 + dt*u))
rKept = np.abs(z1 - (dt*u - e*z0))
straight = rStraight <= tol
kept = ~straight & (rKept <= tol) & (u > 0)
lost = ~straight & (z0 + dt*u < -tol)
rAbsorbed = np.maximum(np.abs(z1), dt*np.abs(u))
absorbed = ~straight & (rAbsorbed <= tol)
other = ~(straight | kept | lost | absorbed)
mx = lambda r, m: r[m].max() if m.any() else 0.0
print("%d parcels: %d straight (max residual %.3g m), %d kept the rebound "
      "(max residual %.3g m), %d lost it (z0 + dt U1z down to %.3g m), %d other, "
      "%d absorbed at the wall (max residual %.3g m)"
      % (len(z0), straight.sum(), mx(rStraight, straight), kept.sum(),
         mx(rKept, kept), lost.sum(), (z0 + dt*u)[lost].min() if lost.any() else 0,
         other.sum(), absorbed.sum(), mx(rAbsorbed, absorbed)))
print("counts %d %d %d %d %d" % (straight.sum(), kept.sum(), lost.sum(), other.sum(),
                                 absorbed.sum()))
