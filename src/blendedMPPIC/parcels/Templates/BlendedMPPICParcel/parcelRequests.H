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
    Foam::parcelRequests

Description
    What a cloud's packing model asks of its BlendedMPPICParcels:
    - recordDrag: calc() records each parcel's drag coefficient over the
      step (DDt), which costs one more force evaluation per sub-step;
    - keepWallImpulse: the correction move keeps a wall rebound (v1912's
      MPPICParcel sets U to the correction for the move and then
      overwrites U, so a rebound during the correction move is lost).
    The answers are the packing model's, so two clouds with different
    settings do not share them; a packing model that does not derive
    from this class asks for neither.

\*---------------------------------------------------------------------------*/

#ifndef parcelRequests_H
#define parcelRequests_H

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class parcelRequests
{
public:

    virtual ~parcelRequests() = default;

    //- Whether the parcels of this cloud record DDt in the linear track
    virtual bool recordDrag() const
    {
        return false;
    }

    //- Whether the correction move keeps wall rebounds
    virtual bool keepWallImpulse() const
    {
        return false;
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
