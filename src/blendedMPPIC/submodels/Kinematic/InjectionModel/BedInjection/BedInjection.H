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
    Foam::BedInjection

Group
    grpLagrangianIntermediateInjectionSubModels

Description
    Fills a box of the mesh at t = 0 with a bed of one or more particle
    types, each with its own diameter, material density, parcel size and
    typeId: well mixed, or layered in a given order, at a target particle
    volume fraction.  For binary (and wider) mixtures in one cloud, which
    the stock injectors of v1912 cannot set up: they give every parcel the
    cloud's rho0 and the model's injectorID.

    Parcel positions are drawn from the given seed, identically on every
    processor, in the box (or in each type's layer): stratified (default)
    puts each parcel at a random point of its own randomly chosen site of a
    near-cubic lattice of about as many sites as parcels, so cell volume
    fractions scatter little (a packed bed starts packed, not above close
    pack in some cells); random is uniform (Poisson) placement.  Each
    processor keeps the parcels in its part of the mesh, so a parallel run
    starts from the same bed as a serial one.  The number of parcels of a
    type is round(fraction alpha V_box/(nParticle pi d^3/6)).

Usage
    In constant/kinematicCloudProperties, subModels.injectionModels:
    \verbatim
    bed
    {
        type            bedInjection;
        box             (0 0 0) (0.15 0.015 0.15);  // min, max corners [m]
        alpha           0.59;       // particle volume fraction, (0, 0.9]
        arrangement     mixed;      // mixed | layered
        placement       stratified; // stratified (default) | random
        jitter          1;          // stratified: share of its site over
                                    // which a parcel is placed at random,
                                    // [0, 1], default 1; 0: site centres
        layers          (jetsam flotsam);   // layered: bottom to top
        seed            1;          // optional, default 1
        U0              (0 0 0);    // optional, default (0 0 0)

        types
        {
            flotsam
            {
                typeId      0;      // >= 0, distinct
                d           1.5e-3; // diameter [m], > 0
                rho         2524;   // material density [kg/m3], > 0
                fraction    0.5;    // share of the particle volume, (0, 1]
                nParticle   5;      // particles per parcel, >= the
                                    // minParticlesPerParcel (default 1)
            }
            jetsam
            {
                typeId      1;
                d           2.5e-3;
                rho         2524;
                fraction    0.5;
                nParticle   1;
            }
        }
    }
    \endverbatim
    The fractions must add up to 1.  The stock InjectionModel keywords
    (SOI, massTotal, parcelBasisType, nParticle) are not needed: the bed
    is placed at t = 0 with each type's own nParticle.

SourceFiles
    BedInjection.C

\*---------------------------------------------------------------------------*/

#ifndef BedInjection_H
#define BedInjection_H

#include "InjectionModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class BedInjection Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class BedInjection
:
    public InjectionModel<CloudType>
{
public:

    //- One particle type of the bed
    struct particleType
    {
        word name;
        label typeId;
        scalar d;
        scalar rho;
        scalar fraction;
        scalar nParticle;
    };


private:

    // Private data

        //- The types
        List<particleType> types_;

        //- Initial velocity
        const vector U0_;

        //- Parcel positions (those on this processor after updateMesh)
        List<point> positions_;

        //- Type index of each parcel
        labelList typeOf_;

        //- Cell, tetFace, tetPt of each parcel
        labelList cells_, tetFaces_, tetPts_;

        //- Type index of the parcel being injected (for nParticle)
        label current_;

        //- The parcel being injected, between setProperties and
        //  setNumberOfParticles (see there)
        typename CloudType::parcelType* parcel_;


    // Private Member Functions

        //- The dictionary with the base class's keywords filled in
        static dictionary withDefaults(const dictionary& dict);

        //- Read and check the types
        void readTypes();

        //- n positions in the box lo-hi, in random order: uniform random,
        //  or stratified (one per randomly chosen site of a lattice, at
        //  random within the share jitter of the site about its centre)
        static List<point> place
        (
            const point& lo,
            const point& hi,
            const label n,
            const bool stratified,
            const scalar jitter,
            Random& rnd
        );

        //- Type index of each of the mixed bed's stratified positions,
        //  n[k] of type k, the composition the same in every layer
        static labelList dealTypes
        (
            const UList<point>& positions,
            const labelList& n,
            const labelList& order,
            const boundBox& box,
            Random& rnd
        );

        //- Draw the positions of all parcels (same on every processor)
        void generate();


protected:

        //- Each type's own number of particles per parcel
        virtual scalar setNumberOfParticles
        (
            const label parcels,
            const scalar volumeFraction,
            const scalar diameter,
            const scalar rho
        );


public:

    //- Runtime type information
    TypeName("bedInjection");


    // Constructors

        //- Construct from dictionary
        BedInjection
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        BedInjection(const BedInjection<CloudType>& im) = default;

        //- Construct and return a clone
        virtual autoPtr<InjectionModel<CloudType>> clone() const
        {
            return autoPtr<InjectionModel<CloudType>>
            (
                new BedInjection<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~BedInjection() = default;


    // Member Functions

        //- The types, as read
        const List<particleType>& types() const
        {
            return types_;
        }

        //- Keep the parcels on this processor's part of the mesh
        virtual void updateMesh();

        //- All parcels at t = 0
        scalar timeEnd() const;

        virtual label parcelsToInject(const scalar time0, const scalar time1);

        virtual scalar volumeToInject(const scalar time0, const scalar time1);

        virtual void setPositionAndCell
        (
            const label parcelI,
            const label nParcels,
            const scalar time,
            vector& position,
            label& cellOwner,
            label& tetFacei,
            label& tetPti
        );

        //- Diameter, density, velocity and typeId of the parcel
        virtual void setProperties
        (
            const label parcelI,
            const label nParcels,
            const scalar time,
            typename CloudType::parcelType& parcel
        );

        virtual bool fullyDescribed() const
        {
            return false;
        }

        virtual bool validInjection(const label)
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "BedInjection.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
