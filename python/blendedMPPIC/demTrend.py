#!/usr/bin/env python3
"""The trend of a scene's CFD-DEM comparison over U: for every U with a DEM
table (data/dem-U<U>), the DEM and each MP-PIC model (run/<name>-U<U>) over
their windows, as demCompare compares them one U at a time:

    python3 -m blendedMPPIC.demTrend <t0mp>:<t1mp> <title> <name>=<label> ...

Run from a DEM folder.  DEM window: from its start at that U (./window,
segregationData.demWindow) to the end of its table; MP-PIC window: t0mp
to t1mp.  Writes trend.md (M ± sd and dM/dt at each U, the U
where each model separates most, i.e. has the least M, and whether M rises
again above it; and the rms of each model's layer profile against the
DEM's, at each U and on average) and M_vs_U.png (DEM as black points)."""
import glob
import os
import re
import sys
import textwrap

import numpy as np

from blendedMPPIC import segregationData as s
from blendedMPPIC.compareRuns import profileRms, summarise


def summaries(w0, w1, models):
    """The U of the DEM tables here, as their folders spell them (2.0, not
    2), in order, and {(name, U): summary} of the DEM
    ('dem', its window at U to the end of its table) and of each MP-PIC run
    (run/<name>-U<U>, w0 to w1) that is there."""
    Us = sorted((re.sub(r".*-U", "", d) for d in glob.glob("data/dem-U*")), key=float)
    if not Us:
        raise SystemExit("demTrend.py: no data/dem-U* here")
    table = {}
    for U in Us:
        table[("dem", U)] = summarise("DEM", "data/dem-U%s" % U, s.demWindow(".", U))
        for name, label in models:
            case = "run/%s-U%s" % (name, U)
            if os.path.isdir(case):
                table[(name, U)] = summarise(label, case, w0, w1)
    return Us, table


def layerRms(Us, table, name):
    """The layer-profile rms against the DEM's of one model at each U
    (None where it has no run)."""
    return [None if (name, U) not in table else profileRms(table[(name, U)], table[("dem", U)])
            for U in Us]


def main():
    w0, w1 = map(float, sys.argv[1].split(":"))
    title = sys.argv[2]
    models = [a.split("=", 1) for a in sys.argv[3:]]
    Us, table = summaries(w0, w1, models)
    names = [("dem", "DEM (DPMFoam)")] + models

    out = ["| model | " + " | ".join("U %s m/s" % U for U in Us) +
           " | least M at | re-mixes above it |",
           "|---|" + "---|"*len(Us) + "---|---|"]
    for name, label in names:
        cells, Ms = [], []
        for U in Us:
            r = table.get((name, U))
            if r is None or r["n"] == 0:
                cells.append("–")
                continue
            steady = "" if abs(r["drift"]) <= s.STEADY else "*"
            cells.append("%.3f ± %.3f%s" % (r["M"], r["Msd"], steady))
            Ms.append((U, r["M"], r["Msd"]))
        least = remix = "–"
        if len(Ms) >= 2:
            i = int(np.argmin([m for _, m, _ in Ms]))
            least = "%s m/s" % Ms[i][0]
            if i == len(Ms) - 1:
                remix = "no (least M at the highest U)"
            else:
                rise = max(m for _, m, _ in Ms[i + 1:]) - Ms[i][1]
                noise = max(sd for _, _, sd in Ms)
                remix = ("yes, by %.2f" % rise if rise > noise else
                         "no (rises by %.2f, within the sd %.2f)" % (rise, noise))
        out.append("| %s | %s | %s | %s |" % (label, " | ".join(cells), least, remix))
    out.append("")
    out.append("Layer profile against the DEM's (rms over the layers of the "
               "jetsam-fraction difference, each averaged over its window):")
    out.append("")
    out.append("| model | " + " | ".join("U %s m/s" % U for U in Us) + " | mean |")
    out.append("|---|" + "---|"*len(Us) + "---|")
    for name, label in models:
        rms = layerRms(Us, table, name)
        got = [x for x in rms if x is not None]
        out.append("| %s | %s | %s |" % (
            label, " | ".join("–" if x is None else "%.3f" % x for x in rms),
            "%.3f (%d of %d U)" % (np.mean(got), len(got), len(Us)) if got else "–"))
    out.append("")
    starts = ", ".join("%g s at %s m/s" % (s.demWindow(".", U), U) for U in Us)
    out.append("M ± sd over each run's window (DEM: from %s to its end; "
               "MP-PIC: %g–%g s); * marks a window with |dM/dt| > %g per second."
               % (starts, w0, w1, s.STEADY))
    open("trend.md", "w").write("\n".join(out) + "\n")
    print("\n".join(out))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4))
    for i, (name, label) in enumerate(names):
        pts = [(float(U), table[(name, U)]["M"], table[(name, U)]["Msd"]) for U in Us
               if (name, U) in table and table[(name, U)]["n"] > 0]
        if not pts:
            continue
        U, M, sd = map(np.array, zip(*pts))
        if name == "dem":
            ax.errorbar(U, M, sd, fmt="ko", ms=7, capsize=3, label=label, zorder=5)
        else:
            ax.errorbar(U, M, sd, fmt="o-", color="C%d" % (i - 1), capsize=3, label=label)
    ax.axhline(1, color="grey", lw=0.5)
    ax.set_xlabel("U (m/s)")
    ax.set_ylabel("mixing index M")
    ax.set_title("\n".join(textwrap.wrap(title, 90)), fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig("M_vs_U.png", dpi=110)


if __name__ == "__main__":
    main()
