#!/usr/bin/env python3
"""Stability matrix of the blended acceleration model:
short runs at the corners of what a user's scene can hold, each asserting

  - the run ends (no floating point exception, no NaN in the log),
  - the largest cell volume fraction stays below close pack (0.65) + TOL,
  - the parcel count and mass of every type stay as injected
    (segregation table; closed box, walls rebound).

    python3 -m blendedMPPIC.stability <workDir> <fast|full> [results.md] [key=value ...]

Every corner changes one thing from a base case (BASE below): a 2-type bed
of glass in a 20 x 20 x 100 mm box of air (2 x 2 x 10 cells), the lower
40 mm at alpha 0.55, gas at 1.5 U_mf through the bottom, BAM split on the
implicit contact model (as the tutorials: HarrisCrighton pSolid 5, eps
1e-2), smoothStep 0.35-0.55, dual averaging, steps of 2e-4 s: 1000 (0.2
s) for 'fast', the corners marked so (./Alltest), 2500 (0.5 s) for 'full',
all of them (validation).
key=value changes the base case for every corner (boxCase keys, e.g.
drag=modelA:WenYuDrag: the parcel equation of model A).
Prints a line per corner and 'N of M corners pass'; exit 1 on a failure.
"""
import math
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
TOL = 0.10      # cell-binned theta of 10-100 parcels scatters by ~0.03
ALPHA_PACKED = 0.65

BASE = dict(
    box="0.02 0.02 0.1", cells="2 2 10", nu="1.5e-5", rhoc="1.2",
    dt="2e-4", drag="WenYuDrag",
    packing="bam-split-implicit-smoothStep0.35:0.55", pSolid="5.0",
    eps="1.0e-2", averaging="dual", precision="8", e="0.3",
    decompose="1 1 2",
)
# bed: types (d [m], rho, nParticle), alpha, height [m]
BED = dict(d=(1.0e-3, 2.0e-3), rho=(2500.0, 2500.0), alpha=0.55, h=0.04,
           perCell=40, umf=1.5, fluid="air")
FLUID = dict(air=dict(rhoc=1.2, mu=1.8e-5), water=dict(rhoc=1000.0, mu=1e-3))


def umf(d, rho, rhoc=1.2, mu=1.8e-5, eps=0.45):
    """Minimum fluidization velocity of one type, Ergun (Wen-Yu's constants
    are close): buoyant weight = Ergun pressure gradient at voidage eps."""
    g = 9.81
    dp = (1 - eps)*(rho - rhoc)*g
    a = 1.75*rhoc/(eps**3*d)
    b = 150*mu*(1 - eps)/(eps**3*d**2)
    return (-b + math.sqrt(b*b + 4*a*dp))/(2*a)


