#!/usr/bin/env python3
"""The coarse/fine interface of a layered sediment (coarse below), parcel by
parcel between writes (matched by origId):

    python3 -m blendedMPPIC.interface <out.md> <title> <label>=<case> ... -- <time> ...

For each case and time: the top of the coarse (mean height of its 20
highest parcels) and the bottom of the fine (mean of its 20 lowest), and
their gap (negative: they overlap); for each pair of successive times, the
mean vertical displacement of each type within 1 mm of the interface and
the difference, fine minus coarse: the types moving through each other,
which a packed sediment should not do.  Coarse = the higher typeId."""
import sys
import numpy as np
from blendedMPPIC import foamio

EDGE = 20       # parcels averaged for a type's top or bottom
NEAR = 1e-3     # m, half-width of the interface band


def load(case, t):
    c = foamio.read_parcels(case, t, ("typeId", "positions"))
    return c["typeId"], c["positions"][:, 2]


def edges(typ, z, coarse):
    top = np.sort(z[typ == coarse])[-EDGE:].mean()
    bottom = np.sort(z[typ != coarse])[:EDGE].mean()
    return top, bottom


def main():
    out, title = sys.argv[1], sys.argv[2]
    k = sys.argv.index("--")
    cases = [a.split("=", 1) for a in sys.argv[3:k]]
    times = sys.argv[k + 1:]
    lines = ["# " + title, "",
             "Coarse top: mean height of the %d highest coarse parcels; fine bottom: of the %d "
             "lowest fine ones; gap: fine bottom minus coarse top (negative: they overlap). "
             "Displacements: mean over the parcels within %g mm of the interface (the middle of "
             "the gap at the first time of the pair), per type; relative: fine minus coarse. "
             "Heights in mm." % (EDGE, EDGE, 1e3*NEAR), "",
             "| run | t (s) | coarse top | fine bottom | gap |", "|---|---|---|---|---|"]
    rel = ["", "| run | from → to (s) | coarse dz | fine dz | relative | parcels (coarse / fine) |",
           "|---|---|---|---|---|---|"]
    for label, case in cases:
        data = [load(case, t) for t in times]
        coarse = max(data[0][0])
        for t, (typ, z) in zip(times, data):
            top, bottom = edges(typ, z, coarse)
            lines.append("| %s | %s | %.3f | %.3f | %+.3f |" % (label, t, 1e3*top, 1e3*bottom,
                                                                1e3*(bottom - top)))
        for i in range(len(times) - 1):
            typ, z0 = data[i]
            _, z1 = data[i + 1]
            top, bottom = edges(typ, z0, coarse)
            near = np.abs(z0 - 0.5*(top + bottom)) < NEAR
            c, f = near & (typ == coarse), near & (typ != coarse)
            dc, df = (z1 - z0)[c].mean(), (z1 - z0)[f].mean()
            rel.append("| %s | %s → %s | %+.3f | %+.3f | %+.3f | %d / %d |"
                       % (label, times[i], times[i + 1], 1e3*dc, 1e3*df, 1e3*(df - dc),
                          c.sum(), f.sum()))
    open(out, "w").write("\n".join(lines + rel) + "\n")
    print(open(out).read())


if __name__ == "__main__":
    main()
