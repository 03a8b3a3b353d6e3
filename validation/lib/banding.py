#!/usr/bin/env python3
"""Cell-scale banding of the jetsam in runs of one scene, block by block:

    banding.py <out.md> <title> <block>[,<block>...] <label>=<case> ...

with blocks t0:t1 (s).  For each run and block: the mean of M over the
block's rows and the banding b of the block-averaged layer profile x,
b = mean over the interior layers of |x_i - (x_{i-1} + x_{i+1})/2|: 0 for a
profile that is straight over three layers, 2a for one that alternates by
+-a about a mean.  Writes a markdown table (out.md)."""
import sys

import numpy as np

import segregationData as s


def banding(x):
    return float(np.mean(np.abs(x[1:-1] - 0.5*(x[:-2] + x[2:]))))


def blocks(case, spans):
    S, L = s.segregation(case), s.layers(case)
    out = []
    for a, b in spans:
        w = (S[:, 0] >= a - 1e-9) & (S[:, 0] <= b + 1e-9)
        wl = (L[:, 0] >= a - 1e-9) & (L[:, 0] <= b + 1e-9)
        if not w.any() or not wl.any():
            out.append(None)
            continue
        x = np.nanmean(L[wl, 2:], axis=0)
        out.append((S[w, 2].mean(), banding(x), x))
    return out


def main(argv):
    if len(argv) < 5:
        raise SystemExit(__doc__)
    out, title = argv[1], argv[2]
    spans = [tuple(float(v) for v in b.split(":")) for b in argv[3].split(",")]
    runs = [a.split("=", 1) for a in argv[4:]]
    head = " | ".join("%g–%g s" % sp for sp in spans)
    lines = ["# %s" % title, "",
             "M / banding b of the block-averaged 10-layer jetsam profile "
             "(b: mean |x_i − (x_{i−1} + x_{i+1})/2| over the interior "
             "layers; 0 straight, 2a for an alternation of ±a). "
             "`validation/lib/banding.py`.", "",
             "| run | " + head + " | profile over the last block, bottom → top |",
             "|---|" + "---|"*len(spans) + "---|"]
    for label, case in runs:
        r = blocks(case, spans)
        cells = ["-" if v is None else "%.2f / %.2f" % (v[0], v[1]) for v in r]
        last = next((v for v in reversed(r) if v is not None), None)
        prof = " ".join("%.2f" % x for x in last[2]) if last else "-"
        lines.append("| %s | %s | %s |" % (label, " | ".join(cells), prof))
        print(lines[-1])
    note = s.blowupNote(runs)
    if note:
        lines += ["", note]
    open(out, "w").write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(sys.argv)
