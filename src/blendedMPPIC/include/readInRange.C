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

#include "readInRange.H"
#include "IOmanip.H"
#include "Switch.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::Ostream& Foam::operator<<(Ostream& os, const allowedRange& r)
{
    os  << (r.lowerOpen ? "(" : "[") << r.lower << ", " << r.upper
        << (r.upperOpen ? ")" : "]");
    return os;
}


namespace Foam
{
namespace
{

scalar checked
(
    const dictionary& dict,
    const word& key,
    const scalar v,
    const allowedRange& range,
    const string& note
)
{
    if (!range.contains(v))
    {
        FatalIOErrorInFunction(dict)
            << setprecision(6) << key << " = " << v << " in " << dict.name()
            << " is out of range: allowed " << range
            << (note.empty() ? "" : " ") << note.c_str()
            << exit(FatalIOError);
    }
    return v;
}

} // End anonymous namespace
} // End namespace Foam


Foam::scalar Foam::readInRange
(
    const dictionary& dict,
    const word& key,
    const allowedRange& range,
    const string& note
)
{
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << setprecision(6) << "missing keyword '" << key << "' in "
            << dict.name() << "; allowed range " << range
            << (note.empty() ? "" : " ") << note.c_str()
            << exit(FatalIOError);
    }
    return checked(dict, key, dict.get<scalar>(key), range, note);
}


Foam::scalar Foam::readInRange
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const allowedRange& range
)
{
    return checked
    (
        dict, key, dict.lookupOrDefault<scalar>(key, deflt), range, string()
    );
}


const Foam::dictionary& Foam::readSubDict
(
    const dictionary& dict,
    const word& name,
    const string& note
)
{
    if (!dict.isDict(name))
    {
        FatalIOErrorInFunction(dict)
            << "missing sub-dictionary '" << name << "' in " << dict.name()
            << (note.empty() ? "" : " ") << note.c_str()
            << exit(FatalIOError);
    }
    return dict.subDict(name);
}


bool Foam::readSwitch
(
    const dictionary& dict,
    const word& key,
    const bool deflt
)
{
    const word dfl(deflt ? "on" : "off");
    const word value(dict.lookupOrDefault<word>(key, dfl));
    const Switch s(value, true);
    if (!s.valid())
    {
        FatalIOErrorInFunction(dict)
            << key << " " << value << " in " << dict.name()
            << " is not a switch; allowed on, off (default " << dfl.c_str()
            << ")" << exit(FatalIOError);
    }
    return s;
}


void Foam::checkKeywords
(
    const dictionary& dict,
    const wordList& allowed,
    const string& what
)
{
    for (const entry& e : dict)
    {
        const word& key = e.keyword();
        bool known = allowed.found(key);
        for (const word& a : allowed)
        {
            if (known)
            {
                break;
            }
            // "*Coeffs": any keyword that ends in "Coeffs"
            if (a.size() > 1 && a[0] == '*')
            {
                known = key.size() > a.size() - 1 && key.ends_with(a.substr(1));
            }
        }
        if (!known)
        {
            FatalIOErrorInFunction(dict)
                << "unknown keyword '" << key << "' in " << dict.name()
                << (what.empty() ? "" : " (") << what.c_str()
                << (what.empty() ? "" : ")") << "; allowed " << allowed
                << exit(FatalIOError);
        }
    }
}


// ************************************************************************* //
