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

Typedef
    Foam::basicBlendedMPPICParcel

Description
    Kinematic MPPIC parcel with the forces-only velocity increment that the
    blended acceleration model needs:
    BlendedMPPICParcel<MPPICParcel<KinematicParcel<particle>>>

\*---------------------------------------------------------------------------*/

#ifndef basicBlendedMPPICParcel_H
#define basicBlendedMPPICParcel_H

#include "contiguous.H"
#include "particle.H"
#include "KinematicParcel.H"
#include "MPPICParcel.H"
#include "BlendedMPPICParcel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef BlendedMPPICParcel<MPPICParcel<KinematicParcel<particle>>>
        basicBlendedMPPICParcel;

    //- Contiguous data for basicBlendedMPPICParcel
    template<>
    struct is_contiguous<basicBlendedMPPICParcel> : std::true_type {};
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
