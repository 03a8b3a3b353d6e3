#!/usr/bin/env python3
"""Velocity sweep of a binary bed, stock against BAM: time-averaged mixing
index and layer profile over a steady window, from the runs of
validation/lib/sweepRun (run/<model>_U<U>/).

    python3 -m blendedMPPIC.sweep <runDir> <t0> <title> [label=U_mf ...] [ref:<label>=<U>:<M>[:<err>] ...] [dem:<DEM dir>]
    python3 -m blendedMPPIC.sweep -table <results.dat> <title> [label=U_mf ...] [ref:...] [dem:...]


Writes results.dat (U, model, mean M, its standard deviation over the
window, rows, end time, the trend dM/dt over the window, mean of each
layer), results.md (the same as a
table) and the plots M_vs_U.png, M_vs_t.png, layers.png here (the current
folder).  U_mf values are drawn as labelled vertical lines, reference
values of M (e.g. a CFD-DEM run, with its own window) as black points;
the layer profiles of a DEM folder's tables (<DEM dir>/data/dem-U<U>, each
over its window, segregationData.demWindow) as black lines on layers.png
at the U that have them.
-table: only M_vs_U.png and layers.png, drawn again from a committed
results.dat (its runs need not be there).
Only the runs of the models bam, stock and mppic count (run/ may hold others).  Runs still
changing over the window show as a large standard deviation and in dM/dt:
see M_vs_t.png before reading M_vs_U.png as steady.  Blow-ups of a run
(segregationData.blowups) are listed under the table."""
import glob
import os
import re
import sys

import numpy as np

from blendedMPPIC import segregationData as s


def runs(run_dir):
    out = []
    for d in sorted(glob.glob(os.path.join(run_dir, "*_U*"))):
        m = re.match(r"(.+)_U([0-9.]+)$", os.path.basename(d))
        if m:
            out.append((m.group(1), float(m.group(2)), d))
    return out


def marks(args):
    """The U_mf lines (label=U) and the reference points (ref:label=U:M[:err]);
    dem:<dir> entries are demProfiles'."""
    umf = [(x.split("=")[0], float(x.split("=")[-1])) for x in args
           if not x.startswith(("ref:", "dem:"))]
    refs = []
    for x in args:
        if x.startswith("ref:"):
            label, v = x[4:].split("=", 1)
            v = [float(y) for y in v.split(":")]
            refs.append((label, v[0], v[1], v[2] if len(v) > 2 else 0.0))
    return umf, refs


def demProfiles(args):
    """{U: profile} of the DEM folders named dem:<dir>, each over its window."""
    out = {}
    for x in args:
        if x.startswith("dem:"):
            for U, d, t0 in s.demTables(x[4:]):
                L = s.layers(d)
                out[U] = L[L[:, 0] >= t0 - 1e-9, 2:].mean(axis=0)
    return out


NAMES = {"bam": "BAM", "stock": "stock packing, same formulation",
         "mppic": "Debian's MPPICFoam"}


def plotMvsU(rows, t0, title, umf, refs):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    models = sorted(set(r["model"] for r in rows))
    colour = {m: {"bam": "C0", "stock": "C3", "mppic": "C2"}.get(m, "C1") for m in models}
    fig, ax = plt.subplots(figsize=(8, 4))
    for m in models:
        R = [r for r in rows if r["model"] == m]
        ax.errorbar([r["U"] for r in R], [r["M"] for r in R],
                    yerr=[r["sd"] for r in R], marker="o", capsize=3,
                    color=colour[m], label=NAMES.get(m, m))
    # one marker and one legend entry a reference (its points at several U)
    kind = {}
    for label, u, M, err in refs:
        new = label not in kind
        k = kind.setdefault(label, len(kind))
        ax.errorbar([u], [M], yerr=[err], marker="sDv^"[k % 4], color="k", ls="none",
                    capsize=3, label=label if new else None)
    for label, u in umf:
        ax.axvline(u, color="grey", ls=":", lw=1)
        ax.text(u, 0.02, " U_mf %s" % label, rotation=90, fontsize=7,
                color="grey", va="bottom")
    ax.set_xlabel("U (m/s)")
    ax.set_ylabel("M, mean over t ≥ %g s" % t0)
    # room for every point and its bar (M above 1: the jetsam up)
    ax.set_ylim(0, max([1.15] + [r["M"] + r["sd"] + 0.05 for r in rows]))
    ax.grid(alpha=0.3)
    # outside the axes: inside it hid the U_mf labels at the bottom
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1))
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    fig.savefig("M_vs_U.png", dpi=110)
    plt.close(fig)
    return colour


def panelsByU(rows, width, height):
    """The U of the rows, in order, and a figure of one panel (width x
    height inches) a U, sharing y."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    Us = sorted(set(r["U"] for r in rows))
    fig, axes = plt.subplots(1, len(Us), figsize=(max(width*len(Us), 6), height),
                             sharey=True, squeeze=False)
    return Us, fig, axes


def plotLayers(rows, t0, title, colour, dem):
    """layers.png: each run's window-averaged jetsam profile, a panel a U,
    the DEM's (dem: {U: profile}) in black where it has that U."""
    import matplotlib.pyplot as plt
    Us, fig, axes = panelsByU(rows, 3.2, 3.6)
    for ax, U in zip(axes[0], Us):
        for r in rows:
            if r["U"] == U:
                k = len(r["prof"])
                z = (np.arange(k) + 0.5)/k
                ax.plot(r["prof"], z, marker="o", color=colour[r["model"]],
                        label=NAMES.get(r["model"], r["model"]))
        if U in dem:
            k = len(dem[U])
            ax.plot(dem[U], (np.arange(k) + 0.5)/k, "k--", marker="s", ms=4,
                    label="CFD-DEM (its box, its window)")
        ax.axvline(0.5, color="grey", ls=":", lw=1)
        ax.set_xlim(0, 1)
        ax.set_title("U = %g m/s" % U, fontsize=9)
        ax.set_xlabel("jetsam fraction")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("height / H")
    # one legend for all panels, below them: inside, it hid the profiles
    handles = {}
    for ax in axes[0]:
        for h, l in zip(*ax.get_legend_handles_labels()):
            handles.setdefault(l, h)
    fig.legend(list(handles.values()), list(handles), loc="lower center",
               ncol=len(handles), fontsize=8)
    fig.suptitle(title + " (mean over t ≥ %g s)" % t0, fontsize=9)
    fig.tight_layout(rect=(0, 0.08, 1, 1))
    fig.savefig("layers.png", dpi=110)
    plt.close(fig)


