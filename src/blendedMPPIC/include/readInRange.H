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
    Reading a scalar keyword with a clear FatalIOError: a missing keyword,
    or a value out of its range, names the keyword, the value and the
    allowed range.  One piece of code for every model of the library.

SourceFiles
    readInRange.C

\*---------------------------------------------------------------------------*/

#ifndef readInRange_H
#define readInRange_H

#include "dictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- An interval of allowed values, open or closed at each end
struct allowedRange
{
    scalar lower;
    scalar upper;
    bool lowerOpen;
    bool upperOpen;

    bool contains(const scalar v) const
    {
        return (lowerOpen ? v > lower : v >= lower)
            && (upperOpen ? v < upper : v <= upper);
    }
};

//- Write as (a, b], [a, b) etc.
Ostream& operator<<(Ostream& os, const allowedRange& r);

//- A required keyword in the range; note is added to the messages
scalar readInRange
(
    const dictionary& dict,
    const word& key,
    const allowedRange& range,
    const string& note = string()
);

//- An optional keyword (default deflt) in the range
scalar readInRange
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const allowedRange& range
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
