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
    Foam::PackingModels::BlendedAcceleration

Group
    grpLagrangianIntermediateMPPICPackingSubModels

Description
    Blended acceleration model (BAM) for the particle contact forces in
    dense particle/fluid flows, after

        O'Rourke, P.J., Snider, D.M. (2014). A new blended acceleration
        model for the particle contact forces induced by an interstitial
        fluid in dense particle/fluid flows. Powder Technology 256, 39-51.

    Each parcel's acceleration over the step from the forces (drag,
    buoyant gravity) is blended between its own and the mass-averaged one
    of all parcels of its cell, with a weight phi(theta) of the cell's
    particle volume fraction only (0 dilute, 1 at close pack).  Where
    phi = 1 relative velocities are then kept, not damped; a damping model,
    which acts on each parcel unblended, damps them, and so does the option
    packedDamping: where phi = 1 each parcel's velocity relative to its
    cell's mass-mean relaxes at the parcel's own drag rate (Euler implicit,
    cell momentum unchanged), the damping the drag gave them before the
    blend took it away.  Off by default, so that the model is the
    reconstruction of doc/bam-model.md (A1 exact); on in the settling column
    tutorial (doc/bam-model.md section 5).  The contact stress of an inner, stock packing
    model is applied to each parcel as that model makes it: its correction
    carries the sub-cell structure that keeps a bed from over-packing, and
    the implicit model's is the same for all particles at a location
    already (blending it too let a packed bed over-pack to theta = 1.4).
    Option typeExchange (our addition, default none; a candidate of issue
    38, not used by the tutorials): after the blend each particle type's
    mass-mean velocity in a cell relaxes towards the cell's, Euler
    implicit, at a rate 1/tau that is constant (where theta >= thetaMin)
    or the collision rate of v1912's equilibrium time scale (O'Rourke &
    Snider, Chem. Eng. Sci. 65 (2010) 6014) from the cell's theta, Sauter
    radius and velocity spread: the slip between the types is damped, the
    mixture's velocity fluctuations about each type's mean are not, and
    every cell keeps its particle momentum (BAM::typeExchange).
    Option packingMeasure (our addition, default cell; a candidate of issue
    38, not used by the tutorials): hold takes phi of a held theta that
    rises with the cell's theta at once and relaxes towards it over tau
    when it falls (BAM::holdPacking), so that a cell keeps its emulsion's
    packing for about tau after a bubble has passed; written as
    <cloud>:thetaHoldBAM and read on a restart.
    Option faceCrossingLimit (inner implicit or boundedImplicit model only,
    default off): in the correction pass no more particle volume crosses a
    cell face than the correction's face flux carries, theta phi dt
    (limitFaceCrossing): parcels gather in sheets on cell faces, and
    v1912's correction carries a sheet across its face whole, over-packing
    the next cell; those events moved a settled binary sediment
    (doc/bam-model.md section 5).  The outward velocity it takes from the
    parcels it holds back goes to the parcels of their cell, mass weighted
    (BlendedMPPICParcel's dUHeld, added after the correction move), so each
    cell keeps its particle momentum and the phases theirs.  On in the
    settling column tutorial.
    v1912's explicit model is refused as the inner one: it corrects a parcel
    only when it moves towards denser packing relative to the local mean,
    the blend takes those relative velocities away, and a packed bed then
    over-packs (validation/stability, corner explicitInner).
    Closely packed particles of different size or density then move
    together, as they do in experiments, instead of passing through each
    other.  The blend adds no viscosity or diffusion and conserves the
    particle momentum of every cell.

    What is from the paper (its abstract and introduction): the blend of
    the own and the collective acceleration, phi of volume fraction alone,
    drag, pressure gradient and contact stress implicitly differenced.
    What is our reconstruction (the paper's formulas are not available to
    us): the blending functions and their constants, the collective
    acceleration as the mass average over the cell, both discretisations
    below, and the verification problem A1 (doc/bam-model.md).

    Schemes (the kernel is BAM::splitCorrection / BAM::implicitVelocity):
    - split: after the linear track (implicit own drag) each parcel has a
      velocity increment dU_p (forces only: no damping, no wall rebound,
      no injection velocity; recorded by
      BlendedMPPICParcel).
      It is replaced by dU_p + phi (<dU>_m - dU_p) and the position moved
      by dt times the same correction.  Gas coupling unchanged (the
      correction has zero momentum in every cell).
    - implicit: the drag is implicit inside the blended equation; the gas
      momentum source of each cell is corrected by the change of the drag
      impulse, so that momentum between the phases is conserved.

    Averages are per cell (a parcel belongs to the cell that holds it), and
    theta is the cell-binned volume fraction, independent of the cloud's
    averagingMethod; so the sums are exact and need no communication.
    phi = 0 everywhere gives the inner model's results exactly.

    Needs the parcels of basicBlendedMPPICCloud (solver blendedMPPICFoam).
    Writes the cell fields <cloud>:thetaBAM and <cloud>:phiBAM at write
    times and logs, each step, the mass-weighted mean phi and the fraction
    of parcels at phi = 1.

Usage
    In constant/kinematicCloudProperties, subModels:
    \verbatim
    packingModel    blendedAcceleration;

    blendedAccelerationCoeffs
    {
        scheme          implicit;       // split | implicit
        packedDamping   off;            // on: damp relative velocities
                                        // where phi = 1 (default off)
        faceCrossingLimit off;          // on: no more volume across a face
                                        // than its correction flux carries
                                        // (default off; inner implicit)
        packingMeasure                  // optional (default cell): the
        {                               // theta phi is taken of: cell |
            type        hold;           // hold (tau [s]: held for about
            tau         0.05;           // tau after it falls)
        }
        typeExchange                    // optional (default none): each
        {                               // type's cell-mean velocity relaxes
            type        collision;      // towards the cell's: none |
            e           0.9;            // constant (tau [s], thetaMin) |
        }                               // collision (e in [0, 1))

        packingModel    implicit;       // inner contact-stress model:
                                        // implicit | boundedImplicit | none
                                        // (not explicit: a packed bed
                                        // over-packs on it)
        implicitCoeffs                  // its stock coefficients
        {
            alphaMin        0.0001;
            rhoMin          1.0;
            applyLimiting   true;
            applyGravity    false;
            particleStressModel
            {
                type        HarrisCrighton;
                alphaPacked 0.65;       // close pack, also used by phi
                pSolid      5.0;
                beta        2.0;
                eps         1.0e-2;
            }
        }

        blendingFunction
        {
            type        smoothStep;     // linear | smoothStep | power | table
            theta1      0.40;           // the tutorials': fitted on scene 1
            theta2      0.575;          // (validation/Goldschmidt/calibration)
        }
    }
    \endverbatim

SourceFiles
    BlendedAcceleration.C

\*---------------------------------------------------------------------------*/

#ifndef BlendedAcceleration_H
#define BlendedAcceleration_H

#include "PackingModel.H"
#include "BlendingFunction.H"
#include "volFields.H"
#include "Enum.H"
#include "DynamicList.H"
#include "parcelRequests.H"
#include "innerPackingModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace PackingModels
{

/*---------------------------------------------------------------------------*\
                     Class BlendedAcceleration Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class BlendedAcceleration
:
    public PackingModel<CloudType>,
    public parcelRequests
{
public:

    //- Discretisation of the blended equation
    enum class scheme
    {
        split,
        implicit
    };

    static const Enum<scheme> schemeNames;

    //- The rate at which the types' cell means relax towards the cell's
    //  (typeExchange, our addition)
    enum class exchange
    {
        none,
        constant,
        collision
    };

    static const Enum<exchange> exchangeNames;

    //- The packing phi is taken of (packingMeasure, hold: our addition)
    enum class measure
    {
        cell,
        hold
    };

    static const Enum<measure> measureNames;


private:

    // Private data

        //- The coefficients (blendedAccelerationCoeffs)
        const dictionary coeffs_;

        //- Scheme
        const scheme scheme_;

        //- Damp relative velocities where phi = 1 (packedDamping)
        const bool packedDamping_;

        //- Limit the volume crossing a face (faceCrossingLimit)
        const bool faceLimit_;

        //- typeExchange: its rate, and its coefficients (constant: tau,
        //  thetaMin; collision: e)
        exchange exchange_;
        scalar exchangeTau_;
        scalar exchangeThetaMin_;
        scalar exchangeE_;

        //- packingMeasure: cell or hold, and hold's time tau
        measure measure_;
        scalar holdTau_;

        //- The held theta of each cell (hold only), read on a restart
        autoPtr<volScalarField> thetaHold_;

        //- The inner packing model (contact stress)
        autoPtr<PackingModel<CloudType>> inner_;

        //- What a v1912 inner model cannot answer itself (stockInner);
        //  empty when the inner model has the inner interface
        autoPtr<innerPackingModel> stock_;

        //- The inner model's keepWallImpulse, asked once
        const bool innerWallImpulse_;

        //- The inner model's absorbWallCorrection, asked once
        const bool innerWallAbsorb_;

        //- phi(theta)
        autoPtr<BlendingFunction> blending_;

        //- Cell volume fraction used for phi
        volScalarField theta_;

        //- Blending weight of each cell
        volScalarField phi_;

        //- Per-parcel work arrays of a step, kept between steps
        struct parcelArrays
        {
            DynamicList<label> cell, type;
            DynamicList<scalar> mass, DDt;
            DynamicList<vector> inner, dU, corr, U, u0, dUA, u1;
            DynamicList<point> x;
            DynamicList<scalar> vol, nd2, nd3;

            //- n entries; DDt and U only when drag or exchange, u0 and
            //  dUA only when implicit, x and vol only when limit, type
            //  only when exchange, nd2 and nd3 (sum n d^2, n d^3) only
            //  for the collision rate
            void setSize
            (
                const label n,
                const bool drag,
                const bool implicit,
                const bool limit,
                const bool exchange,
                const bool collision
            );
        };

        parcelArrays work_;


    // Private Member Functions

        //- Inner model's type, refused before it is built if it cannot
        //  be one (explicit, this model)
        static word innerType(const dictionary& coeffs);

        //- The inner packing model
        static autoPtr<PackingModel<CloudType>> newInner
        (
            const dictionary& coeffs,
            CloudType& owner
        );

        //- stockInner for a v1912 inner model, null for one with the
        //  inner interface, FatalIOError for any other
        autoPtr<innerPackingModel> newStockInner() const;

        //- What BAM asks of its inner model (innerPackingModel)
        const innerPackingModel& innerModel() const;

        //- Close pack of the inner model's particle stress, the top of phi
        scalar alphaPacked() const;

        //- Read the optional typeExchange dictionary
        void readExchange();

        //- Read the optional packingMeasure dictionary; for hold, the held
        //  theta of the start time when it was written, else zero
        void readMeasure();

        //- The implicit scheme and the packed damping need each parcel's
        //  drag coefficient over the step (recorded in the linear track)
        bool needsDrag() const
        {
            return scheme_ == scheme::implicit || packedDamping_;
        }

        // The stages of cacheFields(true), in this order; each reads
        // what the ones before it left in work_, theta_ and phi_

            //- One pass over the cloud: each parcel's cell, mass, forces'
            //  increment and inner correction (work_), and each cell's
            //  particle volume (theta_)
            void gather(const scalar dt);

            //- The packing phi is a function of: theta_, the cell's
            //  particle volume fraction, and for hold the held theta
            //  (BAM::holdPacking)
            void packing(const scalar dt);

            //- The blending weight of each cell: phi_ = phi(theta_), or
            //  phi(held theta)
            void weight();

            //- The blend's correction of each parcel (work_.corr), split
            //  or implicit; implicit gives the gas the change of the drag
            //  impulse
            void blend();

            //- Each parcel's velocity after the stages so far, U + corr
            //  (work_.u1, filled anew)
            const UList<vector>& afterBlend();

            //- packedDamping: relative velocities where phi = 1
            void dampPacked();

            //- typeExchange: each type's cell-mean velocity towards the
            //  cell's (BAM::typeExchange), at the rate exchange_ gives
            void exchangeTypes(const scalar dt);

            //- faceCrossingLimit: the correction's volume across each face
            void limitFaces(const scalar dt);

            //- Each parcel's correction into its UCorrect
            void scatter();

        //- The IOobject of the output field <cloud>:<name>, written at
        //  write times
        static IOobject outputIO(const CloudType& owner, const word& name);

        //- Mass-weighted mean phi and fraction of parcels at phi = 1
        void report(const labelUList& cellOf, const scalarUList& mass) const;

        //- Log the momentum the blend adds to each cell (debug switch
        //  blendedAcceleration, in DebugSwitches of system/controlDict)
        void checkMomentum
        (
            const labelUList& cellOf,
            const scalarUList& mass,
            const UList<vector>& dU,
            const UList<vector>& corr
        ) const;


public:

    //- Runtime type information
    TypeName("blendedAcceleration");


    // Constructors

        //- Construct from the subModels dictionary and the cloud
        BlendedAcceleration(const dictionary& dict, CloudType& owner);

        //- Not available: MPPIC is transient only, nothing clones it
        virtual autoPtr<PackingModel<CloudType>> clone() const;


    //- Destructor
    virtual ~BlendedAcceleration() = default;


    // Member Functions

        //- Compute the corrections of all parcels (store = true), after
        //  the inner model has cached its fields; each parcel keeps its
        //  correction in UCorrect until the correction pass
        virtual void cacheFields(const bool store);

        //- The correction computed in cacheFields
        virtual vector velocityCorrection
        (
            typename CloudType::parcelType& p,
            const scalar deltaT
        ) const;

        //- The parcels of this cloud record their drag (needsDrag)
        virtual bool recordDrag() const
        {
            return needsDrag();
        }

        //- The inner model's answer (boundedImplicit's wallImpulse)
        virtual bool keepWallImpulse() const
        {
            return innerWallImpulse_;
        }

        //- The inner model's answer (boundedImplicit's wallImpulse absorb)
        virtual bool absorbWallCorrection() const
        {
            return innerWallAbsorb_;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace PackingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "BlendedAcceleration.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
