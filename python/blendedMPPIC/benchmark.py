#!/usr/bin/env python3
"""Table and plot of validation/performance/benchmark: results.dat rows are
N_nominal parcels model round s_per_step maxRSS_kB.

    python3 -m blendedMPPIC.benchmark results.dat SPIN STEPS SKIP

Writes results.md and cost.png next to results.dat: per parcel count and
model the best round's time per step and per parcel-step, the ratio to
the stock model on the same formulation (REF; best time over best time; the rounds are interleaved, so
noise hits all models alike), and the peak memory."""
import collections
import os
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

LABEL = {
    "boundedImplicit": "stock boundedImplicit, model A",
    "split": "BAM split (inner boundedImplicit), model A",
    "bamImplicit": "BAM implicit (inner boundedImplicit), model A",
    "v1912": "v1912 implicit, model B (Debian's MPPICFoam)",
}
REF = "boundedImplicit"     # the ratios: against the stock model on the same formulation
TARGET = {"split": 1.10, "bamImplicit": 1.25}


def main():
    path, spin, steps, skip = sys.argv[1:5]
    out = os.path.dirname(os.path.abspath(path))
    t = collections.defaultdict(dict)     # (N, model) -> {round: s/step}
    mem = collections.defaultdict(int)
    parcels = {}
    for line in open(path):
        N, n, m, r, s, kb = line.split()
        N = float(N)
        parcels[N] = int(n)
        t[(N, m)][int(r)] = float(s)
        mem[(N, m)] = max(mem[(N, m)], int(kb))
    Ns = sorted(parcels)
    models = [m for m in LABEL if any((N, m) in t for N in Ns)]
    # issue 38's candidates (Allvalidate's CANDIDATES): BAM split with their edits
    models += sorted({m for (_, m) in t} - set(LABEL))
    for m in models:
        LABEL.setdefault(m, "BAM split + candidate %s (validation/remixing)" % m)

    lines = [
        "# Cost of the packing models (3-D bubbling binary bed, serial)",
        "",
        "Produced by `validation/performance/benchmark/Allvalidate` (`%s`): the"
        " NETLbidisperse tutorial's settings on a larger bed, 1.5/2.5 mm glass"
        " 50/50, 300 x 300 x 480 mm column, 10 x 10 x 16 cells, bed 160 mm, air 2.0 m/s,"
        " spun up with the stock model (boundedImplicit) for %s s, then each model restarted from"
        " that state for %s + %s steps (dt 2e-4 s), time per step the mean of"
        " the last %s (ExecutionTime); models interleaved, the best time of"
        " each counts (all rounds in results.dat); ratio: best time over the best time of %s."
        % (path, spin, skip, steps, steps, LABEL[REF]),
        "",
        "| parcels | model | s/step | us/parcel-step | ratio to %s | target | peak memory (MiB) |" % LABEL[REF],
        "|---|---|---|---|---|---|---|",
    ]
    for N in Ns:
        ref = t[(N, REF)]
        for m in models:
            if (N, m) not in t:
                continue
            best = min(t[(N, m)].values())
            ratio = best/min(ref.values())
            target = TARGET.get(m)
            verdict = ""
            if target and N == 1e5:
                verdict = ("<= %.2f: met" if ratio <= target else "<= %.2f: missed") % target
            lines.append("| %d | %s | %.4g | %.3g | %.3f | %s | %d |" % (
                parcels[N], LABEL[m], best, best/parcels[N]*1e6, ratio, verdict,
                mem[(N, m)]/1024))
    # linearity: us per parcel-step across N for each model
    lines += ["", "Cost per parcel-step relative to the smallest bed (1 = linear in parcels;"
              " the smallest bed carries the fixed cost of the gas solve):", ""]
    for m in models:
        per = [min(t[(N, m)].values())/parcels[N] for N in Ns if (N, m) in t]
        lines.append("- %s: %s" % (LABEL[m], ", ".join("%.2f" % (p/per[0]) for p in per)))
    open(os.path.join(out, "results.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))

    fig, ax = plt.subplots(1, 2, figsize=(10, 4))
    for m in models:
        x = [parcels[N] for N in Ns if (N, m) in t]
        y = [min(t[(N, m)].values()) for N in Ns if (N, m) in t]
        r = [min(t[(N, m)].values())/min(t[(N, REF)].values()) for N in Ns if (N, m) in t]
        ax[0].loglog(x, y, "o-", label=LABEL[m])
        ax[1].semilogx(x, r, "o-", label=LABEL[m])
    x = np.array([parcels[N] for N in Ns], float)
    # through the largest bed: the smallest carries the fixed cost of the gas
    y1 = min(t[(Ns[-1], REF)].values())
    ax[0].loglog(x, y1*x/x[-1], "k:", label="linear in parcels")
    ax[0].set_xlabel("parcels")
    ax[0].set_ylabel("wall time per step [s]")
    ax[0].legend(fontsize=8)
    ax[1].axhline(1.10, color="C2", ls="--", lw=0.8)
    ax[1].axhline(1.25, color="C3", ls="--", lw=0.8)
    ax[1].set_xlabel("parcels")
    ax[1].set_ylabel("ratio to %s" % LABEL[REF])
    ax[1].set_title("targets at 1e5: split 1.10, implicit 1.25", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cost.png"), dpi=110)


if __name__ == "__main__":
    main()