def corners():
    """(name, fast, changes to BASE, changes to BED, note)"""
    c = [
        ("base", True, {}, {}, "2 mm / 1 mm glass, 1.5 U_mf"),
        ("densityRatio5", False, {}, dict(rho=(2500.0, 500.0), d=(1.0e-3, 1.0e-3)), "same size, rho 2500 / 500"),
        ("densityRatio20", True, {}, dict(rho=(2500.0, 125.0), d=(1.0e-3, 1.0e-3)), "same size, rho 2500 / 125"),
        ("sizeRatio1", False, {}, dict(d=(1.5e-3, 1.5e-3)), "one size: BAM must do nothing odd"),
        ("sizeRatio10", True, {}, dict(d=(0.3e-3, 3.0e-3)), "0.3 / 3 mm"),
        ("alpha0.30", False, {}, dict(alpha=0.30), "loose bed"),
        ("alphaClosePack", True, {}, dict(alpha=0.65), "bed at close pack"),
        ("dt0.1tau", False, {}, dict(dtTau=0.1, fluid="water", d=(0.2e-3, 0.4e-3)), "0.2/0.4 mm glass in water, dt 0.1 drag time"),
        ("dt1tau", False, {}, dict(dtTau=1.0, fluid="water", d=(0.2e-3, 0.4e-3)), "the same, dt 1 drag time"),
        ("dt10tau", True, {}, dict(dtTau=10.0, fluid="water", d=(0.2e-3, 0.4e-3)), "the same, dt 10 drag times"),
        ("U0", False, dict(Uin="0"), {}, "no gas flow"),
        ("U1Umf", False, {}, dict(umf=1.0), "at U_mf"),
        ("U5Umf", True, {}, dict(umf=5.0), "5 U_mf"),
        ("phi0", False, dict(packing="bam-split-implicit-zero"), {}, "phi = 0 everywhere"),
        ("phi1", True, dict(packing="bam-split-implicit-one"), {}, "phi = 1 everywhere"),
        ("phi1implicit", False, dict(packing="bam-implicit-implicit-one"), {}, "phi = 1, implicit scheme"),
        ("implicitScheme", False, dict(packing="bam-implicit-implicit-smoothStep0.35:0.55"), {}, "implicit scheme"),
        # On v1912's explicit model a packed bed over-packed (theta 0.78-0.92
        # in five variants, dt / 4 included): the model now refuses it
        ("explicitInner", True, dict(packing="bam-split-explicit-smoothStep0.35:0.55", eps="1.0e-7"),
         dict(refused="packingModel explicit .*not an allowed inner"),
         "BAM split on v1912's explicit model: refused at start-up"),
        ("packedDamping", False, dict(packedDamping="on"), {}, "packedDamping on"),
        ("singleParcel", True, dict(cells="1 1 1", box="0.01 0.01 0.01"), dict(single=True), "one parcel in one cell"),
        ("emptyCells", False, {}, dict(h=0.01, alpha=0.3), "bed in 1 of 10 cell layers, the rest empty"),
        ("parallel", True, dict(parallel=True), {}, "mpirun -np 2, processor boundary through the bed"),
    ]
    return c


def drag_time(d, rho, alpha, rhoc=1.2, mu=1.8e-5):
    """Stokes drag time of a particle with Wen-Yu's voidage factor
    alpha_c^-2.65 (low-Re limit): rho d^2/(18 mu) alpha_c^2.65."""
    return rho*d*d/(18*mu)*(1 - alpha)**2.65


def injections(bed):
    if bed.get("single"):
        return """        one
        {
            type            bedInjection;
            box             (0.004 0.004 0.004) (0.006 0.006 0.006);
            alpha           %g;
            types { a { typeId 0; d 1e-3; rho 2500; fraction 1; nParticle 1; } }
        }
""" % (math.pi/6*1e-9/8e-9)
    (d0, d1), (r0, r1) = bed["d"], bed["rho"]
    # parcels of equal volume, perCell of them in a bed cell (10 x 10 x 10 mm)
    vcell = 1e-6
    # (at least one particle a parcel: OpenFOAM drops smaller parcels)
    vparcel = max(bed["alpha"]*vcell/bed["perCell"], math.pi/6*max(d0, d1)**3)
    n0 = vparcel/(math.pi/6*d0**3)
    n1 = vparcel/(math.pi/6*d1**3)
    return """        bed
        {
            type            bedInjection;
            box             (0 0 0) (0.02 0.02 %g);
            alpha           %g;
            arrangement     mixed;
            types
            {
                a { typeId 0; d %g; rho %g; fraction 0.5; nParticle %g; }
                b { typeId 1; d %g; rho %g; fraction 0.5; nParticle %g; }
            }
        }
""" % (bed["h"], bed["alpha"], d0, r0, n0, d1, r1, n1)


STEPS = dict(fast=1000, full=2500)


