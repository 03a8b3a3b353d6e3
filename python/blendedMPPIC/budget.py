"""Read the momentumBudget cloud function object's table (postProcessing/
lagrangian/<cloud>/<name>/<t0>/budget.dat, or a folder holding
budget.dat): where a bed's buoyant weight W goes, the upward forces on the
particles over W, means over the table's rows.  Restarts add a folder per start time; the rows are joined in time
order, a later start replacing the rows it repeats.

    python3 -m blendedMPPIC.budget CASE [T0 [T1]] [--name momentumBudget]

prints each column's mean over T0 < t <= T1 with its standard error (from
the means of 10 blocks of the window, which the bed's bubbling correlates
over tenths of a second).

    python3 -m blendedMPPIC.budget --md OUT.md T0 T1 "LABEL=CASE" ...

writes a markdown table, a row a case: dp, gas, each patch and contact,
means over the window with dp's standard error; --png OUT.png the same
as stacked bars (who carries the weight).

    python3 -m blendedMPPIC.budget --writes CASE T0 T1 [--rhoc R]

a case with no momentumBudget (the CFD-DEM's): the bed's pressure drop over
W/A from its writes in T0 <= t <= T1, through the patchAverage(name=bottom,p)
and patchAverage(name=top,p) tables of postProcess (etc/caseFunctions
asciiWrites makes them).
"""
import argparse

import numpy as np

from blendedMPPIC import segregationData


def read(case, name="momentumBudget", cloud="kinematicCloud"):
    """Column names and rows (Time first), from a case or from a folder
    holding budget.dat (validation data)."""
    files = segregationData.table_files(case, "budget.dat", cloud, name)
    names = next(l[1:].split() for l in open(files[0]) if l.startswith("# Time"))
    return names, segregationData.read_table(case, "budget.dat", cloud, name)


def rows(case, t0=0.0, t1=np.inf, name="momentumBudget", blocks=10):
    """{column: its rows over t0 < t <= t1} (Time left out), at least blocks
    rows: for what the means of window do not give, such as a difference of
    two columns row by row (dp - gas, the gas side's residual)."""
    names, a = read(case, name)
    w = (a[:, 0] > t0) & (a[:, 0] <= t1 + 1e-9)
    if w.sum() < blocks:
        raise SystemExit("%s: %d rows in (%g, %g], fewer than %d"
                         % (case, w.sum(), t0, t1, blocks))
    return {n: a[w, i] for i, n in enumerate(names[1:], 1)}


def window(case, t0=0.0, t1=np.inf, name="momentumBudget", blocks=10):
    """{column: (mean, standard error)} over t0 < t <= t1."""
    return {n: segregationData.block_mean(x, blocks)
            for n, x in rows(case, t0, t1, name, blocks).items()}


def markdown(cases, t0, t1, title=""):
    """A table of the budgets of [(label, case)] over (t0, t1]."""
    wins = [(label, window(case, t0, t1)) for label, case in cases]
    cols = ["dp", "gas", "accel", "contact"]
    for _, b in wins:
        cols += [k for k, (m, _) in b.items()
                 if k not in cols and k != "W" and abs(m) >= 0.0005]
    lines = [title, ""] if title else []
    lines += ["| case | " + " | ".join(cols) + " |",
              "|---|" + "---|"*len(cols)]
    for label, b in wins:
        cells = []
        for k in cols:
            m, e = b.get(k, (0.0, 0.0))
            cells.append("%.3f ± %.3f" % (m, e) if k == "dp" else "%.3f" % m)
        lines.append("| %s | %s |" % (label, " | ".join(cells)))
    return "\n".join(lines) + "\n"


