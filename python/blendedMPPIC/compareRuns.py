#!/usr/bin/env python3
"""Runs of one scene with different models, compared over a window:

    python3 -m blendedMPPIC.compareRuns <out.md> <out.png> <t0>[:<t1>] <title> <label>=<case>[@<t0>:<t1>] ...

For each run, from its segregation tables: M averaged over t0 <= t <= t1
(t1 default: the end of each run; a run's own window after @ replaces the
common one) and its standard deviation over the rows, its drift dM/dt (the
least-squares slope over the window: steady when |dM/dt| <= 0.03 per
second), the layer profile averaged over the same rows, the mean bed height
H, BAM's mean phi and fraction of parcels at phi = 1 over the window (from
its log), whether the parcel counts stayed, and how far the run got.  Writes a
markdown table (out.md) and a PNG: M over time for all runs (each run's
window drawn bold) and the window-averaged layer profiles."""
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
        t0=t0, t1=min(t1, S[-1, 0]),
        M=S[w, 2].mean() if w.any() else np.nan,
        drift=s.trend(S[w, 0], S[w, 2]),
        Msd=S[w, 2].std() if w.any() else np.nan,
        H=S[w, 1].mean() if w.any() else np.nan,
        profile=L[wl, 2:].mean(axis=0) if wl.any() else None,
        n=int(w.sum()), conserved=bool((counts == counts[0]).all()),
        phi=s.phiStats(case, t0, t1))


def profileRms(r, ref):
    """The rms over the layers of the difference between two window-averaged
    jetsam profiles (summarise's), None if either has no rows."""
    if r["profile"] is None or ref["profile"] is None:
        return None
    return float(np.sqrt(np.mean((r["profile"] - ref["profile"])**2)))


def main():
    md, png, window, title = sys.argv[1:5]
    t0, t1 = (list(map(float, window.split(":"))) + [float("inf")])[:2]
    rows = []
    for a in sys.argv[5:]:
        label, case = a.split("=", 1)
        w0, w1 = t0, t1
        if "@" in case:
            case, own = case.rsplit("@", 1)
            w0, w1 = map(float, own.split(":"))
        rows.append(summarise(label, case, w0, w1))

    out = ["| run | simulated to [s] | window [s] | rows | M (mean ± sd) | dM/dt [1/s] | H [m] | jetsam fraction per layer, bottom to top | BAM: mean φ, at φ = 1 | parcel counts |",
           "|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        prof = " ".join("%.2f" % x for x in r["profile"]) if r["profile"] is not None else "-"
        steady = "" if abs(r["drift"]) <= s.STEADY else " (not steady)"
        phi = "%.2f, %.2f" % r["phi"] if r["phi"] else "–"
        if r["n"]:
            stats = "%.3f ± %.3f | %+.3f%s | %.3f" % (r["M"], r["Msd"], r["drift"], steady, r["H"])
        else:
            stats = "none: the run ended before the window | – | –"
        out.append("| %s | %.2f | %.2f–%.2f | %d | %s | %s | %s | %s |" % (
            r["label"], r["tEnd"], r["t0"], r["t1"], r["n"], stats, prof, phi,
            "conserved" if r["conserved"] else "CHANGED"))
    open(md, "w").write("\n".join(out) + "\n")
    print("\n".join(out))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(11, 4))
    for i, r in enumerate(rows):
        t, M = r["S"][:, 0], r["S"][:, 2]
        w = (t >= r["t0"]) & (t <= r["t1"] + 1e-9)
        ax[0].plot(t, M, color="C%d" % i, lw=0.6, alpha=0.6)
        ax[0].plot(t[w], M[w], color="C%d" % i, lw=1.6, label=r["label"])
        if r["profile"] is not None:
            k = len(r["profile"])
            z = (np.arange(k) + 0.5)/k
            ax[1].plot(r["profile"], z, "o-", color="C%d" % i, label=r["label"])
    ax[0].axhline(1, color="k", lw=0.5)
    ax[0].set_xlabel("t [s]")
    ax[0].set_ylabel("mixing index M")
    ax[0].legend(fontsize=8)
    ax[1].set_xlabel("jetsam fraction (mean over each run's window)")
    ax[1].set_xlim(0, 1)
    ax[1].set_ylabel("layer height / H")
    ax[1].legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
