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

Class
    Foam::innerPackingModel

Description
    What the blended acceleration model asks of its inner packing model
    (the contact stress it wraps), beside the parcel requests
    (parcelRequests): the close pack of its particle stress, where the
    blending weight reaches 1, and the face flux of its correction, which
    the face crossing limit bounds the crossing volume by.

    A packing model that derives from this class (boundedImplicit) can be
    BAM's inner model with no change to BlendedAcceleration; v1912's own
    models cannot derive from it, so stockInner answers for those BAM
    accepts (implicit, none).

SourceFiles
    innerPackingModel.H

\*---------------------------------------------------------------------------*/

#ifndef innerPackingModel_H
#define innerPackingModel_H

#include "surfaceFieldsFwd.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class innerPackingModel
{
public:

    virtual ~innerPackingModel() = default;

    //- Close pack of the particle stress (in (0, 1))
    virtual scalar alphaPacked() const = 0;

    //- Whether the model has face fluxes of its correction
    virtual bool hasCorrectionFlux() const = 0;

    //- The volumetric face flux of its correction, after its
    //  cacheFields(true) of the step
    virtual const surfaceScalarField& correctionFlux() const = 0;
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
