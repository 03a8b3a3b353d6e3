#!/usr/bin/env python3
"""Serial against parallel (reconstructed) run of the same case at one time:

    parallelCompare.py <serial case> <parallel case> <time> <tolU> <tolTheta>

Per particle type: parcel count and mass must be identical (mass to the
round-off of a reordered sum, N eps), the mass-weighted mean velocity
within tolU of the largest mean speed; the cell volume fraction field
(<cloud>:thetaBAM, or 1 - alpha.air without BAM) within tolTheta.  Prints the numbers; exit status 1 when
a check fails."""
import os
import sys
import numpy as np
from blendedMPPIC import foamio


def types(case, time):
    c = foamio.read_cloud(case, time)
    t, m, U = c["typeId"], c["mass"], c["U"]
    out = {}
    for k in sorted(set(t)):
        s = t == k
        out[k] = (s.sum(), m[s].sum(), (m[s][:, None]*U[s]).sum(0)/m[s].sum())
    return out


s, p, time, tolU, tolT = sys.argv[1], sys.argv[2], sys.argv[3], float(sys.argv[4]), float(sys.argv[5])
a, b = types(s, time), types(p, time)
ok = sorted(a) == sorted(b)
eps = np.finfo(float).eps
vmax = max(np.abs(v[2]).max() for v in a.values())
worstU = 0
for k in sorted(a):
    (na, ma, ua), (nb, mb, ub) = a[k], b.get(k, (0, 0, np.zeros(3)))
    dU = np.abs(ua - ub).max()/vmax
    worstU = max(worstU, dU)
    okk = na == nb and abs(ma - mb) <= na*eps*ma and dU <= tolU
    ok &= okk
    print("type %d: parcels %d / %d, mass %.17g / %.17g kg, mean U (%.6g %.6g %.6g) / (%.6g %.6g %.6g), |dU|/max|U| %.3g%s"
          % (k, na, nb, ma, mb, *ua, *ub, dU, "" if okk else "  FAIL"))
def theta(c):
    f = os.path.join(c, time, "kinematicCloud:thetaBAM")
    if os.path.exists(f):
        return foamio.read_internal(f)
    # stock packing: the gas volume fraction is 1 - theta (limited by alphaMax)
    return 1 - foamio.read_internal(os.path.join(c, time, "alpha.air"))
th = [theta(c) for c in (s, p)]
dT = np.abs(th[0] - th[1]).max()
ok &= dT <= tolT
print("volume fraction: max |theta_serial - theta_parallel| = %.3g (tolerance %g), max theta %.3f"
      % (dT, tolT, th[0].max()))
print("serial = -np 2: counts and masses identical, mean U within %.2g (tol %g), theta within %.2g (tol %g)"
      % (worstU, tolU, dT, tolT))
sys.exit(0 if ok else 1)
