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
    Foam::basicBlendedMPPICCloud

Description
    The stock MPPIC cloud (MPPICCloud::motion unchanged) of
    basicBlendedMPPICParcel: the cloud type of blendedMPPICFoam.

\*---------------------------------------------------------------------------*/

#ifndef basicBlendedMPPICCloud_H
#define basicBlendedMPPICCloud_H

#include "Cloud.H"
#include "KinematicCloud.H"
#include "MPPICCloud.H"
#include "basicBlendedMPPICParcel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    typedef MPPICCloud
    <
        KinematicCloud
        <
            Cloud
            <
                basicBlendedMPPICParcel
            >
        >
    > basicBlendedMPPICCloud;
}

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
