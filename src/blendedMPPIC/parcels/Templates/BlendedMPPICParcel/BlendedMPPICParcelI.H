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

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
inline Foam::BlendedMPPICParcel<ParcelType>::BlendedMPPICParcel
(
    const polyMesh& mesh,
    const barycentric& coordinates,
    const label celli,
    const label tetFacei,
    const label tetPti
)
:
    ParcelType(mesh, coordinates, celli, tetFacei, tetPti),
    dUForce_(Zero),
    DDt_(0),
    dUHeld_(Zero)
{}


template<class ParcelType>
inline Foam::BlendedMPPICParcel<ParcelType>::BlendedMPPICParcel
(
    const polyMesh& mesh,
    const vector& position,
    const label celli
)
:
    ParcelType(mesh, position, celli),
    dUForce_(Zero),
    DDt_(0),
    dUHeld_(Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class ParcelType>
inline const Foam::vector&
Foam::BlendedMPPICParcel<ParcelType>::dUForce() const
{
    return dUForce_;
}


template<class ParcelType>
inline Foam::vector& Foam::BlendedMPPICParcel<ParcelType>::dUForce()
{
    return dUForce_;
}


template<class ParcelType>
inline Foam::scalar Foam::BlendedMPPICParcel<ParcelType>::DDt() const
{
    return DDt_;
}


template<class ParcelType>
inline Foam::vector& Foam::BlendedMPPICParcel<ParcelType>::dUHeld()
{
    return dUHeld_;
}


// ************************************************************************* //
