#!/usr/bin/env python3
"""A1 homogeneous binary relaxation (bam-model.md section 5) in a real case:
compare the mass-weighted mean velocity of each particle type at one time
with the exact solution, for two runs that differ only in dt.

    a1Check.py <case dt> <case dt/2> <time> <phi> <nu> <rhoc>

Prints both errors and their ratio; exit status 1 unless the error halves
with dt (ratio in [1.8, 2.2]) and the Richardson extrapolation 2 v(dt/2) -
v(dt) is closer to the exact solution than a quarter of the dt/2 error
(what first order with lambda dt <= 0.2 implies)."""
import os
import sys
import numpy as np
from blendedMPPIC import foamio


def type_means(case, time):
    c = foamio.read_cloud(case, time)
    t, m = c["typeId"], c["mass"]
    out = []
    for k in (0, 1):
        s = t == k
        out.append(dict(w=m[s].sum(), v=(m[s]*c["U"][s, 2]).sum()/m[s].sum(),
                        d=c["d"][s][0], rho=c["rho"][s][0]))
    M = out[0]["w"] + out[1]["w"]
    for o in out:
        o["w"] /= M
    return out


def exact(types, t, phi, mu, rhoc, g=-9.81):
    # Stokes drag (sphereDrag at Re -> 0), buoyant gravity, fluid at rest
    D1, D2 = (18*mu/(o["rho"]*o["d"]**2) for o in types)
    G1, G2 = ((1 - rhoc/o["rho"])*g for o in types)
    w1, w2 = types[0]["w"], types[1]["w"]
    Dbar, Dtil, dD = w1*D1 + w2*D2, w2*D1 + w1*D2, D1 - D2
    M = np.array([[Dbar, w1*w2*dD], [(1 - phi)*dD, (1 - phi)*Dtil]])
    tr, det = Dbar + (1 - phi)*Dtil, (1 - phi)*D1*D2
    disc = np.sqrt(tr*tr - 4*det)
    l1, l2 = 0.5*(tr + disc), 0.5*(tr - disc)
    yinf = np.array([w1*G1/D1 + w2*G2/D2, G1/D1 - G2/D2])
    y0 = -yinf      # both types start at rest
    I = np.eye(2)
    y = yinf + (np.exp(-l1*t)*(M - l2*I) - np.exp(-l2*t)*(M - l1*I)) @ y0/(l1 - l2)
    V, delta = y
    return np.array([V + w2*delta, V - w1*delta]), abs(yinf).max(), (l1, l2)


def main():
    c1, c2, time, phi, nu, rhoc = sys.argv[1:7]
    phi, rhoc = float(phi), float(rhoc)
    mu = float(nu)*rhoc
    v = []
    for c in (c1, c2):
        tm = type_means(c, time)
        v.append(np.array([o["v"] for o in tm]))
    ex, scale, lam = exact(tm, float(time), phi, mu, rhoc)
    e = [abs(vi - ex).max()/scale for vi in v]
    rich = abs(2*v[1] - v[0] - ex).max()/scale
    print("A1 at t = %s, phi = %g: exact (%.6g, %.6g) m/s, rates %.4g %.4g 1/s"
          % (time, phi, ex[0], ex[1], lam[0], lam[1]))
    for c, vi, ei in zip((c1, c2), v, e):
        print("  %s: mean velocities (%.6g, %.6g), error %.4g" % (os.path.basename(c), vi[0], vi[1], ei))
    ratio = e[0]/e[1]
    print("  error ratio %.4f (first order: 2 +- 0.2), Richardson error %.3g"
          " (< 0.25 x %.3g)" % (ratio, rich, e[1]))
    ok = 1.8 <= ratio <= 2.2 and rich < 0.25*e[1]
    print("A1 %s: error %.3g -> %.3g, ratio %.3f" % ("ok" if ok else "FAILED", e[0], e[1], ratio))
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
