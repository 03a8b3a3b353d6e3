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
    Reading a keyword with a clear FatalIOError: a missing keyword, a value
    out of its range, a word not among the allowed ones, a keyword the
    dictionary does not know, names the keyword, the value and what is
    allowed.  One piece of code for every model of
    the library.

    v1912 has the parts but not the messages: dictionary::getCheck says
    only "Entry 'x' with invalid input", Enum::get names neither the
    keyword nor the dictionary's entry, and scalarRange has no open or
    half-open intervals ((0, 1], [0, alphaPacked)).  So the look-ups are
    v1912's (dictionary::get, Enum, Switch) and the checks and messages
    ours.

SourceFiles
    readInRange.C

\*---------------------------------------------------------------------------*/

#ifndef readInRange_H
#define readInRange_H

#include "dictionary.H"
#include "Enum.H"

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

//- A required sub-dictionary; note says what needs it
const dictionary& readSubDict
(
    const dictionary& dict,
    const word& name,
    const string& note
);

//- An optional on/off switch, default off unless deflt
bool readSwitch
(
    const dictionary& dict,
    const word& key,
    const bool deflt = false
);

//- Refuse any keyword of dict that is not among allowed, so that a
//  misspelt optional keyword does not fall back to its default; an
//  allowed "*Coeffs" admits every keyword that ends in "Coeffs" (the
//  sub-model dictionaries kept beside the selected one); what names the
//  dictionary's role in the message
void checkKeywords
(
    const dictionary& dict,
    const wordList& allowed,
    const string& what
);

//- A required word that names one of names; what says what it names
template<class EnumType>
EnumType readChoice
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const string& what
)
{
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << "missing keyword '" << key << "' in " << dict.name()
            << "; allowed " << names << exit(FatalIOError);
    }
    const word value(dict.get<word>(key));
    if (!names.found(value))
    {
        FatalIOErrorInFunction(dict)
            << key << " " << value << " in " << dict.name()
            << " is not " << what.c_str() << "; allowed " << names
            << exit(FatalIOError);
    }
    return names.get(value);
}

//- An optional word that names one of names, deflt when it is absent
template<class EnumType>
EnumType readChoice
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const string& what,
    const EnumType deflt
)
{
    return dict.found(key) ? readChoice(dict, key, names, what) : deflt;
}

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
