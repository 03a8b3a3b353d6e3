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

\*---------------------------------------------------------------------------*/

#include "boundedHarrisCrighton.H"
#include "readInRange.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace ParticleStressModels
{
    defineTypeNameAndDebug(boundedHarrisCrighton, 0);

    addToRunTimeSelectionTable
    (
        ParticleStressModel,
        boundedHarrisCrighton,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::Pair<Foam::scalar>
Foam::ParticleStressModels::boundedHarrisCrighton::atAlpha
(
    const scalar a
) const
{
    const scalarField one(1, a), zero(1, Zero);
    return Pair<scalar>
    (
        HarrisCrighton::tau(one, zero, zero)()[0],
        HarrisCrighton::dTaudTheta(one, zero, zero)()[0]
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ParticleStressModels::boundedHarrisCrighton::boundedHarrisCrighton
(
    const dictionary& dict
)
:
    HarrisCrighton(dict),
    alphaBound_
    (
        readInRange
        (
            dict, "alphaBound",
            (alphaPacked_ - dict.get<scalar>("eps"))
           /(1 - dict.get<scalar>("eps")),
            allowedRange{0, 1, true, true}
        )
    ),
    tauBound_(0),
    dTauBound_(0)
{
    checkKeywords
    (
        dict,
        {"type", "alphaPacked", "pSolid", "beta", "eps", "alphaBound"},
        "particleStressModel " + typeName
    );

    const Pair<scalar> b(atAlpha(alphaBound_));
    tauBound_ = b.first();
    dTauBound_ = b.second();

    // Below the branch point the bound cuts into the physical stress: a
    // packed bed is then held by the tangent, softer than HarrisCrighton
    const scalar eps = dict.get<scalar>("eps");
    const scalar branch = (alphaPacked_ - eps)/(1 - eps);
    if (alphaBound_ < branch - 1e-6)
    {
        WarningInFunction
            << "alphaBound " << alphaBound_ << " in " << dict.name()
            << " is below HarrisCrighton's branch point " << branch
            << " (alphaPacked " << alphaPacked_ << ", eps " << eps
            << "): from " << alphaBound_ << " on the stress rises only"
            << " linearly, so a packed bed compresses past alphaPacked"
            << " (the settling column's stock model: cells to about 0.73)"
            << endl;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::Field<Foam::scalar>>
Foam::ParticleStressModels::boundedHarrisCrighton::tau
(
    const Field<scalar>& alpha,
    const Field<scalar>& rho,
    const Field<scalar>& uRms
) const
{
    tmp<Field<scalar>> t(HarrisCrighton::tau(min(alpha, alphaBound_), rho, uRms));
    Field<scalar>& f = t.ref();
    forAll(f, i)
    {
        if (alpha[i] > alphaBound_)
        {
            f[i] = tauBound_ + dTauBound_*(alpha[i] - alphaBound_);
        }
    }
    return t;
}


Foam::tmp<Foam::Field<Foam::scalar>>
Foam::ParticleStressModels::boundedHarrisCrighton::dTaudTheta
(
    const Field<scalar>& alpha,
    const Field<scalar>& rho,
    const Field<scalar>& uRms
) const
{
    return HarrisCrighton::dTaudTheta(min(alpha, alphaBound_), rho, uRms);
}


// ************************************************************************* //
