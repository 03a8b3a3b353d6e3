#!/usr/bin/env python3
"""Print parcel count, particle mass and mean parcel velocity of a cloud at
one time:  cloudSummary.py <case> <time> [cloud]"""
import sys
import os
import numpy as np
from blendedMPPIC import foamio

case, time = sys.argv[1], sys.argv[2]
cloud = sys.argv[3] if len(sys.argv) > 3 else "kinematicCloud"
if not os.path.isdir(os.path.join(case, time, "lagrangian", cloud)):
    print("0 0 0 0 0")
    sys.exit(0)
c = foamio.read_cloud(case, time, cloud=cloud)
m, U = c["mass"], c["U"]
Um = (m[:, None]*U).sum(0)/m.sum()
print("%d %.17g %.17g %.17g %.17g" % (m.size, m.sum(), Um[0], Um[1], Um[2]))
