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

#include "linearBlending.H"
#include "addToRunTimeSelectionTable.H"
#include "readInRange.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace BlendingFunctions
{
    defineTypeNameAndDebug(linear, 0);
    addToRunTimeSelectionTable(BlendingFunction, linear, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::BlendingFunctions::linear::linear
(
    const dictionary& dict,
    const scalar alphaPacked
)
:
    BlendingFunction(dict, alphaPacked),
    theta1_(readInRange("theta1", 0, alphaPacked, false, true)),
    theta2_(readInRange("theta2", 0, alphaPacked, true, false))
{
    // smoothStep too: it has linear's keywords
    checkKeywords(dict, {"type", "theta1", "theta2"}, "blendingFunction");

    if (theta1_ >= theta2_)
    {
        FatalIOErrorInFunction(dict)
            << setprecision(6) << "theta1 = " << theta1_ << " must be below theta2 = " << theta2_
            << ": allowed 0 <= theta1 < theta2 <= alphaPacked = "
            << alphaPacked << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::BlendingFunctions::linear::info(Ostream& os) const
{
    os  << type() << " from theta1 = " << theta1_ << " to theta2 = "
        << theta2_;
}


// ************************************************************************* //
