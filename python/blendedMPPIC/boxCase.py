#!/usr/bin/env python3
"""Write a small MPPIC test case: a box of gas with parcels of one or more
particle types (one manualInjection model per type, so typeId = type index),
for blendedMPPICFoam or MPPICFoam.

    python3 -m blendedMPPIC.boxCase <caseDir> key=value ...

Keys (defaults in DEFAULTS): box (Lx Ly Lz, m), cells (nx ny nz), nu, rhoc,
Uin (superficial gas velocity through the bottom, 0: closed bottom),
coupled, dt, steps, write (every N steps), drag (a v1912 law, or
modelA:<law>: the law in the model-A force), interpU (the interpolation
of U.air to the parcels, default cellPoint), gravity, packing (a
preset name or 'file:<path>' with the packingModel entries), damping,
isotropy, averaging, packedDamping and faceCrossingLimit (on | off, for the
bam-* presets), stress (the particle stress model: HarrisCrighton,
boundedHarrisCrighton), wallImpulse, maxCo, limiting and densityAverage
(for boundedImplicit, also as BAM's inner model; densityAverage: left out
when empty, the default), rho (particle density), seed, and per type i = 0, 1, ...:
d<i> (diameter), n<i> (parcels), np<i> (nParticle), z<i> (zmin zmax of the
region, m), with the parcels placed uniformly at random (seeded) in it,
U<i> (initial velocity "ux uy uz") and SOI<i> (injection time, s).
injections=<file> replaces the injection models by the file's entries,
cloudFunctions=<file> gives the cloudFunctions entries, topInteraction the
patch interaction of the top (rebound or escape), gasWalls the gas velocity's
condition at the walls (noSlip or slip), carrierVelocity the solver's gas
velocity for the parcels (cell or flux; left out when empty, the default).
Types differ by size only: one cloud has one rho0 in v1912.
"""
import os
import sys
import numpy as np

DEFAULTS = dict(
    box="0.01 0.01 0.01", cells="1 1 1", nu="1e-2", rhoc="1.2", Uin="0",
    coupled="true", dt="2e-5", steps="20", write="0", drag="sphereDrag",
    gravity="true", packing="stockExplicit", damping="none", isotropy="none",
    averaging="basic", rho="2500", seed="1", alphaPacked="0.65", pSolid="10.0", eps="1.0e-7", applyGravity="false", tsm="nonEquilibrium", edamp="0.9",
    application="blendedMPPICFoam", precision="17", decompose="1 1 2",
    topInteraction="rebound", e="0.97", packedDamping="off", faceCrossingLimit="off",
    interpU="cellPoint", stress="HarrisCrighton", wallImpulse="on", maxCo="0.5",
    limiting="none", densityAverage="", gasWalls="noSlip", carrierVelocity="",
)

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  blendedMPPIC test case (python/blendedMPPIC/boxCase.py)
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

"""

STRESS = """        particleStressModel
        {
            type        %(stress)s;
            alphaPacked %(alphaPacked)s;
            pSolid      %(pSolid)s;
            beta        2.0;
            eps         %(eps)s;
        }
"""

EXPLICIT = """explicitCoeffs
    {
%(stress)s        correctionLimitingMethod
        {
            type        absolute;
            e           0.9;
        }
    }
"""

IMPLICIT = """%(name)sCoeffs
    {
        alphaMin        0.0001;
        rhoMin          1.0;
        applyLimiting   true;
        applyGravity    %(applyGravity)s;
%(stress)s%(bounds)s    }
"""

BOUNDS = """        wallImpulse     %(wallImpulse)s;
        maxCorrectionCo %(maxCo)s;
