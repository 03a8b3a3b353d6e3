#!/usr/bin/env python3
"""The same run on two settings (runs that never blew up on two contact
corrections; BAM with and without an option), M over
a window, each mean with its standard error from block means
(segregationData.blockMean), their difference in units of the combined
error:

    python3 -m blendedMPPIC.unchanged <out.md> <title> <t0> <labelA> <labelB> <name>=<caseA>:<caseB> ...

A run missing or not ended on either side is listed as such."""
import sys
import numpy as np
from blendedMPPIC import segregationData as sd


def main():
    out, title, t0, la, lb = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4], sys.argv[5]
    lines = ["# " + title, "",
             "M over t ≥ %g s, ± the standard error of that mean from 5 block means; "
             "ΔM = %s − %s, and |ΔM| over the combined standard error. Max θ: the "
             "largest cell volume fraction of any step." % (t0, lb, la), "",
             "| run | M, %s | M, %s | ΔM | \\|ΔM\\| / σ | max θ, %s / %s |" % (la, lb, la, lb),
             "|---|---|---|---|---|---|"]
    for arg in sys.argv[6:]:
        name, cases = arg.split("=", 1)
        a, b = cases.split(":")
        if not (sd.ended(a) and sd.ended(b)):
            lines.append("| %s | %s | %s | – | – | – |" % (
                name, "ended" if sd.ended(a) else "did not end", "ended" if sd.ended(b) else "did not end"))
            continue
        ma, mb = sd.blockMean(a, t0), sd.blockMean(b, t0)
        d = mb[0] - ma[0]
        lines.append("| %s | %.3f ± %.3f | %.3f ± %.3f | %+.3f | %.1f | %.2f / %.2f |" % (
            name, ma[0], ma[1], mb[0], mb[1], d, abs(d)/np.hypot(ma[1], mb[1]),
            sd.maxTheta(a), sd.maxTheta(b)))
    open(out, "w").write("\n".join(lines) + "\n")
    print(open(out).read())


if __name__ == "__main__":
    main()
