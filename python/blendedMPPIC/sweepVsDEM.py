#!/usr/bin/env python3
"""A sweep's runs against the scene's CFD-DEM references, from the committed
tables alone (the sweep's run folders are not kept):

    python3 -m blendedMPPIC.sweepVsDEM <DEM dir> <results.dat> ...

<results.dat>: sweep.py's table (U, model, M, sd, ..., the window-averaged
jetsam profile bottom to top); a later table's row replaces an earlier
one's at the same U and model (a longer run's window).  <DEM dir>/data/
dem-U<U>: the DEM's tables, averaged from its start at U (<DEM dir>/window,
segregationData.demWindow) to the end.  For every U with both: M of the
DEM and of each model, and the rms over the layers of the difference of
the jetsam profiles (the profiles have the same number of layers, each a
tenth of its own bed's height, so the rms compares where the jetsam is
relative to each bed).  Writes the markdown table to stdout."""
import sys

from blendedMPPIC import segregationData as s
from blendedMPPIC.compareRuns import profileRms, summarise
from blendedMPPIC.sweep import readTable


def sweepRows(paths):
    """{(U, model): (M, sd, profile, window)} of sweep.py's tables."""
    rows = {}
    for p in paths:
        t0, table = readTable(p)
        for r in table:
            rows[(r["U"], r["model"])] = (r["M"], r["sd"], r["prof"], "t >= %g s" % t0)
    return rows


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    dem, tables = sys.argv[1], sys.argv[2:]
    rows = sweepRows(tables)
    models = sorted({m for _, m in rows})
    refs = {U: summarise("DEM", d, t0) for U, d, t0 in s.demTables(dem)
            if any(u == U for u, _ in rows)}
    if not refs:
        sys.exit("sweepVsDEM.py: no U of %s has a DEM table in %s/data" % (" ".join(tables), dem))
    print("# The sweep (%s) against the CFD-DEM (%s/data)\n" % (", ".join(tables), dem))
    print("Written by python/blendedMPPIC/sweepVsDEM.py from the committed tables.\n")
    print("| U (m/s) | DEM: M (window) | " +
          " | ".join("%s: M / layer rms" % m for m in models) + " |")
    print("|---|---|" + "---|"*len(models))
    for U in sorted(refs):
        R = refs[U]
        cells = []
        for m in models:
            if (U, m) not in rows:
                cells.append("–")
                continue
            M, sd, profile, window = rows[(U, m)]
            if profile.size != R["profile"].size:
                sys.exit("sweepVsDEM.py: U %g %s: %d layers, the DEM %d"
                         % (U, m, profile.size, R["profile"].size))
            cells.append("%.3f / %.2f (%s)" % (M, profileRms(dict(profile=profile), R), window))
        print("| %g | %.3f (%g–%g s) | %s |" % (U, R["M"], R["t0"], R["tEnd"], " | ".join(cells)))
    print()
    print("Layer rms: over the layers, of the jetsam-fraction difference of the "
          "window-averaged profiles, bottom to top.")


if __name__ == "__main__":
    main()
