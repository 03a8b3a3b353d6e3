#!/usr/bin/env python3
"""The blow-up benchmark's table (validation/blowUps/Allvalidate).

    python3 -m blendedMPPIC.blowUps <runDir> <results.md> <results.dat>

<runDir>/set lists the cases (name|blew up at|end|where); <runDir>/<case>/
<variant> are the runs.  For each: how it ended (the solver's
maxParcelSpeed guard, or another stop, or the end time), the blow-ups
(segregationData.blowups: the cloud's kinetic energy above 1e6 x its median
in a step; the guard stops the run at the first), the largest cell volume
fraction over the run (v1912's 'Max cell volume fraction' of each step),
the theta one parcel adds to a cell of median volume (the case's
granularity: in a coarse mesh with one particle a parcel, a cell one
parcel over close pack is far above it),
M over the second half of the time before the original blow-up
(t_b/2 <= t <= t_b, the window the v1912 run has too) and over the 5 s
after it (t > t_b)."""
import os
import re
import subprocess
import sys

import numpy as np
from blendedMPPIC import foamio
from blendedMPPIC import segregationData as sd

VARIANTS = ["v1912", "wall", "co", "stress", "all", "tutorial"]
LABEL = dict(v1912="v1912 implicit", wall="wallImpulse", co="maxCorrectionCo 0.5",
             stress="boundedHarrisCrighton", all="all three",
             tutorial="the tutorial's")


def parcelTheta(case):
    """The largest volume fraction one parcel adds to a cell of median
    volume: the step by which a cell's theta moves when a parcel enters it"""
    times = sorted((t for t in os.listdir(case)
                    if re.match(r"^[0-9.e+-]+$", t) and float(t) > 0
                    and os.path.isdir(os.path.join(case, t, "lagrangian"))),
                   key=float)
    if not times:
        return None
    if not os.path.isfile(os.path.join(case, "0", "V")):
        subprocess.run("postProcess -func writeCellVolumes -time 0", shell=True,
                       cwd=case, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        V = np.median(foamio.read_internal(os.path.join(case, "0", "V")))
        c = foamio.read_cloud(case, times[0], ("nParticle", "d"))
    except (OSError, ValueError, KeyError):
        return None
    return (c["nParticle"]*np.pi*c["d"]**3/6).max()/V


def lastTime(case):
    t = None
    with open(os.path.join(case, "log.blendedMPPICFoam"), errors="replace") as f:
        for line in f:
            if line.startswith("Time = "):
                t = float(line.split()[2])
    return t


def meanM(case, t0, t1):
    try:
        s = sd.segregation(case)
    except SystemExit:
        return None
    sel = (s[:, 0] >= t0) & (s[:, 0] <= t1)
    if sel.sum() < 2:
        return None
    return s[sel, 2].mean(), s[sel, 2].std()


def fmtM(m):
    return "–" if m is None else "%.3f ± %.3f" % m


def main():
    run, md, dat = sys.argv[1:4]
    rows, lines = [], []
    total = dict((v, [0, 0, 0.0]) for v in VARIANTS)   # runs, blow-ups, max theta
    for entry in open(os.path.join(run, "set")):
        name, tb, end, where = entry.rstrip("\n").split("|")
        tb, end = float(tb), float(end)
        for v in VARIANTS:
            c = os.path.join(run, name, v)
            if not os.path.isfile(os.path.join(c, "log.blendedMPPICFoam")):
                continue
            b = sd.blowups(c)
            guard = sd.stoppedByGuard(c)
            t = lastTime(c)
            why = None if sd.ended(c) else sd.failure(c, "log.blendedMPPICFoam")
            if sd.ended(c):
                how = "ran to %.4g s" % t
            elif why:
                how = "**%s** at %.4g s" % (why, t)
            else:
                how = "running (at %.4g s)" % t
            # a failure counts as a blow-up even where the energy did not
            # jump first (a floating point exception in the stress solve)
            nb = max(len(b), 1 if why else 0)
            th = sd.maxTheta(c)
            before = meanM(c, tb/2, tb)
            after = meanM(c, tb + 1e-9, end)
            if sd.ended(c) or why:     # the summary counts finished runs only
                total[v][0] += 1
                total[v][1] += nb
                total[v][2] = max(total[v][2], th)
            lines.append("| %s | %s | %s | %d | %.3f | %s | %s |" % (
                name, LABEL[v], how, nb, th, fmtM(before), fmtM(after)))
            rows.append("%s %s %d %d %.6g %.6g %s %s" % (
                name, v, int(sd.ended(c)), nb, th, t,
                "nan" if before is None else "%.6g" % before[0],
                "nan" if after is None else "%.6g" % after[0]))
    with open(md, "w") as f:
        f.write("# Blow-up benchmark: v1912's implicit contact correction against boundedImplicit\n\n")
        f.write("Each run that blew up in validation, run again to 5 s past the time it blew up "
                "(`validation/blowUps/Allvalidate`; table by `python/blendedMPPIC/blowUps.py`). "
                "Blow-ups: steps where the cloud's kinetic energy jumped above 10⁶ × its median, "
                "or a stop: the solver's `maxParcelSpeed` guard, or a floating point exception "
                "(in the contact stress's volume-fraction solve). Max θ: the largest cell "
                "volume fraction of any step (v1912's log). M before: over t_b/2 ≤ t ≤ t_b, t_b the "
                "original blow-up time; M after: over t > t_b.\n\n")
        f.write("| case | contact correction | outcome | blow-ups | max θ | M before t_b | M after t_b |\n")
        f.write("|---|---|---|---|---|---|---|\n")
        f.write("\n".join(lines) + "\n\n")
        f.write("| contact correction | runs (finished) | blow-ups | max θ over the runs |\n|---|---|---|---|\n")
        for v in VARIANTS:
            if total[v][0]:
                f.write("| %s | %d | %d | %.3f |\n" % (LABEL[v], total[v][0], total[v][1], total[v][2]))
        f.write("\nCases (where each blew up before):\n\n")
        for entry in open(os.path.join(run, "set")):
            name, tb, end, where = entry.rstrip("\n").split("|")
            if os.path.isdir(os.path.join(run, name)):
                pt = None
                for v in VARIANTS:
                    c = os.path.join(run, name, v)
                    if os.path.isdir(c):
                        pt = parcelTheta(c)
                        if pt is not None:
                            break
                f.write("- `%s`: blew up at %s s in `validation/%s`; run to %g s%s.\n"
                        % (name, tb, where, float(end),
                           "" if pt is None else "; one parcel adds up to %.3f to a cell's θ" % pt))
    with open(dat, "w") as f:
        f.write("# case variant ended blowUps maxTheta lastTime Mbefore Mafter\n")
        f.write("\n".join(rows) + "\n")
    print(open(md).read())


if __name__ == "__main__":
    main()
