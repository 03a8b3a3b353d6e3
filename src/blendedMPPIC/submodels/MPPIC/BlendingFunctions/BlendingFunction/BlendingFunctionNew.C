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

// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::BlendingFunction> Foam::BlendingFunction::New
(
    const dictionary& dict,
    const scalar alphaPacked
)
{
    if (!dict.found("type"))
    {
        FatalIOErrorInFunction(dict)
            << "missing keyword 'type' in " << dict.name()
            << "; valid blending functions are "
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInFunction(dict)
            << "Unknown blending function type = " << modelType
            << " (keyword 'type' in " << dict.name() << ")" << nl << nl
            << "Valid blending functions :" << nl
            << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }

    return autoPtr<BlendingFunction>(cstrIter()(dict, alphaPacked));
}


// ************************************************************************* //