%(density)s%(limiting)s"""


def forces_entries(drag):
    """The drag entry of particleForces: a v1912 law (sphereDrag, WenYuDrag,
    ErgunWenYuDrag, PlessisMasliyahDrag), or modelA:<law>, the law wrapped
    in the model-A force (the fluid pressure gradient on the parcels)."""
    law = drag.split(":", 1)[-1]
    if drag.startswith("modelA:"):
        inner = "sphereDrag {}" if law == "sphereDrag" else law + " { alphac alpha.air; }"
        return "        modelA { p p; alphac alpha.air; %s }\n" % inner
    if law == "sphereDrag":
        return "        sphereDrag;\n"
    return "        %s { alphac alpha.air; }\n" % law


def packing_entries(p):
    """The packingModel entries of subModels for a preset name:
    stockExplicit, stockImplicit, boundedImplicit (keys stress, wallImpulse,
    maxCo, limiting: none | absolute | relative), none, or
    bam-<scheme>-<inner>-<phi> (inner explicit, implicit, boundedImplicit
    or none) with phi one of: zero, one, const<value>,
    smoothStep<t1>:<t2>, linear<t1>:<t2>, power<n>."""
    stress = STRESS % p
    limiting = "" if p["limiting"] == "none" else \
        "        correctionLimitingMethod { type %s; e 0.9; }\n" % p["limiting"]
    density = "" if not p["densityAverage"] else \
        "        densityAverage  %s;\n" % p["densityAverage"]
    bounds = BOUNDS % dict(p, limiting=limiting, density=density)
    coeffs = {"explicit": EXPLICIT % dict(stress=stress),
              "implicit": IMPLICIT % dict(name="implicit", stress=stress,
                                          applyGravity=p["applyGravity"], bounds=""),
              "boundedImplicit": IMPLICIT % dict(name="boundedImplicit", stress=stress,
                                                 applyGravity=p["applyGravity"], bounds=bounds),
              "none": ""}
    name = p["packing"]
    if name.startswith("file:"):
        with open(name[5:]) as f:
            return f.read()
    if name == "stockExplicit":
        return "packingModel explicit;\n\n    " + coeffs["explicit"]
    if name == "stockImplicit":
        return "packingModel implicit;\n\n    " + coeffs["implicit"]
    if name == "boundedImplicit":
        return "packingModel boundedImplicit;\n\n    " + coeffs["boundedImplicit"]
    if name == "none":
        return "packingModel none;\n"
    _, scheme, inner, phi = name.split("-", 3)
    if phi == "zero":
        blend = "type table; phi constant 0;"
    elif phi == "one":
        blend = "type table; phi constant 1;"
    elif phi.startswith("const"):
        blend = "type table; phi constant %s;" % phi[5:]
    elif phi.startswith("smoothStep") or phi.startswith("linear"):
        kind = "smoothStep" if phi.startswith("smoothStep") else "linear"
        t1, t2 = phi[len(kind):].split(":")
        blend = "type %s; theta1 %s; theta2 %s;" % (kind, t1, t2)
    elif phi.startswith("power"):
        blend = "type power; n %s;" % phi[5:]
    else:
        raise SystemExit("boxCase.py: unknown blending preset " + phi)
    extra = "" if inner != "none" else \
        "        alphaPacked     %s;\n" % p["alphaPacked"]
    inner_coeffs = coeffs[inner].replace("\n", "\n    ") if inner != "none" else ""
    return """packingModel blendedAcceleration;

    blendedAccelerationCoeffs
    {
        scheme          %s;
        packedDamping   %s;
        faceCrossingLimit %s;
        packingModel    %s;
%s        %s
        blendingFunction { %s }
    }
""" % (scheme, p["packedDamping"], p["faceCrossingLimit"], inner, extra, inner_coeffs, blend)


def write(case, rel, cls, text):
    path = os.path.join(case, rel)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    loc, obj = os.path.split(rel)
    with open(path, "w") as f:
        f.write(HEADER % (cls, loc, obj) + text +
                "\n// ************************************************************************* //\n")


def main():
    case = sys.argv[1]
    p = dict(DEFAULTS)
    for a in sys.argv[2:]:
        k, v = a.split("=", 1)
        p[k] = v
    Lx, Ly, Lz = (float(x) for x in p["box"].split())
    nx, ny, nz = (int(x) for x in p["cells"].split())
    closed = float(p["Uin"]) == 0
    steps, dt = int(p["steps"]), float(p["dt"])
    every = int(p["write"]) or steps
    types = sorted(int(k[1:]) for k in p if k[0] == "d" and k[1:].isdigit())

    write(case, "system/controlDict", "dictionary", """application     %(application)s;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         %(endTime).12g;
