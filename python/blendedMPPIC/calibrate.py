#!/usr/bin/env python3
"""Blending-function calibration against a reference at several velocities:

    python3 -m blendedMPPIC.calibrate <prefix> <t0>:<t1> <refDir> <runDir> <conDir> <theta1> <theta2>
    python3 -m blendedMPPIC.calibrate --tutorial "<theta1> <theta2>" <name> ...

The second prints the one of the names whose ramp is theta1 -> theta2
(compared as numbers), if any.

<refDir>/dem-U<U>/ holds the reference's segregation tables, <runDir>/
<name>-U<U>/ the MP-PIC runs (name 'stock', or 'bam-<theta1>-<theta2>' for
BAM with the smoothStep ramp theta1 -> theta2).  Windows: the reference
from its start at U (<refDir>/../window, segregationData.demWindow) to
the end of its table, the runs over t0 <= t <= t1.  Per run
and U: M (± the standard error of five block means) and the rms over the
layers of the difference between its window-averaged jetsam profile and
the reference's.  The rule, fixed before the references were run: the fit
is the ramp with the least layer rms averaged over the velocities that
have a reference (M is a single number of the upper part of the bed; the
profile says where the jetsam is), among the ramps that pass the
constraints A2 and A3 (constraints.py: <conDir>/A2-<name>/, A3-<name>/;
a ramp without one of them does not pass; constraints.pick).
Ramps within TIE of the least go to the one nearest the tutorials' ramp
theta1 -> theta2.  Writes <prefix>.md, <prefix>.dat and <prefix>.png."""
import glob
import os
import re
import sys

import numpy as np

from blendedMPPIC import segregationData as s
from blendedMPPIC import compareRuns as cr
from blendedMPPIC import constraints
from blendedMPPIC.speedAccuracy import blockError


TIE = 0.005


def ramp(n):
    """theta1, theta2 of the variant named bam-<theta1>-<theta2>, else None."""
    m = re.match(r"bam-([0-9.]+)-([0-9.]+)$", n)
    return (float(m.group(1)), float(m.group(2))) if m else None


def rampOf(names, current):
    return next((n for n in names if ramp(n) == current), None)


