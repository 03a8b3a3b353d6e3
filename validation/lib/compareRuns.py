#!/usr/bin/env python3
"""Runs of one scene with different models, compared over a window:

    compareRuns.py <out.md> <out.png> <t0>[:<t1>] <title> <label>=<case> ...

For each run, from its segregation tables: M averaged over t0 <= t <= t1
(t1 default: the end of each run; and its
standard deviation over the rows), the layer profile averaged over the same
rows, the mean bed height H, whether the parcel counts stayed, and how far
the run got.  Writes a markdown table (out.md) and a PNG: M over time for
all runs (window shaded) and the window-averaged layer profiles."""
import sys

import numpy as np

from blendedMPPIC import segregationData as s


def summarise(label, case, t0, t1=float("inf")):
    """One run over t0 <= t <= t1: M (mean, sd), H, the mean layer profile,
    rows in the window, how far it got, whether the parcel counts stayed."""
    S, L = s.segregation(case), s.layers(case)
    S, L = S[S[:, 0] <= t1 + 1e-9], L[L[:, 0] <= t1 + 1e-9]
    w, wl = S[:, 0] >= t0, L[:, 0] >= t0
    counts = S[:, 4::3]
    return dict(
        label=label, case=case, S=S, L=L, tEnd=S[-1, 0],
        M=S[w, 2].mean() if w.any() else np.nan,
        Msd=S[w, 2].std() if w.any() else np.nan,
        H=S[w, 1].mean() if w.any() else np.nan,
        profile=L[wl, 2:].mean(axis=0) if wl.any() else None,
        n=int(w.sum()), conserved=bool((counts == counts[0]).all()))


def main():
    md, png, window, title = sys.argv[1:5]
    t0, t1 = (list(map(float, window.split(":"))) + [float("inf")])[:2]
    runs = [a.split("=", 1) for a in sys.argv[5:]]
    rows = [summarise(label, case, t0, t1) for label, case in runs]

    out = ["| run | simulated to [s] | rows in window | M (mean ± sd) | H [m] | jetsam fraction per layer, bottom to top | parcel counts |",
           "|---|---|---|---|---|---|---|"]
    for r in rows:
        prof = " ".join("%.2f" % x for x in r["profile"]) if r["profile"] is not None else "-"
        out.append("| %s | %.2f | %d | %.3f ± %.3f | %.3f | %s | %s |" % (
            r["label"], r["tEnd"], r["n"], r["M"], r["Msd"], r["H"], prof,
            "conserved" if r["conserved"] else "CHANGED"))
    open(md, "w").write("\n".join(out) + "\n")
    print("\n".join(out))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for i, r in enumerate(rows):
        ax[0].plot(r["S"][:, 0], r["S"][:, 2], color="C%d" % i, lw=0.8, label=r["label"])
        if r["profile"] is not None:
            k = len(r["profile"])
            z = (np.arange(k) + 0.5)/k
            ax[1].plot(r["profile"], z, "o-", color="C%d" % i, label=r["label"])
    ax[0].axvspan(t0, max(r["tEnd"] for r in rows), color="0.9")
    ax[0].axhline(1, color="k", lw=0.5)
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("mixing index M")
    ax[0].legend(fontsize=8)
    ax[1].set_xlabel("jetsam fraction (mean over t >= %g s)" % t0)
    ax[1].set_xlim(0, 1)
    ax[1].set_ylabel("layer height / H")
    ax[1].legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