def bars(cases, t0, t1, out, title=""):
    """Stacked bars of who carries W: the gas (dp), each patch, contact."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    wins = [(label, window(case, t0, t1)) for label, case in cases]
    parts = ["dp", "contact"]
    for _, b in wins:
        parts += [k for k, (m, _) in b.items() if k not in parts + ["W", "gas", "accel"]
                  and abs(m) >= 0.005]
    fig, ax = plt.subplots(figsize=(3.0 + 0.6*len(wins), 4.2))
    x = np.arange(len(wins))
    lo, hi = np.zeros(len(wins)), np.zeros(len(wins))
    for k in parts:
        v = np.array([b.get(k, (0.0, 0.0))[0] for _, b in wins])
        base = np.where(v >= 0, hi, lo)
        ax.bar(x, v, 0.7, bottom=base, label={"dp": "gas (pressure drop)",
               "contact": "contact correction"}.get(k, k + " rebounds"))
        hi += np.where(v >= 0, v, 0)
        lo += np.where(v < 0, v, 0)
    ax.axhline(1, color="k", lw=0.8)
    ax.set_xticks(x)
    ax.set_xticklabels([label for label, _ in wins], rotation=45, ha="right", fontsize=8)
    ax.set_ylabel("upward force / buoyant weight")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def pressure_drop(case, t0, t1, rhoc=1.2, g=9.81, blocks=5):
    """The bed's pressure drop from its writes in t0 <= t <= t1, gas head
    off (the mesh's height), over its buoyant weight per area W/A (the
    particles of the last write in the window): (W/A in Pa, mean, standard
    error of the means of blocks, writes).  p is kinematic (DPMFoam's)."""
    import os
    from blendedMPPIC import foamio
    tb, pb, A = foamio.surface_field_value(case, "patchAverage(name=bottom,p)")
    tt, pt, _ = foamio.surface_field_value(case, "patchAverage(name=top,p)")
    if not np.array_equal(tb, tt):
        raise SystemExit("%s: bottom and top p written at other times" % case)
    w = (tb >= t0 - 1e-9) & (tb <= t1 + 1e-9)
    if w.sum() < blocks:
        raise SystemExit("%s: %d writes in [%g, %g], fewer than %d"
                         % (case, w.sum(), t0, t1, blocks))
    c = foamio.read_cloud(case, foamio.cloud_times(case, t0, t1)[-1], ("nParticle", "d", "rho"))
    W = (c["mass"]*g*(1 - rhoc/c["rho"])).sum()/A
    z = foamio.read_list(os.path.join(case, "constant", "polyMesh", "points"))[:, 2]
    dp = (rhoc*(pb[w] - pt[w]) - rhoc*g*(z.max() - z.min()))/W
    return (W,) + segregationData.block_mean(dp, blocks) + (int(w.sum()),)


def main():
    import sys
    if len(sys.argv) > 1 and sys.argv[1] == "--writes":
        ap = argparse.ArgumentParser(prog="budget --writes")
        ap.add_argument("case")
        ap.add_argument("t0", type=float)
        ap.add_argument("t1", type=float)
        ap.add_argument("--rhoc", type=float, default=1.2)
        a = ap.parse_args(sys.argv[2:])
        W, m, e, n = pressure_drop(a.case, a.t0, a.t1, a.rhoc)
        print("The bed's pressure drop, gas head off, over its buoyant weight"
              " W/A = %.1f Pa: %.3f +- %.3f (%d writes, %g-%g s, standard"
              " error of 5 block means)." % (W, m, e, n, a.t0, a.t1))
        return
    if len(sys.argv) > 1 and sys.argv[1] in ("--md", "--png"):
        out, t0, t1 = sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
        cases = [a.split("=", 1) for a in sys.argv[5:]]
        if sys.argv[1] == "--png":
            bars(cases, t0, t1, out)
            return
        with open(out, "w") as f:
            f.write(markdown(cases, t0, t1))
        return
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("case")
    ap.add_argument("t0", nargs="?", type=float, default=0.0)
    ap.add_argument("t1", nargs="?", type=float, default=np.inf)
    ap.add_argument("--name", default="momentumBudget")
    a = ap.parse_args()
    for n, (m, e) in window(a.case, a.t0, a.t1, a.name).items():
        if n == "W" or abs(m) > 5e-4 or n in ("dp", "gas", "accel", "contact"):
            print("%-18s %10.4f +- %.4f" % (n, m, e))


if __name__ == "__main__":
    main()
