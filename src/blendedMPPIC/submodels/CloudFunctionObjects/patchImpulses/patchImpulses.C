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

#include "patchImpulses.H"
#include "Pstream.H"
#include "Time.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(patchImpulses, 0);
}


// * * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

Foam::tmp<Foam::vectorField> reduced(const Foam::vectorField& f)
{
    Foam::tmp<Foam::vectorField> tsum(new Foam::vectorField(f));
    Foam::Pstream::listCombineGather(tsum.ref(), Foam::plusEqOp<Foam::vector>());
    Foam::Pstream::listCombineScatter(tsum.ref());
    return tsum;
}

}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::patchImpulses::patchImpulses
(
    const polyMesh& mesh,
    const word& cloudName
)
:
    regIOobject
    (
        IOobject
        (
            registryName(cloudName),
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE
        )
    ),
    track_(mesh.boundaryMesh().nNonProcessor(), Zero),
    correction_(mesh.boundaryMesh().nNonProcessor(), Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::tmp<Foam::vectorField> Foam::patchImpulses::track() const
{
    return reduced(track_);
}


Foam::tmp<Foam::vectorField> Foam::patchImpulses::correction() const
{
    return reduced(correction_);
}


void Foam::patchImpulses::reset()
{
    track_ = Zero;
    correction_ = Zero;
}


// ************************************************************************* //