def readTable(path):
    """The window start t0 and the rows of a results.dat that main wrote:
    dicts of U, model, M, sd and prof (the window-averaged profile), in
    model and U order."""
    t0 = float(re.search(r"window t >= (\S+) s", open(path).readline()).group(1))
    rows = [dict(U=float(d[0]), model=d[1], M=float(d[2]), sd=float(d[3]),
                 prof=np.array(list(map(float, d[7:]))))
            for d in (l.split() for l in open(path) if not l.startswith("#"))]
    return t0, sorted(rows, key=lambda r: (r["model"], r["U"]))


def fromTable(path, title, args):
    """M_vs_U.png and layers.png again from a results.dat"""
    t0, rows = readTable(path)
    colour = plotMvsU(rows, t0, title, *marks(args))
    plotLayers(rows, t0, title, colour, demProfiles(args))


def main():
    if sys.argv[1] == "-table":
        fromTable(sys.argv[2], sys.argv[3], sys.argv[4:])
        return
    run_dir, t0, title = sys.argv[1], float(sys.argv[2]), sys.argv[3]
    umf, refs = marks(sys.argv[4:])
    rows, early = [], []
    for model, U, d in runs(run_dir):
        if model not in ("bam", "stock", "mppic"):
            continue
        try:
            S = s.segregation(d)
            L = s.layers(d)
        except SystemExit:
            continue
        w = S[:, 0] >= t0
        wl = L[:, 0] >= t0
        if not w.any():
            early.append((model, U, d, S[-1, 0]))
            continue
        # The trend over the window (least squares): a run still
        # separating or re-mixing shows here, not in the mean
        slope = s.trend(S[w, 0], S[w, 2])
        rows.append(dict(model=model, U=U, case=d, S=S, L=L,
                         M=S[w, 2].mean(), sd=S[w, 2].std(), n=int(w.sum()),
                         slope=slope, tEnd=S[-1, 0],
                         prof=np.nanmean(L[wl, 2:], axis=0)))
    if not rows:
        raise SystemExit("no runs with rows after t = %g in %s" % (t0, run_dir))
    rows.sort(key=lambda r: (r["model"], r["U"]))

    with open("results.dat", "w") as f:
        f.write("# %s; window t >= %g s\n# U model M_mean M_std rows t_end"
                " dM/dt(1/s, least squares over the window)"
                " layer1..layerK (jetsam fraction, mean over the window)\n"
                % (title, t0))
        for r in rows:
            f.write("%g %s %.4f %.4f %d %g %.5f %s\n" % (
                r["U"], r["model"], r["M"], r["sd"], r["n"], r["tEnd"],
                r["slope"], " ".join("%.4f" % x for x in r["prof"])))
    with open("results.md", "w") as f:
        f.write("| U (m/s) | model | M (mean over t ≥ %g s) | std | dM/dt over the window (1/s) | end (s) | jetsam fraction, bottom → top layer |\n"
                "|---|---|---|---|---|---|---|\n" % t0)
        for r in rows:
            f.write("| %g | %s | %.3f | %.3f | %+.4f | %g | %s |\n" % (
                r["U"], r["model"], r["M"], r["sd"], r["slope"], r["tEnd"],
                " ".join("%.2f" % x for x in r["prof"])))
        note = s.blowupNote([("%s at U %g m/s" % (r["model"], r["U"]), r["case"])
                             for r in rows] +
                            [("%s at U %g m/s" % (m, U), d) for m, U, d, _ in early])
        if note:
            f.write("\n%s\n" % note)
        if early:
            f.write("\nLeft out, no rows at t ≥ %g s: %s.\n" % (t0, "; ".join(
                "%s at U %g m/s (ended at %.4g s)" % (m, U, tEnd) for m, U, d, tEnd in early)))

    colour = plotMvsU(rows, t0, title, umf, refs)
    import matplotlib.pyplot as plt

    Us, fig, axes = panelsByU(rows, 3.6, 3.4)
    for ax, U in zip(axes[0], Us):
        for r in rows:
            if r["U"] == U:
                ax.plot(r["S"][:, 0], r["S"][:, 2], color=colour[r["model"]],
                        label=NAMES.get(r["model"], r["model"]))
        ax.axvline(t0, color="grey", ls=":", lw=1)
        ax.set_title("U = %g m/s" % U, fontsize=9)
        ax.set_xlabel("t (s)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("M")
    axes[0][0].legend(fontsize=8)
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig("M_vs_t.png", dpi=110)
    plt.close(fig)

    plotLayers(rows, t0, title, colour, demProfiles(sys.argv[4:]))
    print(open("results.md").read())


if __name__ == "__main__":
    main()
