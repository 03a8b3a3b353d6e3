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

#include "powerBlending.H"
#include "addToRunTimeSelectionTable.H"
#include "readInRange.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace BlendingFunctions
{
    defineTypeNameAndDebug(power, 0);
    addToRunTimeSelectionTable(BlendingFunction, power, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::BlendingFunctions::power::power
(
    const dictionary& dict,
    const scalar alphaPacked
)
:
    BlendingFunction(dict, alphaPacked),
    n_(readInRange("n", 0, 1000, true, false))
{
    checkKeywords(dict, {"type", "n"}, "blendingFunction " + typeName);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::BlendingFunctions::power::info(Ostream& os) const
{
    os  << type() << " (theta/" << alphaPacked_ << ")^" << n_;
}


// ************************************************************************* //
