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
    dUForce_(p.dUForce_),
    DDt_(p.DDt_),
    dUHeld_(p.dUHeld_)
{}


template<class ParcelType>
Foam::BlendedMPPICParcel<ParcelType>::BlendedMPPICParcel
(
    const BlendedMPPICParcel<ParcelType>& p,
    const polyMesh& mesh
)
:
    ParcelType(p, mesh),
    dUForce_(p.dUForce_),
    DDt_(p.DDt_),
    dUHeld_(p.dUHeld_)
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
        DDt_ = 0;
    }

    if
    (
        td.part() == trackingData::tpCorrectTrack
     && parcelRequests::of(cloud.packingModel()).keepWallImpulse()
    )
    {
        return correctionMove(cloud, td, trackTime);
    }

    return ParcelType::move(cloud, td, trackTime);
}


template<class ParcelType>
template<class TrackCloudType>
bool Foam::BlendedMPPICParcel<ParcelType>::correctionMove
(
    TrackCloudType& cloud,
    trackingData& td,
    const scalar trackTime
)
{
    // The move of KinematicParcel, bypassing MPPICParcel's correction
    // case: with U = UCorrect during it, a patch interaction reflects the
    // correction velocity, and the swap back keeps what it did
    typedef typename ParcelType::KinematicParcel kinematicType;

    td.switchProcessor = false;
    const scalar f = this->stepFraction();
    const scalar a = this->age();

    Swap(this->U(), this->UCorrect());
    kinematicType::move(cloud, td, trackTime);
    Swap(this->U(), this->UCorrect());

    this->U() += (this->stepFraction() - f)*this->UCorrect();
    this->age() = a;

    return td.keepParticle;
}


template<class ParcelType>
void Foam::BlendedMPPICParcel<ParcelType>::absorbNormal(const vector& U0)
{
    // A correction is a displacement that relieves packing, not a
    // collision: the wall takes its normal part instead of reflecting it,
    // and no friction acts on its tangential part.  The face's normal and
    // its motion from the particle (the cloud's patchData adds only the
    // wall's tangential velocity, and instantiating it here would put a
    // copy in the solver that the libraries' calls then bind to)
    vector nw, Up;
    this->patchData(nw, Up);
    const scalar Un = (U0 - Up) & nw;
    if (Un > 0)
    {
        this->U() = U0 - Un*nw;
    }
}


template<class ParcelType>
template<class TrackCloudType>
bool Foam::BlendedMPPICParcel<ParcelType>::hitPatch
(
    TrackCloudType& cloud,
    trackingData& td
)
{
    // In the correction move U holds the correction velocity (swapped)
    const label patchi = this->patch();
    const vector U0 = this->U();
    const bool handled = ParcelType::hitPatch(cloud, td);

    // wallImpulse absorb, where the patch interaction acted (not at a
    // processor face)
    if
    (
        handled
     && td.part() == trackingData::tpCorrectTrack
     && td.keepParticle
     && this->active()
     && parcelRequests::of(cloud.packingModel()).absorbWallCorrection()
    )
    {
        absorbNormal(U0);
    }

    patchImpulses* J =
        this->mesh().template getObjectPtr<patchImpulses>
        (
            patchImpulses::registryName(cloud.name())
        );
    if (J)
    {
        J->add
        (
            patchi,
            td.part() == trackingData::tpCorrectTrack,
            this->nParticle()*this->mass()*(U0 - this->U())
        );
    }
    return handled;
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
    if (td.part() != trackingData::tpLinearTrack)
    {
        // Forces are off in the correction passes, but calc still runs
        // (constrainDirection can nudge U on reduced-dimension meshes)
        ParcelType::calc(cloud, td, dt);
        return;
    }

    // The cloud's own packing model says whether to record the drag
    if (parcelRequests::of(cloud.packingModel()).recordDrag())
    {
        // Sp of the coupled forces, as KinematicParcel::calcVelocity
        // evaluates it at the start of the sub-step
        typename TrackCloudType::parcelType& p =
            static_cast<typename TrackCloudType::parcelType&>(*this);
        const scalar mass = this->mass();
        const scalar Re = this->Re(td);
        const forceSuSp Fcp =
            cloud.forces().calcCoupled(p, td, dt, mass, Re, td.muc());
        DDt_ += dt*Fcp.Sp()/cloud.forces().massEff(p, td, mass);
    }

    const vector U0 = this->U();
    ParcelType::calc(cloud, td, dt);
    dUForce_ += this->U() - U0;
}


// * * * * * * * * * * * * * * IOStream operators  * * * * * * * * * * * * * //

#include "BlendedMPPICParcelIO.C"

// ************************************************************************* //