deltaT          %(dt)s;
writeControl    timeStep;
writeInterval   %(every)d;
purgeWrite      0;
writeFormat     ascii;
writePrecision  %(precision)s;
writeCompression off;
timeFormat      general;
timePrecision   12;
runTimeModifiable no;
""" % dict(p, endTime=steps*dt, every=every))

    write(case, "system/blockMeshDict", "dictionary", """scale 1;
vertices
(
    (0 0 0) (%(Lx)g 0 0) (%(Lx)g %(Ly)g 0) (0 %(Ly)g 0)
    (0 0 %(Lz)g) (%(Lx)g 0 %(Lz)g) (%(Lx)g %(Ly)g %(Lz)g) (0 %(Ly)g %(Lz)g)
);
blocks ( hex (0 1 2 3 4 5 6 7) (%(nx)d %(ny)d %(nz)d) simpleGrading (1 1 1) );
edges ();
boundary
(
    top    { type patch; faces ((4 5 6 7)); }
    bottom { type %(bottom)s; faces ((0 3 2 1)); }
    walls  { type wall; faces ((0 4 7 3) (1 2 6 5) (0 1 5 4) (3 7 6 2)); }
);
""" % dict(Lx=Lx, Ly=Ly, Lz=Lz, nx=nx, ny=ny, nz=nz,
           bottom="wall" if closed else "patch"))

    write(case, "system/fvSchemes", "dictionary", """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    default none;
    div(alphaPhi.air,U.air) Gauss linearUpwindV unlimited;
    div(((alpha.air*nuEff.air)*dev2(T(grad(U.air))))) Gauss linear;
    div(phiGByA,kinematicCloud:alpha) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(case, "system/fvSolution", "dictionary", """solvers
{
    "p|pFinal" { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
    "U.air|U.airFinal" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-10; relTol 0; }
    kinematicCloud:alpha { solver PCG; preconditioner DIC; tolerance 1e-10; relTol 0; }
}
PIMPLE
{
    nOuterCorrectors 1;
    nCorrectors     2;
    momentumPredictor yes;
    nNonOrthogonalCorrectors 0;
    pRefCell        0;
    pRefValue       0;
}
""")
    write(case, "system/decomposeParDict", "dictionary", """numberOfSubdomains 2;
method simple;
coeffs { n (%s); }
""" % p["decompose"])

    bottomU = "type noSlip;" if closed else """type interstitialInletVelocity;
        inletVelocity uniform (0 0 %s); value uniform (0 0 %s);
        phi phi.air; alpha alpha.air;""" % (p["Uin"], p["Uin"])
    write(case, "0/U.air", "volVectorField", """dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{
    walls { type %s; }
    bottom { %s }
    top { type pressureInletOutletVelocity; phi phi.air; inletValue uniform (0 0 0); value uniform (0 0 0); }
}
""" % (p["gasWalls"], bottomU))
    write(case, "0/p", "volScalarField", """dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    walls { type fixedFluxPressure; value uniform 0; }
    bottom { type fixedFluxPressure; value uniform 0; }
    top { type fixedValue; value uniform 0; }
}
""")
    write(case, "constant/g", "uniformDimensionedVectorField",
          "dimensions [0 1 -2 0 0 0 0];\nvalue (0 0 %s);\n"
          % ("-9.81" if p["gravity"] == "true" else "0"))
    write(case, "constant/transportProperties", "dictionary",
          "continuousPhase air;\nrho.air %(rhoc)s;\ntransportModel Newtonian;\nnu %(nu)s;\n" % p)
    write(case, "constant/turbulenceProperties.air", "dictionary",
          "simulationType laminar;\n")

    rng = np.random.default_rng(int(p["seed"]))
    injections = []
    for i in types:
        n = int(p["n%d" % i])
        z0, z1 = (float(x) for x in p.get("z%d" % i, "0 %g" % Lz).split())
        # keep a margin from the walls: no parcel starts on a face
        m = 1e-3*min(Lx, Ly, Lz)
        pos = np.column_stack([rng.uniform(m, Lx - m, n), rng.uniform(m, Ly - m, n),
                               rng.uniform(max(z0, m), min(z1, Lz - m), n)])
        write(case, "constant/positions%d" % i, "vectorField",
              "%d\n(\n%s)\n" % (n, "".join("(%.17g %.17g %.17g)\n" % tuple(x) for x in pos)))
        injections.append("""        type%(i)d
        {
            type            manualInjection;
            massTotal       0;
            parcelBasisType fixed;
            nParticle       %(np)s;
            SOI             %(soi)s;
            positionsFile   "positions%(i)d";
            U0              (%(U)s);
            injectorID      %(i)d;
            sizeDistribution
            {
                type        fixedValue;
                fixedValueDistribution { value %(d)s; }
            }
        }
""" % dict(i=i, np=p.get("np%d" % i, "1"), d=p["d%d" % i],
           soi=p.get("SOI%d" % i, "0"), U=p.get("U%d" % i, "0 0 0")))

    if "injections" in p:
        with open(p["injections"]) as f:
            injections = [f.read()]
    if "cloudFunctions" in p:
        with open(p["cloudFunctions"]) as f:
            cloud_functions = f.read()
    else:
        cloud_functions = ""

    forces = forces_entries(p["drag"])
    if p["gravity"] == "true":
        forces += "        gravity;\n"
    damping = p["damping"]
    damping_coeffs = "" if damping == "none" else """
    relaxationCoeffs { timeScaleModel { type %(tsm)s; alphaPacked %(alphaPacked)s; e %(edamp)s; } }
""" % p
    iso = p["isotropy"]
    iso_coeffs = "" if iso == "none" else """
    stochasticCoeffs { timeScaleModel { type isotropic; alphaPacked %s; e 0.9; } }
""" % p["alphaPacked"]

    write(case, "constant/kinematicCloudProperties", "dictionary", """solution
{
    active          true;
    coupled         %(coupled)s;
    transient       yes;
    cellValueSourceCorrection off;
    maxCo           1.0;%(carrier)s
    interpolationSchemes { rho.air cell; U.air %(interpU)s; mu.air cell; }
    averagingMethod %(averaging)s;
    integrationSchemes { U Euler; }
    sourceTerms { schemes { U semiImplicit 1; } }
}

constantProperties
{
    rho0            %(rho)s;
    alphaMax        0.9;
}

subModels
{
    particleForces
    {
%(forces)s    }

    injectionModels
    {
%(injections)s    }

    dispersionModel none;
    patchInteractionModel localInteraction;
    localInteractionCoeffs
    {
        patches
        (
            top    { type %(topInteraction)s; e %(e)s; mu 0.09; }
            bottom { type rebound; e %(e)s; mu 0.09; }
            walls  { type rebound; e %(e)s; mu 0.09; }
        );
    }
    heatTransferModel none;
    surfaceFilmModel none;
    stochasticCollisionModel none;
    radiation off;

    %(packing)s
    dampingModel %(damping)s;
%(damping_coeffs)s
    isotropyModel %(iso)s;
%(iso_coeffs)s
}

cloudFunctions
{
%(cloud_functions)s
}
""" % dict(p, forces=forces, injections="".join(injections),
           cloud_functions=cloud_functions,
           packing=packing_entries(p), damping=damping,
           damping_coeffs=damping_coeffs, iso=iso, iso_coeffs=iso_coeffs,
           carrier="\n    carrierVelocity %s;" % p["carrierVelocity"] if p["carrierVelocity"] else ""))


if __name__ == "__main__":
    main()
