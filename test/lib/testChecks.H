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

Description
    The checks of the test programs: check() prints one line per check
    with its number and tolerance; checksDone() prints "N of M checks
    passed" (the line the test's run script shows) and gives the exit
    status.

\*---------------------------------------------------------------------------*/

#ifndef testChecks_H
#define testChecks_H

#include "scalar.H"
#include "IOstreams.H"
#include <limits>

// machine epsilon: the unit of the round-off tolerances
static const Foam::scalar eps = std::numeric_limits<Foam::scalar>::epsilon();

static Foam::label nFail = 0;
static Foam::label nCheck = 0;

static void check
(
    const bool ok,
    const Foam::string& what,
    const Foam::scalar value,
    const Foam::scalar tol
)
{
    ++nCheck;
    if (!ok) ++nFail;
    Foam::Info<< (ok ? "  ok    " : "  FAIL  ") << what.c_str() << ": "
        << value << " (tolerance " << tol << ")" << Foam::endl;
}

static int checksDone()
{
    Foam::Info<< Foam::nl << (nCheck - nFail) << " of " << nCheck
        << " checks passed" << Foam::endl;
    return nFail ? 1 : 0;
}

#endif

// ************************************************************************* //
