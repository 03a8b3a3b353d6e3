#!/usr/bin/env python3
"""Momentum exchanged by the blend in one step: compare two runs from the
same state that differ only in phi,

    momentumBalance.py <case phi=0> <case phi> <time>

and print the change of the particle momentum sum n m U, the change of the
gas source sum UTrans, their sum (zero when momentum between the phases is
conserved), and the round-off bound N eps sum |n m U|."""
import os
import sys
import numpy as np
from blendedMPPIC import foamio


def totals(case, time):
    c = foamio.read_cloud(case, time)
    mU = c["mass"][:, None]*c["U"]
    UTrans = foamio.read_internal(os.path.join(case, time, "kinematicCloud:UTrans"))
    UTrans = UTrans.reshape(-1, 3)
    return mU.sum(0), UTrans.sum(0), abs(mU).sum(), len(mU)


a, b, time = sys.argv[1:4]
pa, ga, sa, n = totals(a, time)
pb, gb, sb, _ = totals(b, time)
dp, dg = pb - pa, gb - ga
bound = 4*n*np.finfo(float).eps*max(sa, sb)
bal = abs(dp + dg).max()
print("particle momentum change %s, gas source change %s kg m/s" % (dp, dg))
print("sum %.3g kg m/s (round-off bound %.3g); blend moved %.3g kg m/s"
      % (bal, bound, abs(dp).max()))
sys.exit(0 if bal <= bound and abs(dp).max() > 100*bound else 1)
