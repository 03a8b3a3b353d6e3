"""The contact correction at a wall (validation/wallCorrection): how fast
the parcels move in the bed's wall cells with boundedImplicit's wallImpulse
on and absorb, and the verdict of the rule in doc/findings.md ('The
correction at a wall'), written before the runs.

    python3 -m blendedMPPIC.wallCells RUNDIR OUT.md

RUNDIR holds <case>-on and <case>-absorb for A2, A2seed2-4, scene3 and
scene2."""
import os
import re
import sys

import numpy as np

from blendedMPPIC import budget, foamio, segregationData as s, slipStats

# case: (title, window start, end)
CASES = (("scene3", "scene 3, glassIron at 0.25 m/s", 2.0, 4.0),
         ("scene2", "scene 2, NETLbidisperse at 2.0 m/s", 1.0, 3.0))
BED = 0.3


def wallCells(case):
    """The cells with a face on a patch of type wall (constant/polyMesh)."""
    mesh = os.path.join(case, "constant", "polyMesh")
    text = open(os.path.join(mesh, "boundary")).read()
    owner = foamio.read_list(os.path.join(mesh, "owner")).astype(int)
    cells = set()
    for name, body in re.findall(r"(\w+)\s*\{([^}]*)\}", text):
        kind = re.search(r"\btype\s+(\w+);", body)
        if kind and kind.group(1) == "wall":
            n = int(re.search(r"nFaces\s+(\d+);", body).group(1))
            start = int(re.search(r"startFace\s+(\d+);", body).group(1))
            cells.update(owner[start:start + n].tolist())
    if not cells:
        raise SystemExit("%s: no wall patch" % case)
    return np.array(sorted(cells))


def speeds(case, t0, t1):
    """At each write in [t0, t1], the rms parcel speed in the bed's wall
    cells and in its other cells (bed: theta >= BED): two arrays."""
    wall = wallCells(case)
    wallRms, coreRms = [], []
    for t in foamio.cloud_times(case, t0, t1):
        theta = 1 - foamio.read_internal(os.path.join(case, t, "alpha.air"))
        U = foamio.read_cloud(case, t, ("U",))["U"]
        _, cell = slipStats.positions(case, t, "kinematicCloud")
        if len(cell) != len(U):
            raise SystemExit("%s/%s: %d positions, %d velocities" % (case, t, len(cell), len(U)))
        bed = theta[cell] >= BED
        atWall = np.isin(cell, wall)
        speed2 = (U**2).sum(axis=1)
        wallRms.append(np.sqrt(speed2[bed & atWall].mean()))
        coreRms.append(np.sqrt(speed2[bed & ~atWall].mean()))
    if len(wallRms) < 3:
        raise SystemExit("%s: %d writes in [%g, %g], fewer than 3" % (case, len(wallRms), t0, t1))
    return np.array(wallRms), np.array(coreRms)


def meanSe(x):
    return x.mean(), x.std(ddof=1)/np.sqrt(len(x))


def main():
    if len(sys.argv) != 3:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        sys.exit(2)
    top, out = sys.argv[1:]
    lines = ["# The contact correction at a wall: wallImpulse on against absorb", "",
             "The rule: `doc/findings.md`, 'The correction at a wall', written before "
             "these runs. Runs and this table: `validation/wallCorrection/Allvalidate` "
             "(python/blendedMPPIC/wallCells.py). BAM on the tutorials' settings; "
             "wall cells: the bed's cells (theta >= 0.3) with a face on a wall patch; "
             "speeds: rms over their parcels at each write of the window, the mean over "
             "the writes ± its standard error; forces over the buoyant weight W "
             "(`momentumBudget`): dp the pressure drop, walls the side walls' rebounds "
             "in the track and in the correction move (`.corr`).", ""]
    stopped = []
    lines += ["| case | wallImpulse | writes | wall cells [m/s] | other bed cells [m/s] | "
              "M | dp | walls | walls.corr | bottom.corr |", "|---|---|---|---|---|---|---|---|---|---|"]
    calmer = {}
    for name, title, t0, t1 in CASES:
        rows = {}
        for w in ("on", "absorb"):
            c = os.path.join(top, "%s-%s" % (name, w))
            if not s.ended(c):
                stopped.append(c)
                lines.append("| %s | %s | did not end |  |  |  |  |  |  |  |" % (title, w))
                continue
            wall, core = speeds(c, t0, t1)
            b = budget.window(c, t0, t1)
            wallNames = [k for k in b if k in ("walls", "frontAndBack")]
            track = sum(b[k][0] for k in wallNames)
            corr = sum(b[k + ".corr"][0] for k in wallNames)
            m = s.blockMean(c, t0, t1)
            rows[w] = wall
            lines.append("| %s | %s | %d | %.4f ± %.4f | %.4f ± %.4f | %.3f | %.3f | %.4f | %.1e | %.1e |"
                         % (title, w, len(wall), *meanSe(wall), *meanSe(core), m[0],
                            b["dp"][0], track, corr, b["bottom.corr"][0]))
        if len(rows) == 2:
            d = rows["on"].mean() - rows["absorb"].mean()
            se = np.hypot(meanSe(rows["on"])[1], meanSe(rows["absorb"])[1])
            calmer[title] = (d >= 2*se, d, se)
    lines.append("")
    a2 = {}
    for w in ("on", "absorb"):
        c = os.path.join(top, "A2-%s" % w)
        if not s.ended(c):
            stopped.append(c)
            continue
        a2[w] = s.drift(c, 0.0, 1.0)
    lines.append("A2 (packedColumn, mixed, 0–1 s), how far the layer profile moves: %s."
                 % "; ".join("%s %.3f (bound %.3f)" % (w, r["drift"], r["tol"])
                             for w, r in a2.items()))
    lines.append("")
    seeds = []
    for seed in (2, 3, 4):
        got = []
        for w in ("on", "absorb"):
            c = os.path.join(top, "A2seed%d-%s" % (seed, w))
            if s.ended(c):
                r = s.drift(c, 0.0, 1.0)
                got.append("%s %.3f (highest bed %.3f m)" % (w, r["drift"], r["Hmax"]))
        if got:
            seeds.append("seed %d: %s" % (seed, ", ".join(got)))
    if seeds:
        lines.append("The same from other beds (`bed mixed SEED`; not a criterion, the scatter "
                     "of that drift from run to run; the tutorial's seed 1: %s): %s."
                     % (", ".join("%s highest bed %.3f m" % (w, r["Hmax"]) for w, r in a2.items()),
                        "; ".join(seeds)))
        lines.append("")
    okA = len(a2) == 2 and a2["absorb"]["drift"] <= a2["absorb"]["tol"]
    okB = len(calmer) == len(CASES) and all(v[0] for v in calmer.values())
    okC = not stopped
    lines.append("**Verdict by the rule.** (a) A2 with absorb within its bound: %s. "
                 "(b) wall cells calmer with absorb by at least 2 standard errors: %s. "
                 "(c) no run stopped: %s%s."
                 % ("yes" if okA else "**no**",
                    "; ".join("%s: %s (on − absorb %+.4f ± %.4f m/s)"
                              % (t, "yes" if v[0] else "**no**", v[1], v[2])
                              for t, v in calmer.items()),
                    "yes" if okC else "**no**",
                    "" if okC else " (%s)" % ", ".join(os.path.relpath(c) for c in stopped)))
    lines.append("")
    lines.append("**absorb becomes the default** (with the next rerun of `validation/`)."
                 if okA and okB and okC else
                 "**wallImpulse stays on** (absorb is selectable).")
    open(out, "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