def run_corner(work, name, changes, bedChanges, steps=STEPS["fast"]):
    case = os.path.join(work, name)
    bed = dict(BED, **bedChanges)
    p = dict(BASE, steps=str(steps), write=str(steps))
    p.update(changes)
    parallel = p.pop("parallel", False)
    fl = FLUID[bed["fluid"]]
    p["rhoc"] = "%g" % fl["rhoc"]
    p["nu"] = "%g" % (fl["mu"]/fl["rhoc"])
    d, rho = bed["d"], bed["rho"]
    tau = min(drag_time(di, ri, bed["alpha"], fl["rhoc"], fl["mu"]) for di, ri in zip(d, rho))
    if "dtTau" in bed:
        p["dt"] = "%.4g" % (bed["dtTau"]*tau)
    if "Uin" not in p:
        # the mixture's U_mf, estimated by the mean of the types'
        u = 0.5*(umf(d[0], rho[0], fl["rhoc"], fl["mu"]) + umf(d[1], rho[1], fl["rhoc"], fl["mu"]))
        p["Uin"] = "%.4g" % (bed["umf"]*u)
    os.makedirs(work, exist_ok=True)
    inj = os.path.join(work, name + ".injections")
    open(inj, "w").write(injections(bed))
    fun = os.path.join(work, name + ".functions")
    open(fun, "w").write("segregation { type segregation; jetsam 1; interval 10; nLayers 2; }\n"
                         if not bed.get("single") else
                         "segregation { type segregation; jetsam 0; interval 10; nLayers 1; }\n")
    args = [sys.executable, os.path.join(HERE, "boxCase.py"), case] + \
        ["%s=%s" % kv for kv in p.items()] + ["injections=" + inj, "cloudFunctions=" + fun]
    subprocess.run(args, check=True, stdout=subprocess.DEVNULL)
    log = os.path.join(case, "log.blendedMPPICFoam")

    def sh(cmd, logname):
        with open(os.path.join(case, logname), "w") as f:
            return subprocess.run(cmd, cwd=case, stdout=f, stderr=subprocess.STDOUT).returncode

    sh(["blockMesh"], "log.blockMesh")
    if parallel:
        sh(["decomposePar"], "log.decomposePar")
        rc = sh(["mpirun", "--oversubscribe", "-np", "2", "blendedMPPICFoam", "-parallel"],
                "log.blendedMPPICFoam")
    else:
        rc = sh(["blendedMPPICFoam"], "log.blendedMPPICFoam")
    text = open(log).read()
    if bed.get("refused"):
        # pass: stopped at start-up by a FatalIOError with this message
        refused = rc != 0 and "FOAM FATAL IO ERROR" in text and \
            re.search(bed["refused"], " ".join(text.split())) is not None
        return dict(name=name, ok=refused, ended=False, nan=False, thetaMax=float("nan"),
                    conserved=True, refused=True,
                    detail="refused (FatalIOError)" if refused else "NOT REFUSED",
                    U=p["Uin"], dt=float(p["dt"]), tau=tau, steps=0)
    ended = rc == 0 and re.search(r"^End", text, re.M) is not None
    nan = re.search(r"\bnan\b", text, re.I) is not None
    thetas = [float(x) for x in re.findall(r"Max cell volume fraction\s*=\s*(\S+)", text)
              if x.lower() != "nan"]
    thetaMax = max(thetas) if thetas else float("nan")
    conserved, detail = tableConserved(case)
    ok = ended and not nan and thetaMax <= ALPHA_PACKED + TOL and conserved
    return dict(name=name, ok=ok, ended=ended, nan=nan, thetaMax=thetaMax,
                conserved=conserved, detail=detail, U=p["Uin"], dt=float(p["dt"]),
                tau=tau, steps=int(p["steps"]))


