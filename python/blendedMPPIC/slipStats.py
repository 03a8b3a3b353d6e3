"""Where a bed holds its particle types together: from the written fields
of a run (ascii), per time, each particle's cell volume fraction theta
(1 - alpha.<fluid> of its cell) and, in every cell holding both types,
the slip between the types' mean vertical velocities (jetsam minus
flotsam) and the agitation
(the mass-weighted rms of the cell's particle velocities about their mean).

    python3 -m blendedMPPIC.slipStats CASE T0 T1 OUT.md [--jetsam 1] [--fluid air]
                                      [--grid "X0 Y0 Z0 X1 Y1 Z1 NX NY NZ"]

writes the particle-weighted distribution of the theta a particle sees,
and the mean slip w_jetsam - w_flotsam and mean agitation in bins of
theta (cells holding both types, weighted by their particle mass), and the
slip by theta and agitation together, over the writes in T0 <= t <= T1.  Works for MP-PIC and CFD-DEM runs alike (one
parcel or particle a row); binary writes must be converted first
(foamFormatConvert with writeFormat ascii).  With --grid the particles
are binned by position into a uniform grid of that box instead of the
case's cells, and theta is each bin's particle volume over its volume:
so that runs on different meshes (a CFD-DEM on cells of 1.5 diameters,
MP-PIC on cells twice as wide) are measured on the same bins, since the
velocity spread about a cell's mean grows with the cell.
"""
import argparse
import os
import re

import numpy as np

from blendedMPPIC import foamio

EDGES = np.arange(0.0, 0.70001, 0.05)
# the slip by theta and agitation: coarser theta bins, agitation in m/s
THETA2 = np.array([0.0, 0.3, 0.45, 0.55, 2.0])
AGIT2 = np.array([0.0, 0.05, 0.1, 0.2, 0.4, 1e9])


def positions(case, t, cloud):
    """Each parcel's position and cell, from the positions file ((x y z) cell ...)."""
    txt = open(os.path.join(case, t, "lagrangian", cloud, "positions")).read()
    rows = re.findall(r"\((\S+) (\S+) (\S+)\) (\d+)", txt)
    return (np.array([[float(r[0]), float(r[1]), float(r[2])] for r in rows]),
            np.array([int(r[3]) for r in rows]))


def grid_bins(x, grid):
    """The bin of each position in the uniform grid (x0 y0 z0 x1 y1 z1 nx ny
    nz), positions outside clipped to the nearest bin; the bins' count
    and volume."""
    lo, hi, n = np.array(grid[:3]), np.array(grid[3:6]), np.array(grid[6:], dtype=int)
    ijk = np.clip(np.floor((x - lo)/(hi - lo)*n).astype(int), 0, n - 1)
    return (ijk[:, 0] + n[0]*(ijk[:, 1] + n[1]*ijk[:, 2]), int(n.prod()),
            float(np.prod((hi - lo)/n)))


