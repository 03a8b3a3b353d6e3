"""How a cell over-packs: trace it in the parcel data of consecutive time
steps of a case on a uniform hex mesh (blockMesh, one block).

    overpack.py CASE X0,Y0,Z0 DX,DY,DZ [T ...] > overpack.md

(with test/lib on PYTHONPATH, as test/lib/testFunctions sets it)

X0.. is the mesh's lower corner and DX.. its cell size (m); T the time
folders to read (default: all that hold lagrangian/kinematicCloud).  The
steps are dumped by adding to system/controlDict, for a window before the
event (a serial run repeats itself exactly, so rerun it from 0 with this):

    functions
    {
        dumpSteps
        {
            type            writeObjects;
            libs            ("libutilityFunctionObjects.so");
            objects         (kinematicCloud);
            writeControl    timeStep;
            writeInterval   1;
            timeStart       <t0>;
            timeEnd         <t1>;
        }
    }

Written: per step, the fullest cell (theta from the parcels' nParticle and
d binned by cell, as the cloud's 'Max cell volume fraction'), how many
parcels entered it since the step before, from which cells, how far they
were from a cell face before they moved and how fast; and, per step, the
share of all parcels within 10 um of a cell face against the share a
uniform spread would put there: the sheets of parcels on cell faces that a
step can carry across a face together."""
import os
import re
import sys

import numpy as np

import foamio  # test/lib

SHEET = 1e-5  # m: "on a face"


def parcels(case, t):
    """The parcels at time t: position and cell (the positions file, which
    foamio does not read: each entry is (x y z) cell), and their fields."""
    d = os.path.join(case, t, "lagrangian", "kinematicCloud")
    txt = open(os.path.join(d, "positions")).read()
    rows = re.findall(r"\(([-0-9.eE+ ]+)\)\s+(\d+)", txt)
    p = foamio.read_cloud(case, t, ("origId", "origProcId", "typeId",
                                    "nParticle", "d", "U"))
    return dict(
        x=np.array([[float(v) for v in r.split()] for r, _ in rows]),
        cell=np.array([int(c) for _, c in rows]),
        id=p["origId"].astype(int), proc=p["origProcId"].astype(int),
        type=p["typeId"], vol=p["nParticle"]*np.pi/6*p["d"]**3, U=p["U"])


def face_distance(x, x0, dx, n):
    """Distance of each position to the nearest internal or wall face of
    its cell, over the directions with more than one cell."""
    d = np.full(len(x), np.inf)
    for k in range(3):
        if n[k] > 1:
            f = np.mod(x[:, k] - x0[k], dx[k])
            d = np.minimum(d, np.minimum(f, dx[k] - f))
    return d


def main(argv):
    case = argv[1]
    x0 = np.array([float(v) for v in argv[2].split(",")])
    dx = np.array([float(v) for v in argv[3].split(",")])
    times = argv[4:] or sorted(
        (t for t in os.listdir(case)
         if re.match(r"^[0-9.eE+-]+$", t)
         and os.path.isdir(os.path.join(case, t, "lagrangian", "kinematicCloud"))),
        key=float)
    P = [parcels(case, t) for t in times]
    span = np.max(np.vstack([p["x"] for p in P]), axis=0) - x0
    n = np.maximum(np.ceil(span/dx - 1e-9), 1).astype(int)
    V = np.prod(dx)
    nCells = int(max(p["cell"].max() for p in P)) + 1
    # the share of a cell within SHEET of a face of the directions with
    # more than one cell, for parcels spread uniformly
    inner = np.prod([(dx[k] - 2*SHEET)/dx[k] for k in range(3) if n[k] > 1])
    root = os.environ.get("BLENDEDMPPIC_DIR", os.sep)
    print("# Over-packing traced in %s\n"
          % os.path.relpath(os.path.abspath(case), root))
    print("Cells %s (lower corner %s m, size %s m); 'on a face': within %g um."
          % ("x".join(map(str, n)), argv[2], argv[3], SHEET*1e6))
    print("A uniform spread puts %.1f %% of the parcels on a face.\n"
          % (100*(1 - inner)))
    print("| t (s) | fullest cell | theta | parcels in it | entered since the step before (from cells) | their distance to a face before (um): min / median / max | their speed before (m/s): median / max | all parcels on a face |")
    print("|---|---|---|---|---|---|---|---|")
    for i, (t, p) in enumerate(zip(times, P)):
        theta = np.bincount(p["cell"], weights=p["vol"], minlength=nCells)/V
        c = int(np.argmax(theta))
        on = face_distance(p["x"], x0, dx, n) < SHEET
        inc = p["cell"] == c
        entered, fr, dist, speed = "-", "", "-", "-"
        if i > 0:
            q = P[i - 1]
            where = {(a, b): j for j, (a, b) in enumerate(zip(q["proc"], q["id"]))}
            j = np.array([where[(a, b)] for a, b in zip(p["proc"][inc], p["id"][inc])
                          if (a, b) in where], dtype=int)
            j = j[q["cell"][j] != c]
            entered = str(len(j))
            if len(j):
                src, cnt = np.unique(q["cell"][j], return_counts=True)
                fr = " (" + ", ".join("%d: %d" % (s, k) for s, k in zip(src, cnt)) + ")"
                dd = face_distance(q["x"][j], x0, dx, n)*1e6
                dist = "%.1f / %.1f / %.1f" % (dd.min(), np.median(dd), dd.max())
                s = np.linalg.norm(q["U"][j], axis=1)
                speed = "%.3g / %.3g" % (np.median(s), s.max())
        print("| %s | %d | %.3f | %d | %s%s | %s | %s | %.1f %% |"
              % (t, c, theta[c], inc.sum(), entered, fr, dist, speed, 100*on.mean()))


if __name__ == "__main__":
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    main(sys.argv)
