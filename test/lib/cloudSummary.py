#!/usr/bin/env python3
"""Print parcel count, particle mass and mean parcel velocity of a cloud at
one time:  cloudSummary.py <case> <time> [cloud]"""
import sys
import os
import numpy as np
import foamio

case, time = sys.argv[1], sys.argv[2]
cloud = sys.argv[3] if len(sys.argv) > 3 else "kinematicCloud"
d = os.path.join(case, time, "lagrangian", cloud)
if not os.path.isdir(d):
    print("0 0 0 0 0")
    sys.exit(0)
n = foamio.read_list(os.path.join(d, "nParticle"))
dia = foamio.read_list(os.path.join(d, "d"))
rho = foamio.read_list(os.path.join(d, "rho"))
U = foamio.read_list(os.path.join(d, "U"))
m = n*rho*np.pi/6*dia**3
Um = (m[:, None]*U).sum(0)/m.sum()
print("%d %.17g %.17g %.17g %.17g" % (n.size, m.sum(), Um[0], Um[1], Um[2]))
