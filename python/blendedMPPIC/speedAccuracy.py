#!/usr/bin/env python3
"""Speed against accuracy of MP-PIC runs of one scene:

    python3 -m blendedMPPIC.speedAccuracy <prefix> <t0>[:<t1>] <title> <refLabel>=<ref> [finest=<name>] <case>/ ...

Each case's settings are read from the case itself (cells of blockMeshDict,
nParticle of each bed type, deltaT, packing model, BAM scheme and inner
model) and its cost from its solver log (ExecutionTime, CPU s, and ClockTime
at the last step up to t1).  Over t0 <= t <= t1: M, its standard error (the spread of five
block means: rows a few ms apart are not independent), and the layer
profile; the errors against the reference are dM = M - M_ref and the rms
over the layers of the profile difference.  A run is on the Pareto front
when no other run is both cheaper and closer in that error.  With
finest=<name> (one of the cases), the errors against that run are given too:
where the reference is another model (DEM), they separate the discretisation
error of MP-PIC from its model error.
Writes <prefix>.md (table), <prefix>.dat (the numbers) and <prefix>.png
(error against CPU time, both errors, the front drawn)."""
import glob
import os
import re
import sys

import numpy as np

from blendedMPPIC import compareRuns as cr
from blendedMPPIC import segregationData


def read(path):
    with open(path) as f:
        return f.read()


def settings(case):
    """cells, particles per parcel of each type, dt, packing, from the case"""
    bm = read(os.path.join(case, "system", "blockMeshDict"))
    cells = "x".join(re.search(r"hex\s*\([^)]*\)\s*\(([^)]*)\)", bm).group(1).split())
    cp = read(os.path.join(case, "constant", "kinematicCloudProperties"))
    ppp = "/".join(re.findall(r"nParticle\s+([0-9.eE+-]+);", cp))
    dt = float(re.search(r"^deltaT\s+([^;]+);", read(os.path.join(case, "system", "controlDict")),
                         re.M).group(1))
    # the packingModel of subModels, then BAM's scheme and inner model
    top = re.search(r"^\s*packingModel\s+(\w+);", cp, re.M).group(1)
    if top == "blendedAcceleration":
        bam = cp[cp.index("blendedAccelerationCoeffs"):]
        scheme = re.search(r"scheme\s+(\w+);", bam).group(1)
        inner = re.search(r"packingModel\s+(\w+);", bam).group(1)
        packing = "BAM %s on %s" % (scheme, inner)
    else:
        packing = "stock %s" % top
    return dict(cells=cells, ppp=ppp, dt=dt, packing=packing)


def cost(case, t1=float("inf")):
    """CPU and wall time at the last step with time <= t1 (a run that went
    past the window is charged up to its end), and whether the run ended
    or got to t1"""
    logs = glob.glob(os.path.join(case, "log.blendedMPPICFoam"))
    if not logs:
        return np.nan, np.nan, False
    text = read(logs[0])
    cpu = wall = np.nan
    t = 0.0
    for m in re.finditer(r"^Time = (\S+)$|^ExecutionTime = (\S+) s\s+ClockTime = (\S+) s", text, re.M):
        if m.group(1):
            t = float(m.group(1))
            if t > t1 + 1e-9:
                return cpu, wall, True
        else:
            cpu, wall = float(m.group(2)), float(m.group(3))
    return cpu, wall, re.search(r"^End", text, re.M) is not None


def parcelsFromLog(case):
    """the parcels the bed injection reports, for a run without a table row"""
    logs = glob.glob(os.path.join(case, "log.blendedMPPICFoam"))
    m = re.search(r"bed of (\d+) parcels", read(logs[0])) if logs else None
    return int(m.group(1)) if m else 0


def blockError(S, t0, t1, n=5):
    w = (S[:, 0] >= t0) & (S[:, 0] <= t1 + 1e-9)
    M = S[w, 2]
    if len(M) < 2*n:
        return np.nan
    return segregationData.block_mean(M, n)[1]


def front(xs, ys):
    """indices not dominated (cheaper-or-equal and closer-or-equal, one strictly)"""
    idx = []
    for i in range(len(xs)):
        if not any((xs[j] <= xs[i] and ys[j] <= ys[i]) and (xs[j] < xs[i] or ys[j] < ys[i])
                   for j in range(len(xs))):
            idx.append(i)
    return sorted(idx, key=lambda i: xs[i])


