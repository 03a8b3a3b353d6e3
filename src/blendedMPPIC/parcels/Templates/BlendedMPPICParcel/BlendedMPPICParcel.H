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
    Foam::BlendedMPPICParcel

Group
    grpLagrangianIntermediateParcels

Description
    MPPIC parcel that records its forces-only velocity increment over the
    time step, for the blended acceleration model (BAM).

    The increment dUForce is summed in calc() during the linear-track pass
    only (forces are switched off in the correction passes) and reset at the
    first entry of each linear-track pass.  When the cloud's packing model
    asks for it (parcelRequests: the implicit BAM scheme, packed damping),
    DDt sums dt Sp/massEff of the coupled forces over
    the same sub-steps: the drag coefficient per unit mass times the step.  So it holds drag, gravity and any
    other particle force, but no wall-rebound impulse from a patch
    interaction and no injection velocity.  A parcel that changes processor
    during the pass arrives with stepFraction > 0 and keeps its partial sum,
    which is streamed with it.

    When the packing model asks for it (parcelRequests::keepWallImpulse:
    boundedImplicit with wallImpulse on), the correction move keeps a wall
    rebound: U and UCorrect are swapped around the move, so the patch
    interaction acts on the correction velocity, and the parcel then gets
    the correction as the move left it (the OpenFOAM Foundation's fix of
    its bug 2935, 2018).  v1912's MPPICParcel sets U = (1 - f) UCorrect for
    the move and overwrites U afterwards: the rebound is lost, and a parcel
    that arrived from another processor moves by (1 - f)^2 of its
    correction, not (1 - f).  With wallImpulse absorb
    (parcelRequests::absorbWallCorrection) the wall takes the correction's
    normal component instead: the patch's rebound acts on collisions, and
    a correction only relieves packing.

    With a momentumBudget function object, each patch interaction adds the
    momentum it takes from the parcel to the cloud's patchImpulses, by
    patch and by pass (track or correction move).

    Everything else is MPPICParcel: the stock MPPICCloud::motion() drives it
    unchanged (O'Rourke & Snider, Powder Technol. 256 (2014) 39-51, for BAM).

SourceFiles
    BlendedMPPICParcelI.H
    BlendedMPPICParcel.C
    BlendedMPPICParcelIO.C

\*---------------------------------------------------------------------------*/

#ifndef BlendedMPPICParcel_H
#define BlendedMPPICParcel_H

#include "particle.H"
#include "MPPICParcel.H"
#include "parcelRequests.H"
#include "patchImpulses.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class ParcelType>
class BlendedMPPICParcel;

template<class ParcelType>
Ostream& operator<<
(
    Ostream&,
    const BlendedMPPICParcel<ParcelType>&
);

/*---------------------------------------------------------------------------*\
                     Class BlendedMPPICParcel Declaration
\*---------------------------------------------------------------------------*/

template<class ParcelType>
class BlendedMPPICParcel
:
    public ParcelType
{
public:

    //- Size in bytes of the fields
    static const std::size_t sizeofFields;

    //- The MPPIC tracking data (passes and averages) are used as they are
    typedef typename ParcelType::trackingData trackingData;


protected:

    // Protected data

        //- Velocity increment from the particle forces over the step [m/s]
        vector dUForce_;

        //- Drag coefficient per unit mass times time, over the step [-]
        scalar DDt_;

        //- Velocity increment added after the correction move: the
        //  parcel's share of the momentum that the face crossing limit took
        //  from the parcels of its cell that it held back [m/s]
        vector dUHeld_;


public:

    // Static data members

        //- Runtime type information
        TypeName("BlendedMPPICParcel");

        //- String representation of properties
        AddToPropertyList
        (
            ParcelType,
            " (dUForcex dUForcey dUForcez) DDt (dUHeldx dUHeldy dUHeldz)"
        );


    // Constructors

        //- Construct from mesh, coordinates and topology
        inline BlendedMPPICParcel
        (
            const polyMesh& mesh,
            const barycentric& coordinates,
            const label celli,
            const label tetFacei,
            const label tetPti
        );

        //- Construct from a position and a cell, searching for the rest of
        //  the topology
        inline BlendedMPPICParcel
        (
            const polyMesh& mesh,
            const vector& position,
            const label celli
        );

        //- Construct from Istream
        BlendedMPPICParcel
        (
            const polyMesh& mesh,
            Istream& is,
            bool readFields = true,
            bool newFormat = true
        );

        //- Construct as a copy
        BlendedMPPICParcel(const BlendedMPPICParcel& p);

        //- Construct as a copy
        BlendedMPPICParcel(const BlendedMPPICParcel& p, const polyMesh& mesh);

        //- Construct and return a (basic particle) clone
        virtual autoPtr<particle> clone() const
        {
            return autoPtr<particle>(new BlendedMPPICParcel(*this));
        }

        //- Construct and return a (basic particle) clone
        virtual autoPtr<particle> clone(const polyMesh& mesh) const
        {
            return autoPtr<particle>(new BlendedMPPICParcel(*this, mesh));
        }

        //- Factory class to read-construct particles used for parallel
        //  transfer
        class iNew
        {
            const polyMesh& mesh_;

        public:

            iNew(const polyMesh& mesh)
            :
                mesh_(mesh)
            {}

            autoPtr<BlendedMPPICParcel<ParcelType>> operator()
            (
                Istream& is
            ) const
            {
                return autoPtr<BlendedMPPICParcel<ParcelType>>
                (
                    new BlendedMPPICParcel<ParcelType>(mesh_, is, true)
                );
            }
        };


    // Member Functions

        // Access

            //- Forces-only velocity increment of the current step
            inline const vector& dUForce() const;

            //- Forces-only velocity increment of the current step
            inline vector& dUForce();

            //- Drag coefficient per unit mass times time, current step
            inline scalar DDt() const;

            //- Velocity increment after the correction move
            inline vector& dUHeld();


        // Tracking

            //- Move the parcel; starts a new increment at the first entry
            //  of a linear-track pass
            template<class TrackCloudType>
            bool move
            (
                TrackCloudType& cloud,
                trackingData& td,
                const scalar trackTime
            );

            //- The correction move that keeps wall rebounds
            template<class TrackCloudType>
            bool correctionMove
            (
                TrackCloudType& cloud,
                trackingData& td,
                const scalar trackTime
            );

            //- In the correction move, a wall takes the normal part of
            //  the correction velocity U0 (wallImpulse absorb)
            void absorbNormal(const vector& U0);

            //- A patch interaction (in the correction move, absorbed at
            //  a wall when asked), its impulse added to the cloud's
            //  patchImpulses when a momentumBudget function object made
            //  them
            template<class TrackCloudType>
            bool hitPatch(TrackCloudType& cloud, trackingData& td);

            //- Update the velocity over one sub-step and record the
            //  increment when the forces are on (linear track)
            template<class TrackCloudType>
            void calc
            (
                TrackCloudType& cloud,
                trackingData& td,
                const scalar dt
            );


        // I-O

            //- Read
            template<class CloudType>
            static void readFields(CloudType& c);

            //- Write
            template<class CloudType>
            static void writeFields(const CloudType& c);

            //- Write individual parcel properties to stream
            void writeProperties
            (
                Ostream& os,
                const wordRes& filters,
                const word& delim,
                const bool namesOnly = false
            ) const;

            //- Read particle fields as objects from the obr registry
            template<class CloudType>
            static void readObjects(CloudType& c, const objectRegistry& obr);

            //- Write particle fields as objects into the obr registry
            template<class CloudType>
            static void writeObjects(const CloudType& c, objectRegistry& obr);


    // Ostream Operator

        friend Ostream& operator<< <ParcelType>
        (
            Ostream&,
            const BlendedMPPICParcel<ParcelType>&
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#include "BlendedMPPICParcelI.H"

#ifdef NoRepository
    #include "BlendedMPPICParcel.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
