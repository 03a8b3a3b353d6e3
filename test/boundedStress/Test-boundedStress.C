/*---------------------------------------------------------------------------*\
  =========                 |
  \\      /  F ield         | blendedMPPIC: blended acceleration model for
   \\    /   O peration     | OpenFOAM's MP-PIC
    \\  /    A nd           |
     \\/     M anipulation  |
-------------------------------------------------------------------------------
License
    This file is part of blendedMPPIC, an extension of OpenFOAM (ESI v1912).

    blendedMPPIC is free software: you can redistribute it and/or modify it
    under the terms of the GNU General Public License as published by the
    Free Software Foundation, either version 3 of the License, or (at your
    option) any later version. See <http://www.gnu.org/licenses/>.

Application
    Test-boundedStress

Description
    The bounded particle stress (boundedHarrisCrighton) on theta in
    [1e-4, 2] (from the implicit model's alphaMin),
    for the tutorials' eps 1e-2 and the settling column's 1e-7:
    - below alphaBound it is v1912's HarrisCrighton, to round-off;
    - dTau/dTheta is finite, positive, and never above its value at
      alphaBound; v1912's exceeds that by more than 1e10 somewhere in
      [1, 2] (so the check can fail);
    - tau is continuous at alphaBound and its slope beyond is tau'(aB):
      a centred difference of tau matches tau' to O(h^2);
    - the default alphaBound is (alphaPacked - eps)/(1 - eps).
    Selected through ParticleStressModel::New, as a packing model does.
    Exit status 1 on any failure.

\*---------------------------------------------------------------------------*/

#include <sstream>
#include <iomanip>
#include "argList.H"
#include "IStringStream.H"
#include "ParticleStressModel.H"
#include "boundedHarrisCrighton.H"

using namespace Foam;

static label nFail = 0, nCheck = 0;

static std::string str(const scalar x)
{
    std::ostringstream os;
    os << std::setprecision(4) << x;
    return os.str();
}

static void check(const bool ok, const std::string& what)
{
    ++nCheck;
    if (!ok) ++nFail;
    Info<< (ok ? "  ok   " : "  FAIL ") << what.c_str() << nl;
}


static autoPtr<ParticleStressModel> model(const word& type, const scalar eps)
{
    OStringStream os;
    os  << "type " << type << "; alphaPacked 0.65; pSolid 5; beta 2; eps "
        << eps << ";";
    IStringStream is(os.str());
    return ParticleStressModel::New(dictionary(is));
}


int main(int argc, char *argv[])
{
    argList::noParallel();
    argList args(argc, argv, false, false);

    for (const scalar eps : {1e-2, 1e-7})
    {
        Info<< "eps " << eps << nl;
        autoPtr<ParticleStressModel> hc(model("HarrisCrighton", eps));
        autoPtr<ParticleStressModel> b(model("boundedHarrisCrighton", eps));
        const scalar aB =
            dynamic_cast<const ParticleStressModels::boundedHarrisCrighton&>
            (b()).alphaBound();
        const scalar aB0 = (0.65 - eps)/(1 - eps);
        check
        (
            mag(aB - aB0) < 4*SMALL,
            "default alphaBound " + str(aB) + " = (0.65 - eps)/(1 - eps)"
        );

        // theta on [0, 2]: a fine grid plus the points about alphaBound
        const label n = 2001;
        scalarField a(n + 2);
        // from the implicit model's alphaMin: HarrisCrighton's tau' has beta/a
        forAll(a, i) { a[i] = 1e-4 + (2.0 - 1e-4)*i/(n - 1); }
        a[n] = aB*(1 - 1e-12);
        a[n + 1] = aB*(1 + 1e-12);
        const scalarField zero(a.size(), Zero);

        const scalarField tHC(hc->tau(a, zero, zero));
        const scalarField dHC(hc->dTaudTheta(a, zero, zero));
        const scalarField tB(b->tau(a, zero, zero));
        const scalarField dB(b->dTaudTheta(a, zero, zero));

        const scalarField aOne(1, aB), zOne(1, Zero);
        const scalar dBound = hc->dTaudTheta(aOne, zOne, zOne)()[0];
        const scalar tBound = hc->tau(aOne, zOne, zOne)()[0];

        scalar relBelow = 0, dMax = 0, hcMax = 0;
        bool finite = true, positive = true;
        forAll(a, i)
        {
            if (a[i] > 0 && a[i] <= aB)
            {
                relBelow = max(relBelow, mag(tB[i] - tHC[i])/max(tHC[i], VSMALL));
                relBelow = max(relBelow, mag(dB[i] - dHC[i])/max(dHC[i], VSMALL));
            }
            finite = finite && std::isfinite(tB[i]) && std::isfinite(dB[i]);
            positive = positive && dB[i] > 0;
            dMax = max(dMax, dB[i]);
            if (a[i] >= 1) hcMax = max(hcMax, dHC[i]);
        }
        check(relBelow <= 4*SMALL, "equal to HarrisCrighton below alphaBound: max rel diff " + str(relBelow));
        check(finite && positive, "tau, tau' finite and tau' > 0 on [1e-4, 2]");
        check
        (
            dMax <= dBound*(1 + 4*SMALL),
            "max tau' on [1e-4, 2] " + str(dMax) + " <= tau'(aB) " + str(dBound)
        );
        check
        (
            hcMax > 1e10*dBound,
            "v1912's tau' on [1, 2] reaches " + str(hcMax) + " (> 1e10 tau'(aB))"
        );

        // Continuity at aB and slope beyond it: relative jump across
        // aB(1 +- 1e-12) is of order tau'/tau aB 1e-12
        const scalar jump = mag(tB[n + 1] - tB[n])/tBound;
        const scalar jumpBound = 4*dBound*aB*1e-12/tBound + 8*SMALL;
        check(jump <= jumpBound, "tau continuous at alphaBound: jump " + str(jump));

        // centred difference of tau against tau' at points on both sides,
        // error O(h^2 tau''') below aB; exact (linear) above
        for (const scalar x : {0.3, 0.6, 1.2, 1.9})
        {
            const scalar h = 1e-5;
            const scalarField p3({x - h, x, x + h}), z3(3, Zero);
            const scalarField t3(b->tau(p3, z3, z3)), d3(b->dTaudTheta(p3, z3, z3));
            const scalar fd = (t3[2] - t3[0])/(2*h);
            const scalar rel = mag(fd - d3[1])/d3[1];
            // truncation h^2/6 tau'''/tau' is below 1e-6 where the
            // denominator is >= 1e-2 (x <= 0.6 with eps 1e-2 is at 0.05);
            // round-off eps tau/(h tau')
            const scalar tol = (x < aB ? 1e-4 : 1e-9);
            check(rel < tol, "tau' = d tau/d theta at " + str(x) + ": rel diff " + str(rel));
        }
    }

    Info<< nl << (nCheck - nFail) << " of " << nCheck << " checks pass" << endl;
    return nFail ? 1 : 0;
}


// ************************************************************************* //
