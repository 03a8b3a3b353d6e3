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

#include "tableBlending.H"
#include "addToRunTimeSelectionTable.H"
#include "readInRange.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace BlendingFunctions
{
    defineTypeNameAndDebug(table, 0);
    addToRunTimeSelectionTable(BlendingFunction, table, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::BlendingFunctions::table::table
(
    const dictionary& dict,
    const scalar alphaPacked
)
:
    BlendingFunction(dict, alphaPacked),
    phi_()
{
    checkKeywords(dict, {"type", "phi", "phiCoeffs"}, "blendingFunction " + typeName);

    if (!dict.found("phi"))
    {
        FatalIOErrorInFunction(dict)
            << setprecision(6) << "missing keyword 'phi' (a Function1 of theta with values in"
            << " [0, 1], not decreasing) in " << dict.name()
            << exit(FatalIOError);
    }
    // A tableFile that is not there: say which keyword points at it (the
    // Function1 itself only says that it cannot open a file)
    if (dict.isDict("phiCoeffs") && dict.subDict("phiCoeffs").found("file"))
    {
        fileName file(dict.subDict("phiCoeffs").get<fileName>("file"));
        file.expand();
        if (!isFile(file))
        {
            FatalIOErrorInFunction(dict)
                << "phi: phiCoeffs.file = " << file << " in " << dict.name()
                << " does not exist (a table of (theta phi) pairs, phi in"
                << " [0, 1], not decreasing)" << exit(FatalIOError);
        }
    }
    phi_ = Function1<scalar>::New("phi", dict);

    // Sampling catches what the user most likely got wrong: a decreasing
    // entry or values outside [0, 1].  Over [0, thetaMax], not [0, 1]:
    // over-packed cells reach theta 1.4-2 (validation/blowUps), and a
    // polynomial that is fine on [0, 1] can leave [0, 1] there
    const label n = 2000;
    scalar prev = -VGREAT, thetaPrev = 0;
    for (label i = 0; i <= n; ++i)
    {
        const scalar theta = thetaMax*scalar(i)/n;
        const scalar v = phi_->value(theta);

        if (!(v >= 0 && v <= 1))
        {
            FatalIOErrorInFunction(dict)
                << setprecision(6) << "phi(" << theta << ") = " << v << ": the values of phi"
                << " must be in [0, 1]" << exit(FatalIOError);
        }
        if (v < prev - SMALL)
        {
            FatalIOErrorInFunction(dict)
                << setprecision(6) << "phi is not monotone: phi(" << theta << ") = " << v
                << " < phi(" << thetaPrev << ") = " << prev
                << "; phi must not decrease with theta" << exit(FatalIOError);
        }
        prev = v;
        thetaPrev = theta;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::BlendingFunctions::table::info(Ostream& os) const
{
    os  << type() << " (" << phi_->type() << ", phi(0) = " << phi_->value(0)
        << ", phi(" << alphaPacked_ << ") = " << phi_->value(alphaPacked_)
        << ")";
}


// ************************************************************************* //