def tableConserved(case):
    import glob
    files = glob.glob(os.path.join(case, "postProcessing", "lagrangian", "kinematicCloud",
                                   "segregation", "*", "segregation.dat"))
    if not files:
        return False, "no segregation table"
    rows = [list(map(float, l.split())) for l in open(files[0]) if l.strip() and not l.startswith("#")]
    if len(rows) < 2:
        return False, "table too short"
    first, last = rows[0], rows[-1]
    nTypes = (len(first) - 4)//3
    worst = 0.0
    for k in range(nTypes):
        n0, m0 = first[4 + 3*k], first[5 + 3*k]
        n1, m1 = last[4 + 3*k], last[5 + 3*k]
        if n0 != n1:
            return False, "type %d: %d -> %d parcels" % (k, n0, n1)
        if m0 > 0:
            worst = max(worst, abs(m1 - m0)/m0)
    # masses are written with 8 digits
    return worst <= 1e-7, "mass to %.1e" % worst


def main():
    work, mode = sys.argv[1:3]
    rest = sys.argv[3:]
    md = rest.pop(0) if rest and "=" not in rest[0] else None
    BASE.update(a.split("=", 1) for a in rest)
    rows = []
    for name, fast, changes, bedChanges, note in corners():
        if mode == "fast" and not fast:
            continue
        r = run_corner(work, name, changes, bedChanges, STEPS[mode])
        r["note"] = note
        rows.append(r)
        if r.get("refused"):
            print("  %s %-15s %-45s %s" % ("ok  " if r["ok"] else "FAIL", name, note, r["detail"]),
                  flush=True)
            continue
        print("  %s %-15s %-45s ends %s, max theta %.3f (<= %.2f), %s, %s; U %s m/s, dt/tau %.2g" % (
            "ok  " if r["ok"] else "FAIL", name, note, "yes" if r["ended"] else "NO",
            r["thetaMax"], ALPHA_PACKED + TOL, "counts kept" if r["conserved"] else "COUNTS CHANGED",
            r["detail"], r["U"], r["dt"]/r["tau"]), flush=True)
    nOk = sum(r["ok"] for r in rows)
    if md:
        lines = ["# Stability matrix (`validation/stability/Allvalidate`)", "",
                 "Each corner changes one thing of the base case (`python/blendedMPPIC/stability.py`: 1/2 mm glass,"
                 " 20 x 20 x 100 mm air box, 2 x 2 x 10 cells, bed alpha 0.55 in the lower 40 mm, gas"
                 " 1.5 U_mf, BAM split on implicit, smoothStep 0.35-0.55, %d steps of 2e-4 s, or of the"
                 " corner's dt)." % STEPS[mode] +
                 " Pass: the run ends with no NaN, max cell volume fraction <= %.2f, per-type parcel"
                 " count and mass kept. tau: Stokes drag time of the smaller type with Wen-Yu's"
                 " alpha_c^2.65, at the initial bed. A refused corner passes when the solver stops at"
                 " start-up with a FatalIOError naming the entry." % (ALPHA_PACKED + TOL), "",
                 "| corner | what | U [m/s] | dt/tau | steps | ends | max theta | per-type count, mass | result |",
                 "|---|---|---|---|---|---|---|---|---|"]
        for r in rows:
            if r.get("refused"):
                lines.append("| %s | %s | %s | %.2g | - | stops at start-up | - | %s | %s |" % (
                    r["name"], r["note"], r["U"], r["dt"]/r["tau"], r["detail"],
                    "pass" if r["ok"] else "**FAIL**"))
                continue
            lines.append("| %s | %s | %s | %.2g | %d | %s | %.3f | %s | %s |" % (
                r["name"], r["note"], r["U"], r["dt"]/r["tau"], r["steps"],
                "yes" if r["ended"] else "no", r["thetaMax"],
                ("kept, " if r["conserved"] else "CHANGED, ") + r["detail"],
                "pass" if r["ok"] else "**FAIL**"))
        lines += ["", "%d of %d corners pass." % (nOk, len(rows))]
        open(md, "w").write("\n".join(lines) + "\n")
    print("%d of %d corners pass" % (nOk, len(rows)))
    sys.exit(0 if nOk == len(rows) else 1)


if __name__ == "__main__":
    main()
