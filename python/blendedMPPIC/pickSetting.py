#!/usr/bin/env python3
"""One BAM setting against another by the rule of the calibration, on a
scene's CFD-DEM comparison (run from its DEM folder, as demTrend.py):

    python3 -m blendedMPPIC.pickSetting <t0mp>:<t1mp> <conDir> <variant>=<run name> ...

Each variant is a setting: the MP-PIC runs run/<run name>-U<U> of the DEM
comparison, and the constraints' runs <conDir>/A2-<variant>, A3-<variant>
(constraintRuns).  The rule: of the variants that pass A2 and A3, the one
with the least mean over the DEM velocities of the layer-profile rms
against the DEM; a tie goes to the first variant (the tutorials').
Windows: the DEM from its start at U (./window) to the end of its table,
MP-PIC t0mp to t1mp.
Writes the table and the decision, markdown, to stdout."""
import sys

import numpy as np

from blendedMPPIC import constraints
from blendedMPPIC.demTrend import layerRms, summaries


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    w0, w1 = map(float, sys.argv[1].split(":"))
    conDir = sys.argv[2]
    variants = [a.split("=", 1) for a in sys.argv[3:]]
    Us, table = summaries(w0, w1, [(run, run) for _, run in variants])
    score, con, ok = {}, {}, []
    checks = [c for c, *_ in constraints.CONSTRAINTS]
    print("| setting | runs | " + " | ".join("rms at U %s m/s" % U for U in Us) + " | mean | " +
          " | ".join("%s: profile moves (bound)" % c for c in checks) + " |")
    print("|---|---|" + "---|"*len(Us) + "---|" + "---|"*len(checks))
    for v, run in variants:
        rms = layerRms(Us, table, run)
        if all(x is not None for x in rms):
            score[v] = np.mean(rms)
        con[v] = constraints.check(conDir, v)
        if constraints.passesAll(con[v]):
            ok.append(v)
        print("| %s | run/%s-U* | %s | %s | %s |" % (
            v, run, " | ".join("–" if x is None else "%.3f" % x for x in rms),
            "%.3f" % score[v] if v in score else "–",
            " | ".join(constraints.cell(con[v][c]) if c in con[v] else "not run" for c in checks)))
    order = [v for v, _ in variants]
    best = constraints.pick(score, ok, 0.0, order.index)
    print("\nBy the rule (of the settings that pass %s, the least mean layer rms over the DEM "
          "velocities; a tie goes to %s): **%s**." % (" and ".join(checks), order[0],
                                                       best or "none passes"))


if __name__ == "__main__":
    main()