def main():
    if sys.argv[1:2] == ["--tutorial"] and len(sys.argv) > 2:
        n = rampOf(sys.argv[3:], tuple(map(float, sys.argv[2].split())))
        if n:
            print(n)
        return
    if len(sys.argv) != 8:
        sys.exit(__doc__)
    prefix, window, refDir, runDir, conDir = sys.argv[1:6]
    current = tuple(map(float, sys.argv[6:8]))
    t0, t1 = map(float, window.split(":"))
    refs, refWin = {}, {}
    win = (t0, t1)
    for d in sorted(glob.glob(os.path.join(refDir, "dem-U*"))):
        U = d.rsplit("-U", 1)[1]
        t0ref = s.demWindow(os.path.dirname(os.path.abspath(refDir)), U)
        refs[U] = cr.summarise("DEM", d, t0ref)
        refWin[U] = (t0ref, refs[U]["tEnd"])
    runs, stopped = {}, {}
    for d in sorted(glob.glob(os.path.join(runDir, "*-U*"))):
        if not os.path.isdir(d):
            continue
        name, U = os.path.basename(d).rsplit("-U", 1)
        if U not in refs:
            continue
        try:
            r = cr.summarise(name, d, *win)
        except SystemExit:
            continue
        if r["tEnd"] < win[1] - 0.05 or r["profile"] is None:
            print("%s: got to %.3f s only, left out" % (d, r["tEnd"]))
            stopped.setdefault(name, {})[U] = r["tEnd"]
            continue
        R = refs[U]
        r["se"] = blockError(r["S"], *win)
        r["dM"] = r["M"] - R["M"]
        r["prof"] = cr.profileRms(r, R)
        runs.setdefault(name, {})[U] = r
    Us = sorted(refs, key=float)
    # a run that stopped at every velocity is listed too, as stopped
    names = sorted(set(runs) | set(stopped), key=lambda n: (n != "stock", n))
    full = [n for n in names if all(U in runs.get(n, {}) for U in Us)]
    if not full:
        sys.exit("calibrate.py: no run has every velocity %s" % Us)
    score = {n: np.mean([runs[n][U]["prof"] for U in Us]) for n in full}
    checked = {n: constraints.check(conDir, n) for n in names}
    con = {}
    for n in names:
        for c, r in checked[n].items():
            con.setdefault(c, {})[n] = r
    ok = [n for n in full if n != "stock" and constraints.passesAll(checked[n])]
    best = constraints.pick(score, ok, TIE, lambda n: sum(abs(a - b) for a, b in zip(ramp(n), current)))
    least = min(score[n] for n in ok) if best else None

    out = ["Reference: %s" % ", ".join(
               "DEM at %s m/s over %.3g-%.3g s: M %.3f, profile %s" % (U, refWin[U][0], refWin[U][1], refs[U]["M"],
                   " ".join("%.2f" % x for x in refs[U]["profile"])) for U in Us) +
           "; MP-PIC over %g-%g s." % (t0, t1), "",
           "| run | ramp theta1 -> theta2 | " + " | ".join(
               "U %s: M ± se (dM) | layer rms" % U for U in Us) + " | mean layer rms | " +
           "".join("%s: profile moves (bound) | " % c for c in con),
           "|---|---|" + "---|---|"*len(Us) + "---|" + "---|"*len(con)]
    dat = ["# DEM %s %.5f %.5f %.3g %.3g  (U, M, standard error of five block means, window)"
           % (U, refs[U]["M"], blockError(refs[U]["S"], *refWin[U]), refWin[U][0], refWin[U][1]) for U in Us]
    dat += ["# name theta1 theta2 " + " ".join("M_%s dM_%s rms_%s" % (U, U, U) for U in Us) + " mean_rms"]
    for n in names:
        rp = ramp(n)
        cells = []
        for U in Us:
            r = runs.get(n, {}).get(U)
            if r:
                cells += ["%.3f ± %.3f (%+.3f)" % (r["M"], r["se"], r["dM"]), "%.3f" % r["prof"]]
            elif U in stopped.get(n, {}):
                cells += ["STOPPED at %.2f s" % stopped[n][U], "-"]
            else:
                cells += ["-", "-"]
        mark = " **fit**" if n == best else ""
        checks = [constraints.cell(got[n]) if n in got else "-" for got in con.values()]
        out.append("| %s%s | %s | %s | %s | %s" % (
            n, mark, "%s -> %s" % tuple("%.2f" % x if round(x, 2) == x else "%g" % x for x in rp) if rp else "phi = 0", " | ".join(cells),
            "%.3f" % score[n] if n in score else "-", "".join(c + " | " for c in checks)))
        if n in score:
            dat.append("%s %s %s " % (n, *(("%g" % x for x in rp) if rp else ("nan", "nan"))) +
                       " ".join("%.5f %.5f %.5f" % (runs[n][U]["M"], runs[n][U]["dM"], runs[n][U]["prof"])
                                for U in Us) + " %.5f" % score[n])
    free = min((n for n in full if n != "stock"), key=score.get, default=None)
    among = " among the ramps that pass %s" % " and ".join(con) if con else ""
    if best:
        ties = [n for n in ok if n != best and score[n] <= least + TIE]
        out += ["", "Least mean layer rms%s: **%s** (%.3f; stock %s)%s%s." % (
            among, best, score[best],
            "%.3f" % score["stock"] if "stock" in score else "not run",
            "; within %g of it, %s, so the one nearest %g -> %g" % (TIE, ", ".join(ties), *current) if ties else "",
            "; of all ramps: %s (%.3f)" % (free, score[free]) if free != best else "")]
    else:
        out += ["", "No ramp with every velocity passes%s: no fit; of all ramps the least mean "
                "layer rms is %s (%.3f)." % (among, free, score[free]) if free else "No BAM run has every velocity."]
    open(prefix + ".md", "w").write("\n".join(out) + "\n")
    open(prefix + ".dat", "w").write("\n".join(dat) + "\n")
    print("\n".join(out))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2 + len(Us), figsize=(4.2*(2 + len(Us)), 4))
    # stock, the tutorials' ramp and the fit, each once
    styles = {}
    tutorial = rampOf(runs, current)
    for n, st in (("stock", "C3--s"), (tutorial, "C0-^"), (best, "C2-d")):
        if n in runs:
            styles.setdefault(n, st)
    shown = [(n, st, n + (" (fit)" if n == best else "")) for n, st in styles.items()]
    bams = [n for n in full if ramp(n)]
    x = [np.mean(ramp(n)) for n in bams]
    order = np.argsort(x)
    for k, U in enumerate(Us):
        ax[0].plot(np.array(x)[order], [runs[bams[i]][U]["prof"] for i in order], "o-",
                   color="C%d" % k, label="BAM, U %s m/s: layer rms" % U)
        ax[0].plot(np.array(x)[order], [abs(runs[bams[i]][U]["dM"]) for i in order], "s--",
                   color="C%d" % k, mfc="none", label="|dM|")
        if "stock" in runs and U in runs["stock"]:
            ax[0].axhline(runs["stock"][U]["prof"], color="C%d" % k, lw=0.8, ls=":",
                          label="stock, layer rms")
    ax[0].set_xlabel("ramp centre (theta1 + theta2)/2")
    ax[0].set_ylabel("error against DEM")
    ax[0].set_ylim(bottom=0)
    ax[0].legend(fontsize=7)
    for k, U in enumerate(Us):
        a = ax[1 + k]
        z = (np.arange(len(refs[U]["profile"])) + 0.5)/len(refs[U]["profile"])
        a.plot(refs[U]["profile"], z, "k-o", lw=2, label="DEM")
        for n, st, label in shown:
            if U in runs[n]:
                a.plot(runs[n][U]["profile"], z, st, label=label)
        a.set_title("U %s m/s: DEM %.3g-%.3g s, MP-PIC %g-%g s" % (U, *refWin[U], t0, t1), fontsize=9)
        a.set_xlabel("jetsam fraction")
        a.set_ylabel("layer (bottom 0 to top 1)")
        a.legend(fontsize=7)
    a = ax[-1]
    u = [float(U) for U in Us]
    a.plot(u, [refs[U]["M"] for U in Us], "k-o", lw=2, label="DEM")
    for n, st, label in shown:
        if n in full:
            a.plot(u, [runs[n][U]["M"] for U in Us], st, label=label)
    a.axhline(1, color="0.6", lw=0.5)
    a.set_xlabel("U [m/s]")
    a.set_ylabel("M over each velocity's window")
    a.set_title("M against U on the DEM scene")
    a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(prefix + ".png", dpi=110)


if __name__ == "__main__":
    main()
