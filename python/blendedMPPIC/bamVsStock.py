#!/usr/bin/env python3
"""Layer profile over time, BAM against stock, for a pair of runs of one
tutorial, and the numbers of segregationData.drift from t0 on.

    python3 -m blendedMPPIC.bamVsStock <bamCase> <stockCase> <png> <t0> <title>

Prints one line per run (segregationData.describe) and writes the PNG:
the jetsam fraction of each layer over time, one panel per run, and M."""
import sys

from blendedMPPIC import segregationData as s


def main():
    bam, stock, png, t0, title = sys.argv[1:6]
    t0 = float(t0)
    for label, case in (("BAM", bam), ("stock", stock)):
        print(s.describe(label, s.drift(case, t0)))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 3, figsize=(13, 3.8))
    for ax, (label, case) in zip(axes[:2], (("BAM", bam), ("stock", stock))):
        L = s.layers(case)
        k = L.shape[1] - 2
        cmap = plt.get_cmap("viridis")
        for j in range(k):
            ax.plot(L[:, 0], L[:, 2 + j], color=cmap(j/max(k - 1, 1)),
                    label="layer %d%s" % (j + 1, " (bottom)" if j == 0 else
                                          " (top)" if j == k - 1 else ""))
        ax.axvline(t0, color="grey", ls=":", lw=1)
        ax.set_title(label)
        ax.set_xlabel("t (s)")
        ax.set_ylim(-0.02, 1.02)
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("jetsam (coarse) mass fraction of the layer")
    axes[1].legend(fontsize=7, loc="best")
    for label, case, c in (("BAM", bam, "C0"), ("stock", stock, "C3")):
        S = s.segregation(case)
        axes[2].plot(S[:, 0], S[:, 2], color=c, label=label)
    axes[2].axvline(t0, color="grey", ls=":", lw=1)
    axes[2].set_xlabel("t (s)")
    axes[2].set_ylabel("M (jetsam fraction above H/2 / mean)")
    axes[2].grid(alpha=0.3)
    axes[2].legend(fontsize=8)
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == "__main__":
    main()
