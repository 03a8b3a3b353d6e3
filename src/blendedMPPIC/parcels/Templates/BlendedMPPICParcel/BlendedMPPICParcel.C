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

#include "BlendedMPPICParcel.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::BlendedMPPICParcel<ParcelType>::BlendedMPPICParcel
(
    const BlendedMPPICParcel<ParcelType>& p
)
:
    ParcelType(p),
    dUForce_(p.dUForce_)
{}


template<class ParcelType>
Foam::BlendedMPPICParcel<ParcelType>::BlendedMPPICParcel
(
    const BlendedMPPICParcel<ParcelType>& p,
    const polyMesh& mesh
)
:
    ParcelType(p, mesh),
    dUForce_(p.dUForce_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
template<class TrackCloudType>
bool Foam::BlendedMPPICParcel<ParcelType>::move
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    // Cloud::move zeroes stepFraction at the start of every pass; a parcel
    // arriving from another processor has stepFraction > 0 and keeps its sum
    if
    (
        td.part() == trackingData::tpLinearTrack
     && this->stepFraction() == 0
    )
    {
        dUForce_ = Zero;
    }

    return ParcelType::move(cloud, td, trackTime);
}


template<class ParcelType>
template<class TrackCloudType>
void Foam::BlendedMPPICParcel<ParcelType>::calc
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar dt
)
{
    const vector U0 = this->U();

    ParcelType::calc(cloud, td, dt);

    // In the correction passes the forces are off, but calc still runs
    // (constrainDirection can nudge U on reduced-dimension meshes)
    if (td.part() == trackingData::tpLinearTrack)
    {
        dUForce_ += this->U() - U0;
    }
}


// * * * * * * * * * * * * * * IOStream operators  * * * * * * * * * * * * * //

#include "BlendedMPPICParcelIO.C"

// ************************************************************************* //
