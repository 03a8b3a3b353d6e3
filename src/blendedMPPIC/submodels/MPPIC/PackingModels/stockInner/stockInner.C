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

#include "stockInner.H"
#include "surfaceFields.H"
#include "IOmanip.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The close pack: implicit's particleStressModel's, or for none BAM's own
Foam::scalar readAlphaPacked
(
    const Foam::word& type,
    const Foam::dictionary& coeffs
)
{
    using namespace Foam;

    const word name(type + "Coeffs");
    const dictionary* psm =
        coeffs.isDict(name)
      ? coeffs.subDict(name).subDictPtr("particleStressModel")
      : nullptr;

    if (psm == nullptr || !psm->found("alphaPacked"))
    {
        if (type == "none" && coeffs.found("alphaPacked"))
        {
            return coeffs.get<scalar>("alphaPacked");
        }
        FatalIOErrorInFunction(coeffs)
            << setprecision(6) << "missing keyword 'alphaPacked' (close pack,"
            << " in (0, 1)): give it in "
            << (
                   type == "none"
                 ? coeffs.name() + " (inner packingModel none)"
                 : coeffs.name() + "." + name + ".particleStressModel"
               )
            << exit(FatalIOError);
    }
    return psm->get<scalar>("alphaPacked");
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

const Foam::wordList& Foam::stockInner::types()
{
    static const wordList names({"implicit", "none"});
    return names;
}


Foam::string Foam::stockInner::allowed()
{
    string s("(");
    for (const word& t : types())
    {
        s += (s.size() > 1 ? " " : "") + t;
    }
    return s + ") or a packing model with the inner interface"
        " innerPackingModel (boundedImplicit)";
}


Foam::stockInner::stockInner
(
    const word& type,
    const dictionary& coeffs,
    const objectRegistry& db,
    const word& cloudName
)
:
    type_(type),
    alphaPacked_(readAlphaPacked(type, coeffs)),
    db_(db),
    cloudName_(cloudName)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::surfaceScalarField& Foam::stockInner::implicitFlux
(
    const objectRegistry& db,
    const word& cloudName
)
{
    const word name(cloudName + ":phiCorrect");
    if (!db.foundObject<surfaceScalarField>(name))
    {
        FatalErrorInFunction
            << "the implicit model's face flux " << name
            << " is not on the mesh (before its first cacheFields?)"
            << exit(FatalError);
    }
    return db.lookupObject<surfaceScalarField>(name);
}


const Foam::surfaceScalarField& Foam::stockInner::correctionFlux() const
{
    if (!hasCorrectionFlux())
    {
        FatalErrorInFunction
            << "the inner packing model " << type_
            << " has no face flux of its correction" << exit(FatalError);
    }
    return implicitFlux(db_, cloudName_);
}


// ************************************************************************* //
