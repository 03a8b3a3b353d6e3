#!/usr/bin/env python3
"""U_mf from a defluidization run (validation/lib/defluidize):

    python3 -m blendedMPPIC.defluidize <case> <prefix> <title> "<t0> <t1> <U>;<t0> <t1> <U>;..."

The bed pressure drop dp = <p>_bottom - <p>_top (patch area averages of the
function objects pBottom, pTop) minus the gas' own hydrostatic head, averaged
over the second half of each stage [t0, t1] at superficial velocity U,
against the buoyant weight of the bed per area, W/A = sum_k m_k g (1 -
rho_g/rho_k) / A (masses from the segregation table, or from the first
write's cloud where there is none, densities from the
solver log, A the bottom patch area; p times rho_g where the case's p is
kinematic, as v1912's MPPICFoam's).  The fluidized plateau is dp at the first,
highest velocity; U_mf is where the packed branch (the stages with dp below
0.6 of the plateau, fitted dp = a U + b U^2 through the origin, as Ergun, with
b >= 0: a branch that bends down is fitted dp = a U)
reaches the plateau (the usual construction; for a binary bed the curve
bends gradually between the types' U_mf).  Writes <prefix>.md, <prefix>.dat, <prefix>.png."""
import os
import re
import sys

import numpy as np

from blendedMPPIC import foamio
from blendedMPPIC import segregationData as sd

G = 9.81


