#!/usr/bin/env python3
"""The calibration's constraints A2 and A3 (constraintRuns) of each variant:

    python3 -m blendedMPPIC.constraints <dir> <name> ...     the table of A2 and A3 per variant
    python3 -m blendedMPPIC.constraints --runs               CHECK|TUTORIAL|END, one a line

<dir>/A2-<name>/ (packedColumn) and <dir>/A3-<name>/ (settlingColumn): how
far each one's layer profile moves over its window, against the 3-sigma
bound of a random reshuffle of parcels across the layer boundaries
(segregationData.drift), as test/packedColumn and test/settlingColumn
assert it.  CONSTRAINTS defines both: A2 is a packed binary bed below its
U_mf, which must not segregate; A3 a packed sediment, which must keep its
composition, from 0.8 s, when it is packed."""
import os
import sys

from blendedMPPIC import segregationData as sd

# the check, its tutorial, run to END s, its window from T0 s
CONSTRAINTS = (("A2", "packedColumn", 1, 0.0), ("A3", "settlingColumn", 2, 0.8))


def check(d, name):
    """{check: drift} for the runs of one variant that are there."""
    got = {}
    for c, _, _, t0 in CONSTRAINTS:
        case = os.path.join(d, "%s-%s" % (c, name))
        if os.path.isdir(case):
            got[c] = sd.drift(case, t0)
    return got


def passes(r):
    return r["drift"] <= r["tol"]


def passesAll(got):
    """Whether one variant's runs ({check: result}, check()) pass every
    check of CONSTRAINTS: a check not run is not passed."""
    return all(c in got and passes(got[c]) for c, *_ in CONSTRAINTS)


def pick(score, ok, tie=0.0, distance=lambda n: 0):
    """The rule of every choice of a setting against a reference: of the
    variants in ok (those that pass), the one with the least score; those
    within tie of it go to the least distance (from the tutorials'
    setting).  None if none passes."""
    ok = [n for n in ok if n in score]
    if not ok:
        return None
    least = min(score[n] for n in ok)
    return min((n for n in ok if score[n] <= least + tie), key=distance)


def cell(r):
    return "%.3f (%.3f): %s" % (r["drift"], r["tol"], "passes" if passes(r) else "FAILS")


def main():
    if sys.argv[1:] == ["--runs"]:
        for c, tutorial, end, _ in CONSTRAINTS:
            print("%s|%s|%g" % (c, tutorial, end))
        return
    d, names = sys.argv[1], sys.argv[2:]
    print("| variant | " + " | ".join("%s: profile moves (bound), from %g s" % (c, t0) for c, _, _, t0 in CONSTRAINTS) + " |")
    print("|---|" + "---|"*len(CONSTRAINTS))
    for n in names:
        got = check(d, n)
        print("| %s | %s |" % (n, " | ".join(cell(got[c]) if c in got else "not run" for c, *_ in CONSTRAINTS)))


if __name__ == "__main__":
    main()
