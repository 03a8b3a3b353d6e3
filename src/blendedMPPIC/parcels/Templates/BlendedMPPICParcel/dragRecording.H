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
    Foam::dragRecording

Description
    What a cloud's packing model tells its BlendedMPPICParcels: whether
    calc() records each parcel's drag coefficient over the step (DDt),
    which costs one more force evaluation per sub-step.  The answer is the
    packing model's, so two clouds with different settings do not share
    it; a packing model that does not derive from this class records none.

\*---------------------------------------------------------------------------*/

#ifndef dragRecording_H
#define dragRecording_H

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class dragRecording
{
public:

    virtual ~dragRecording() = default;

    //- Whether the parcels of this cloud record DDt in the linear track
    virtual bool recordDrag() const = 0;
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