def main():
    case, prefix, title, stagesArg = sys.argv[1:5]
    stages = [tuple(map(float, s.split())) for s in stagesArg.split(";")]
    tb, pb, area = foamio.surface_field_value(case, "pBottom")
    tt, pt, _ = foamio.surface_field_value(case, "pTop")
    n = min(len(tb), len(tt))
    assert np.allclose(tb[:n], tt[:n]), "pBottom and pTop rows differ in time"
    t, dp = tb[:n], pb[:n] - pt[:n]
    p0 = open(os.path.join(case, "0.orig", "p")).read()
    kinematic = re.search(r"dimensions\s*\[\s*0\s+2\s+-2", p0) is not None

    text = open(sd.solver_log(case)).read()
    # each type's density, once (a log of a run restarted in it, as the
    # CFD-DEM's after its settling, prints the bed twice)
    rhos = dict((int(k), float(r)) for k, r in
                re.findall(r"typeId (\d+), \d+ parcels of .*?rho = (\S+) kg/m3", text))
    rhos = [rhos[k] for k in sorted(rhos)]
    tp = open(os.path.join(case, "constant", "transportProperties")).read()
    rhog = float(re.search(r"rho\.\w+\s+([0-9.eE+-]+)\s*;", tp).group(1))
    try:
        masses = sd.segregation(case)[0, 5::3]
    except SystemExit:
        # a case without the segregation table (one type): the masses of
        # the first write's cloud, by type
        c = foamio.read_cloud(case, foamio.cloud_times(case)[0])
        masses = np.array([c["mass"][c["typeId"] == k].sum() for k in np.unique(c["typeId"])])
    if len(masses) != len(rhos) or area is None:
        raise SystemExit("defluidize.py: %d types in the table, %d densities in the log, area %s"
                         % (len(masses), len(rhos), area))
    W = sum(m*G*(1 - rhog/r) for m, r in zip(masses, rhos))/area
    # the gas column's own head (the box height from the mesh)
    pts = open(os.path.join(case, "constant", "polyMesh", "points")).read()
    z = [float(v.split()[2].rstrip(")")) for v in re.findall(r"\(([^()]+)\)", pts)
         if len(v.split()) == 3]
    head = rhog*G*(max(z) - min(z))
    if kinematic:
        # v1912's MPPICFoam solves for p/rho_g
        dp = rhog*dp

    rows = []
    for t0, t1, U in stages:
        w = (t >= 0.5*(t0 + t1)) & (t <= t1 + 1e-9)
        d = dp[w] - head
        rows.append((U, d.mean(), d.std(), w.sum()))
    U = np.array([r[0] for r in rows])
    D = np.array([r[1] for r in rows])
    # the fluidized plateau: the first (highest) velocity's dp; the packed
    # branch: the stages below 0.6 of it
    P = D[0]
    packed = D < 0.6*P
    umf, fit = np.nan, None
    if packed.sum() >= 2:
        A = np.vstack([U[packed], U[packed]**2]).T
        a, b = np.linalg.lstsq(A, D[packed], rcond=None)[0]
        if b < 0:
            # Ergun's inertial term is not negative: a packed branch that
            # bends down is a bed loosening within its stages; then the
            # viscous term alone, dp = a U
            u, d = U[packed], D[packed]
            a, b = (u*d).sum()/(u*u).sum(), 0.0
        fit = (a, b)
        roots = np.roots([b, a, -P]) if abs(b) > 0 else np.array([P/a])
        roots = roots[np.isreal(roots)].real
        roots = roots[roots > 0]
        umf = roots.min() if roots.size else np.nan
    plateau = P/W

    out = ["%s: bed weight per area W/A = %.1f Pa (gas head %.1f Pa taken off); "
           "fluidized plateau (dp at U = %g m/s) %.1f Pa = %.3f W/A; "
           "U_mf = %.3f m/s where the packed branch (the %d stages below 0.6 of the plateau, "
           "dp = a U + b U^2 with b >= 0, a = %s, b = %s) reaches the plateau." % (
               title, W, head, U[0], P, plateau, umf, packed.sum(),
               "%.4g" % fit[0] if fit else "-", "%.4g" % fit[1] if fit else "-"), "",
           "| U [m/s] | dp [Pa] (second half of the stage) | sd | dp/(W/A) | rows |",
           "|---|---|---|---|---|"]
    for u, d, s, k in rows:
        out.append("| %.3g | %.1f | %.1f | %.3f | %d |" % (u, d, s, d/W, k))
    open(prefix + ".md", "w").write("\n".join(out) + "\n")
    print("\n".join(out))
    with open(prefix + ".dat", "w") as f:
        f.write("# U dp sd dp/W  (W/A %.6g Pa, U_mf %.6g m/s)\n" % (W, umf))
        for u, d, s, k in rows:
            f.write("%.6g %.6g %.6g %.6g\n" % (u, d, s, d/W))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    ax[0].plot(t, (dp - head)/W, lw=0.6)
    for t0, t1, u in stages:
        ax[0].axvline(t0, color="0.8", lw=0.5)
        ax[0].text(0.5*(t0 + t1), 0.05, "%g" % u, fontsize=7, ha="center")
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("dp / (W/A)")
    ax[0].set_title("pressure drop over time (U of each stage in m/s)", fontsize=9)
    ax[1].errorbar(U, D/W, yerr=np.array([r[2] for r in rows])/W, fmt="o", ms=4)
    if fit:
        u = np.linspace(0, max(U), 100)
        ax[1].plot(u, np.minimum(fit[0]*u + fit[1]*u*u, 1.5*W)/W, "--", color="0.5",
                   label="packed branch a U + b U^2")
    ax[1].axhline(1, color="k", lw=0.5, label="bed weight")
    ax[1].axhline(plateau, color="0.5", lw=0.5, ls=":", label="plateau")
    if np.isfinite(umf):
        ax[1].axvline(umf, color="C3", lw=0.8, label="U_mf = %.3f m/s" % umf)
    ax[1].set_xlabel("superficial gas velocity U [m/s]")
    ax[1].set_ylabel("dp / (W/A)")
    ax[1].set_xlim(0, max(U)*1.05)
    ax[1].set_ylim(0, 1.4)
    ax[1].legend(fontsize=8)
    fig.suptitle("Defluidization: " + title, fontsize=10)
    fig.tight_layout()
    fig.savefig(prefix + ".png", dpi=110)


if __name__ == "__main__":
    main()
