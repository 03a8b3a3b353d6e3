#!/usr/bin/env python3
"""Minimum fluidization velocity from the drag laws of OpenFOAM v1912
(src/lagrangian/intermediate/submodels/Kinematic/ParticleForces/Drag), for
each particle type and for a mixture, as the solver sees it: particles at
rest in a bed of gas volume fraction alphac, superficial gas velocity U
(interstitial U/alphac), drag per unit mass Sp/m (U/alphac) against
g (1 - rhoc/rho) (v1912's gravity force includes buoyancy).  The mixture is
at minimum fluidization when the total drag on all types carries their total
buoyant weight (each type's drag evaluated with its own diameter).

    python3 -m blendedMPPIC.umf --drag WenYuDrag --rhoc 1.2 --mu 1.8e-5 --alphac 0.41 \\
           --type 1.5e-3:2524:0.5 --type 2.5e-3:2524:0.5

(--type d:rho:volumeShare, repeatable).  Also importable: umf(), umfMix().
"""
import argparse
import math

G = 9.81


def cd_re(re):
    """v1912 SphereDrag/WenYuDrag CdRe."""
    return 0.44*re if re > 1000 else 24.0*(1.0 + 0.15*re**0.687)


DRAGS = ("ErgunWenYuDrag", "PlessisMasliyahDrag", "WenYuDrag", "sphereDrag")


def sp_per_mass(law, u_rel, d, rho, alphac, rhoc, mu):
    """Sp/mass of one particle (1/s) at slip |u_rel| (m/s)."""
    re = rhoc*u_rel*d/mu
    if law == "ErgunWenYuDrag" and alphac < 0.8:
        return (150*(1 - alphac)/alphac + 1.75*re)*mu/(alphac*d*d)/rho
    if law in ("WenYuDrag", "ErgunWenYuDrag"):
        return 0.75*cd_re(alphac*re)*mu*alphac**-2.65/(alphac*d*d)/rho
    if law == "PlessisMasliyahDrag":
        c = (1 - alphac)**(1/3)
        a = 26.8*alphac**3/(c*c*(1 - c)*(1 - c*c)**2 + 1e-15)   # + SMALL, as v1912
        b = alphac**2/(1 - c*c)**2
        return (a*(1 - alphac)/alphac + b*re)*mu/(alphac*d*d)/rho
    if law == "sphereDrag":
        return 0.75*cd_re(re)*mu/(d*d)/rho
    raise ValueError("unknown drag law " + law)


def net_force(u, types, law, alphac, rhoc, mu):
    """Drag minus buoyant weight per unit particle volume, summed over the
    types (volume shares w): sum w rho (Sp/m U/alphac - g (1 - rhoc/rho))."""
    f = 0.0
    for d, rho, w in types:
        ur = u/alphac
        f += w*rho*(sp_per_mass(law, ur, d, rho, alphac, rhoc, mu)*ur
                    - G*(1 - rhoc/rho))
    return f


def bisect(f, lo=1e-6, hi=50.0):
    for _ in range(200):
        m = 0.5*(lo + hi)
        if f(m) > 0:
            hi = m
        else:
            lo = m
    return 0.5*(lo + hi)


def umf(d, rho, law="WenYuDrag", alphac=0.41, rhoc=1.2, mu=1.8e-5):
    return bisect(lambda u: net_force(u, [(d, rho, 1.0)], law, alphac, rhoc, mu))


def umfMix(types, law="WenYuDrag", alphac=0.41, rhoc=1.2, mu=1.8e-5):
    return bisect(lambda u: net_force(u, types, law, alphac, rhoc, mu))


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    a.add_argument("--drag", default="WenYuDrag", choices=DRAGS)
    a.add_argument("--rhoc", type=float, default=1.2)
    a.add_argument("--mu", type=float, default=1.8e-5)
    a.add_argument("--alphac", type=float, default=0.41)
    a.add_argument("--type", action="append", required=True,
                   help="d:rho:volumeShare")
    a.add_argument("--value", action="store_true",
                   help="print only the U_mf (m/s): the type's for one type, else the mixture's")
    o = a.parse_args()
    if not 0 < o.alphac < 1:
        a.error("--alphac %g: the gas volume fraction lies in (0, 1)" % o.alphac)
    types = [tuple(float(x) for x in t.split(":")) for t in o.type]
    s = sum(w for _, _, w in types)
    types = [(d, r, w/s) for d, r, w in types]
    if o.value:
        d, r, _ = types[0]
        print("%.4g" % (umf(d, r, o.drag, o.alphac, o.rhoc, o.mu) if len(types) == 1
                        else umfMix(types, o.drag, o.alphac, o.rhoc, o.mu)))
        return
    for d, r, w in types:
        print("type d = %g m, rho = %g kg/m3: U_mf = %.4g m/s"
              % (d, r, umf(d, r, o.drag, o.alphac, o.rhoc, o.mu)))
    print("mixture (%s, alphac %g): U_mf = %.4g m/s"
          % (o.drag, o.alphac, umfMix(types, o.drag, o.alphac, o.rhoc, o.mu)))


if __name__ == "__main__":
    main()