def stats(case, t0, t1, jetsam=1, fluid="air", cloud="kinematicCloud", grid=None):
    times = foamio.cloud_times(case, t0, t1, cloud)
    if not times:
        raise SystemExit("%s: no writes with a cloud in [%g, %g]" % (case, t0, t1))
    nb = len(EDGES) - 1
    hist = np.zeros(nb)
    slip = np.zeros(nb); agit = np.zeros(nb); wsum = np.zeros(nb)
    shape2 = (len(THETA2) - 1, len(AGIT2) - 1)
    slip2 = np.zeros(shape2); wsum2 = np.zeros(shape2)
    for t in times:
        c = foamio.read_cloud(case, t, ("typeId", "nParticle", "d", "rho", "U"), cloud)
        x, cell = positions(case, t, cloud)
        m, U, typ = c["mass"], c["U"], c["typeId"]
        if grid:
            cell, nbin, vbin = grid_bins(x, grid)
            alpha = 1 - np.bincount(cell, c["nParticle"]*np.pi/6*c["d"]**3, nbin)/vbin
        else:
            alpha = np.asarray(foamio.read_internal(os.path.join(case, t, "alpha." + fluid)))
        theta = 1 - alpha[cell]
        b = np.clip(np.digitize(theta, EDGES) - 1, 0, nb - 1)
        hist += np.bincount(b, m, nb)
        n = len(alpha)
        M = np.bincount(cell, m, n)
        Um = np.stack([np.bincount(cell, m*U[:, k], n) for k in range(3)], 1)/np.maximum(M, 1e-300)[:, None]
        var = np.bincount(cell, m*((U - Um[cell])**2).sum(1), n)/np.maximum(M, 1e-300)
        mj = np.bincount(cell[typ == jetsam], m[typ == jetsam], n)
        mf = np.bincount(cell[typ != jetsam], m[typ != jetsam], n)
        wj = np.bincount(cell[typ == jetsam], (m*U[:, 2])[typ == jetsam], n)/np.maximum(mj, 1e-300)
        wf = np.bincount(cell[typ != jetsam], (m*U[:, 2])[typ != jetsam], n)/np.maximum(mf, 1e-300)
        both = (mj > 0) & (mf > 0)
        cb = np.clip(np.digitize(1 - alpha, EDGES) - 1, 0, nb - 1)
        slip += np.bincount(cb[both], (M*(wj - wf))[both], nb)
        agit += np.bincount(cb[both], (M*np.sqrt(var))[both], nb)
        wsum += np.bincount(cb[both], M[both], nb)
        it = np.clip(np.digitize(1 - alpha, THETA2) - 1, 0, shape2[0] - 1)[both]
        ia = np.clip(np.digitize(np.sqrt(var), AGIT2) - 1, 0, shape2[1] - 1)[both]
        np.add.at(slip2, (it, ia), (M*(wj - wf))[both])
        np.add.at(wsum2, (it, ia), M[both])
    return (times, hist/hist.sum(), slip/np.maximum(wsum, 1e-300), agit/np.maximum(wsum, 1e-300),
            wsum/wsum.sum(), slip2/np.maximum(wsum2, 1e-300), wsum2/wsum2.sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case")
    ap.add_argument("t0", type=float)
    ap.add_argument("t1", type=float)
    ap.add_argument("out")
    ap.add_argument("--jetsam", type=int, default=1)
    ap.add_argument("--fluid", default="air")
    ap.add_argument("--grid", help="X0 Y0 Z0 X1 Y1 Z1 NX NY NZ: bin by position")
    a = ap.parse_args()
    grid = [float(v) for v in a.grid.split()] if a.grid else None
    if grid is not None and len(grid) != 9:
        raise SystemExit("--grid: 9 numbers, X0 Y0 Z0 X1 Y1 Z1 NX NY NZ, not '%s'" % a.grid)
    times, h, s, g, w, s2, w2 = stats(a.case, a.t0, a.t1, a.jetsam, a.fluid, grid=grid)
    where = ("bins of %s" % a.grid) if grid else "the case's cells"
    lines = [("%s, %d writes over %s-%s s, on %s: per bin of the cell's theta, the mass fraction of the"
              " particles in it, and over the cells holding both types (their share of the"
              " mass in such cells) the mean w_jetsam - w_flotsam (negative: the jetsam sinks"
              " through the flotsam) and the agitation (m/s)."
              % (os.path.basename(os.path.normpath(a.case)), len(times), times[0], times[-1], where)), "",
             "| theta | particles | cells with both | slip | agitation |", "|---|---|---|---|---|"]
    for i in range(len(h)):
        if h[i] > 0 or w[i] > 0:
            lines.append("| %.2f-%.2f | %.3f | %.3f | %.4f | %.4f |"
                         % (EDGES[i], EDGES[i + 1], h[i], w[i], s[i], g[i]))
    lines += ["", "The slip by theta (rows) and agitation (columns, m/s) of the cells holding"
              " both types: mean w_jetsam - w_flotsam (m/s), and in brackets the bin's share"
              " of their mass (– where it holds none).", "",
              "| theta | " + " | ".join("%g-%s" % (AGIT2[j], "%g" % AGIT2[j + 1] if AGIT2[j + 1] < 1e8 else "")
                                       for j in range(len(AGIT2) - 1)) + " |",
              "|---|" + "---|"*(len(AGIT2) - 1)]
    for i in range(len(THETA2) - 1):
        row = ["%.4f (%.3f)" % (s2[i, j], w2[i, j]) if w2[i, j] > 0 else "–"
               for j in range(len(AGIT2) - 1)]
        lines.append("| %g-%s | " % (THETA2[i], "%g" % THETA2[i + 1] if THETA2[i + 1] < 1 else "")
                     + " | ".join(row) + " |")
    open(a.out, "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
