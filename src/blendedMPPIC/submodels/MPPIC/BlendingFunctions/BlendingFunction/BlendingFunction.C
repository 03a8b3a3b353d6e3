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

#include "BlendingFunction.H"
#include "readInRange.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(BlendingFunction, 0);
    defineRunTimeSelectionTable(BlendingFunction, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::BlendingFunction::BlendingFunction
(
    const dictionary& dict,
    const scalar alphaPacked
)
:
    dict_(dict),
    alphaPacked_(alphaPacked)
{
    if (!(alphaPacked_ > 0 && alphaPacked_ < 1))
    {
        FatalIOErrorInFunction(dict)
            << setprecision(6) << "alphaPacked = " << alphaPacked_ << " (close pack, from the"
            << " packing model) must be in (0, 1)" << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::BlendingFunction::readInRange
(
    const word& key,
    const scalar lower,
    const scalar upper,
    const bool lowerOpen,
    const bool upperOpen
) const
{
    return Foam::readInRange
    (
        dict_,
        key,
        allowedRange{lower, upper, lowerOpen, upperOpen},
        "(alphaPacked = " + Foam::name(alphaPacked_) + ")"
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::scalarField> Foam::BlendingFunction::value
(
    const scalarField& theta
) const
{
    auto tphi = tmp<scalarField>::New(theta.size());
    scalarField& phi = tphi.ref();

    forAll(theta, i)
    {
        phi[i] = value(theta[i]);
    }

    return tphi;
}


// ************************************************************************* //
