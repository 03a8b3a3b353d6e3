#!/usr/bin/env python3
"""One time step of each parcel against the closed form of v1912's Euler
update, for the parcel equation of model B (the drag law alone) or model A
(the modelA force: alpha_c times the drag law, the fluid pressure gradient,
gravity without the fluid's buoyancy):

    modelACheck.py <case> <A|B> <t1> <t2> <dz> <rhoc> <nu> <g>

<case> is a 1-D column of cells dz high, written at t1 and t2 = t1 + dt with
17 digits, its parcels recording their drag rate DDt (BAM's implicit scheme
at phi = 0, which is v1912's update exactly).  For every parcel that stays
in one inner cell k over the step:

    b   = DDt/dt, checked against alpha_c^m * PlessisMasliyah's Sp/m at the
          state of t1 (m = 1 for A, 0 for B; Re from the slip at t1)
    G   = g - rho_c/rho_p grad(p)           (A: buoyancy through grad(p))
        = (1 - rho_c/rho_p) g               (B)
    U2  = U1 + (b (Uc - U1) + G) dt/(1 + b dt)

with Uc, alpha_c and p the cell values of t1, grad(p) the Gauss gradient of
the uniform column, (p[k+1] - p[k-1])/(2 dz).  Tolerances: the fields are
read with 17 digits and the formula has some 20 operations, so the error is
a few ulp of each term; the bound is 1e3 eps times the largest term, a
factor 10 above that estimate.  Prints the largest relative errors and each
type's mean vertical acceleration, and the line "acc <type> <a_z>" for the
caller; exit status 1 if a check fails."""
import os
import sys
import numpy as np
from blendedMPPIC import foamio, umf

EPS = np.finfo(float).eps
FIELDS = ("typeId", "nParticle", "d", "rho", "U", "DDt", "positions", "origId")


def main():
    case, form, t1, t2 = sys.argv[1:5]
    dz, rhoc, nu, g = (float(x) for x in sys.argv[5:9])
    dt = float(t2) - float(t1)
    mu = rhoc*nu
    c1, c2 = foamio.read_cloud(case, t1, FIELDS), foamio.read_cloud(case, t2, FIELDS)
    i2 = {k: i for i, k in enumerate(c2["origId"].astype(int))}
    Uc = foamio.read_internal(os.path.join(case, t1, "U.air")).reshape(-1, 3)
    alphac = foamio.read_internal(os.path.join(case, t1, "alpha.air"), len(Uc))
    p = foamio.read_internal(os.path.join(case, t1, "p"), len(Uc))
    nCells = len(Uc)
    gvec = np.array([0, 0, g])

    worstU = worstD = 0.0
    n = 0
    acc = {}
    for i, key in enumerate(c1["origId"].astype(int)):
        j = i2.get(key)
        if j is None:
            continue
        k = int(c1["positions"][i, 2]//dz)
        if not 1 <= k <= nCells - 2 or int(c2["positions"][j, 2]//dz) != k:
            continue
        rho, d = c1["rho"][i], c1["d"][i]
        U1, U2 = c1["U"][i], c2["U"][j]
        b = umf.sp_per_mass("PlessisMasliyahDrag", np.linalg.norm(Uc[k] - U1), d, rho,
                            alphac[k], rhoc, mu)
        gradp = np.array([0, 0, (p[k + 1] - p[k - 1])/(2*dz)])
        if form == "A":
            b *= alphac[k]
            G = gvec - rhoc/rho*gradp
        else:
            G = (1 - rhoc/rho)*gvec
        bRec = c2["DDt"][j]/dt
        worstD = max(worstD, abs(bRec - b)/b)
        # the update with the recorded rate: what the force gave the parcel
        U2x = U1 + (bRec*(Uc[k] - U1) + G)*dt/(1 + bRec*dt)
        scale = max(np.abs(U1).max(), (np.abs(bRec*(Uc[k] - U1)) + np.abs(G)).max()*dt)
        worstU = max(worstU, np.abs(U2 - U2x).max()/scale)
        t = int(c1["typeId"][i])
        acc.setdefault(t, []).append((U2[2] - U1[2])/dt)
        n += 1

    tolD, tolU = 1e3*EPS, 1e3*EPS
    print("%s: %d parcels checked; drag rate: max rel. error %.2g (tol %.2g);"
          " velocity after the step: max rel. error %.2g (tol %.2g)"
          % (form, n, worstD, tolD, worstU, tolU))
    for t in sorted(acc):
        print("acc %d %.6g" % (t, np.mean(acc[t])))
    ok = n > 100 and worstD <= tolD and worstU <= tolU and len(acc) == 2
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