def main():
    prefix, window, title, ref = sys.argv[1:5]
    finest = [a.split("=", 1)[1] for a in sys.argv[5:] if a.startswith("finest=")]
    cases = [c.rstrip("/") for c in sys.argv[5:] if not c.startswith("finest=")]
    t0, t1 = (list(map(float, window.split(":"))) + [float("inf")])[:2]
    refLabel, refCase = ref.split("=", 1)
    R = cr.summarise(refLabel, refCase, t0, t1)
    R["se"] = blockError(R["S"], t0, t1)
    runs = []
    for c in cases:
        name = os.path.basename(c)
        try:
            r = cr.summarise(name, c, t0, t1)
        except SystemExit:
            # stopped before its first table row
            r = dict(label=name, case=c, S=np.full((1, 10), np.nan), tEnd=0.0, M=np.nan,
                     Msd=np.nan, H=np.nan, profile=None, n=0, conserved=False)
        r.update(settings(c))
        r["cpu"], r["wall"], r["ended"] = cost(c, t1)
        r["se"] = blockError(r["S"], t0, t1)
        r["parcels"] = int(np.nan_to_num(r["S"][0, 4::3]).sum()) or parcelsFromLog(c)
        r["dM"] = r["M"] - R["M"]
        r["prof"] = np.sqrt(np.mean((r["profile"] - R["profile"])**2)) \
            if r["profile"] is not None and len(r["profile"]) == len(R["profile"]) else np.nan
        runs.append(r)
    # the front of the runs that got to t1, the reference itself not among them
    F = next((r for r in runs if finest and r["label"] == finest[0]), None)
    for r in runs:
        r["dMf"] = r["M"] - F["M"] if F else np.nan
        r["proff"] = np.sqrt(np.mean((r["profile"] - F["profile"])**2)) \
            if F and r["profile"] is not None else np.nan
    ok = [i for i, r in enumerate(runs) if r["ended"]
          and os.path.realpath(r["case"]) != os.path.realpath(refCase)]
    fM = set(ok[i] for i in front([runs[k]["cpu"] for k in ok], [abs(runs[k]["dM"]) for k in ok]))
    fP = set(ok[i] for i in front([runs[k]["cpu"] for k in ok], [runs[k]["prof"] for k in ok]))

    out = ["Reference: %s, M %.3f ± %.3f (standard error of five block means over %g-%g s),"
           " layer profile %s." % (refLabel, R["M"], R["se"], t0, R["tEnd"] if not np.isfinite(t1) else t1,
                                   " ".join("%.2f" % x for x in R["profile"])), "",
           "| run | cells | particles per parcel | parcels | dt [s] | packing | CPU [s] | wall [s] |"
           " M ± se | dM | layer rms | front (M, layers) |" +
           (" dM, layer rms against %s |" % finest[0] if F else ""),
           "|---|---|---|---|---|---|---|---|---|---|---|---|" + ("---|" if F else "")]
    for i, r in enumerate(runs):
        status = "" if r["ended"] else " (STOPPED at %.2f s)" % r["tEnd"]
        out.append("| %s%s | %s | %s | %d | %g | %s | %.0f | %.0f | %.3f ± %.3f | %+.3f | %.3f | %s |" % (
            r["label"], status, r["cells"], r["ppp"], r["parcels"], r["dt"], r["packing"],
            r["cpu"], r["wall"], r["M"], r["se"], r["dM"], r["prof"],
            ", ".join(k for k, f in (("M", fM), ("layers", fP)) if i in f) or "-") +
            (" %+.3f, %.3f |" % (r["dMf"], r["proff"]) if F else ""))
    open(prefix + ".md", "w").write("\n".join(out) + "\n")
    print("\n".join(out))
    with open(prefix + ".dat", "w") as f:
        f.write("# run cells ppp parcels dt cpu wall M seM dM layerRms dMfinest layerRmsFinest"
                " (reference %s: M %.6g se %.3g; finest %s)\n"
                % (refLabel.replace(" ", "_"), R["M"], R["se"], finest[0] if F else "-"))
        for r in runs:
            f.write("%s %s %s %d %g %.1f %.1f %.6g %.3g %.6g %.6g %.6g %.6g\n" % (
                r["label"], r["cells"], r["ppp"], r["parcels"], r["dt"], r["cpu"], r["wall"],
                r["M"], r["se"], r["dM"], r["prof"], r["dMf"], r["proff"]))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4.2))
    for a, key, f, lab in ((ax[0], "dM", fM, "|M - M_ref|"), (ax[1], "prof", fP, "layer profile rms error")):
        for i, r in enumerate(runs):
            if i not in ok:
                continue
            y = abs(r[key])
            mk = "o" if r["packing"].startswith("BAM") else "s"
            col = "C0" if r["packing"].startswith("BAM") else "C3"
            a.plot(r["cpu"], y, mk, color=col, ms=6)
            a.annotate(r["label"], (r["cpu"], y), fontsize=7, xytext=(4, 3), textcoords="offset points")
            if F:
                a.plot(r["cpu"], abs(r[key + "f" if key == "dM" else "proff"]), mk, mfc="none",
                       color=col, ms=6)
        fr = sorted(f, key=lambda i: runs[i]["cpu"])
        if fr:
            a.step([runs[i]["cpu"] for i in fr], [abs(runs[i][key]) for i in fr], where="post",
                   color="0.5", lw=0.8, label="Pareto front")
        if key == "dM" and np.isfinite(R["se"]):
            a.axhline(2*R["se"], color="0.6", ls="--", lw=0.8, label="2 x reference's standard error")
        a.set_xscale("log")
        a.set_xlabel("CPU time [s]")
        a.set_ylabel(lab)
        a.set_ylim(bottom=0)
        a.plot([], [], "o", color="C0", label="BAM")
        a.plot([], [], "s", color="C3", label="stock")
        if F:
            a.plot([], [], "o", mfc="none", color="0.3", label="against %s (open)" % finest[0])
        a.legend(fontsize=7, loc="center left")
    fig.suptitle(title + " (window %g-%g s)" % (t0, t1), fontsize=10)
    fig.tight_layout()
    fig.savefig(prefix + ".png", dpi=110)


if __name__ == "__main__":
    main()
