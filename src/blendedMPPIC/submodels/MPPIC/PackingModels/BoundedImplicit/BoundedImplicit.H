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
    Foam::PackingModels::BoundedImplicit

Group
    grpLagrangianIntermediateMPPICPackingSubModels

Description
    v1912's implicit packing model with bounds on what its correction can
    do to a parcel, each on its own switch, so that a cell that over-packs
    cannot throw its parcels out (the blow-ups of validation/stability):

    - wallImpulse (default on): the correction move keeps a wall rebound
      (BlendedMPPICParcel::correctionMove; v1912 loses it, so a correction
      that pushes parcels into a wall piles them up in the wall cells).
      absorb: the wall takes the correction's normal component and leaves
      its tangential one, instead of the patch's rebound (e, mu), since a
      correction relieves packing and is no collision (our choice);
      off: v1912's.
    - maxCorrectionCo (default 0.5; 0 is off): no parcel's correction moves
      it more than this fraction of its cell's smallest width in a step,
      |UCorrect| dt <= Co delta_c, the direction kept.  However large the
      stress derivative grows, the correction then displaces a parcel by
      less than a cell per step; the MFIX-Exa MP-PIC caps a parcel's
      velocity in the same spirit.
    - correctionLimitingMethod (default none): v1912's limiter of its
      explicit model, Snider (2001) eqs. 39-41: each component of the
      correction is bounded by (1 + e) times the parcel's slip against the
      local mean particle velocity, and zero where they have opposite
      signs.  Beware: it also stops a correction that un-packs a cell whose
      parcels move with its mean.
    - densityAverage (default volume): the density that turns the stress
      gradient into the correction.  v1912 divides tau' by rhoAverage, the
      mass-weighted density sum(m rho)/sum(m); the solids' momentum per
      volume is sum(m)/V, so the density the correction needs is
      sum(m)/sum(V) (volume).  Equal for one material; for 50/50 by volume
      glass/iron (2500/7800) mass is 26 % above volume, so v1912's
      correction is 21 % weaker than the stress asks.  v1912's own
      (mass) is kept in its implicit model, not here.
    The stress is the particleStressModel's: boundedHarrisCrighton keeps
    dTau/dTheta finite past close pack.  With wallImpulse off,
    maxCorrectionCo 0, densityAverage mass and no limiting method, the
    results are v1912's
    implicit model's to the last digit (test/boundedImplicit).
    It can be the cloud's packing model (the stock side of a comparison)
    and blendedAcceleration's inner model.  Needs the parcels of
    basicBlendedMPPICCloud (solver blendedMPPICFoam) for wallImpulse.

    References:
        Snider, D.M. (2001). An incompressible three-dimensional
        multiphase particle-in-cell model for dense particle flows.
        J. Comput. Phys. 170, 523-549.
        OpenFOAM Foundation bug 2935 (2018): the rebound in the
        correction move.
        doc/bam-model.md section 7: the blow-ups and what each bound does.

Usage
    In constant/kinematicCloudProperties, subModels:
    \verbatim
    packingModel    boundedImplicit;

    boundedImplicitCoeffs
    {
        alphaMin        0.0001;         // v1912's implicitCoeffs
        rhoMin          1.0;
        applyLimiting   true;
        applyGravity    false;
        particleStressModel
        {
            type        boundedHarrisCrighton;
            alphaPacked 0.65;
            pSolid      5.0;
            beta        2.0;
            eps         1.0e-2;
        }

        wallImpulse     on;             // on (default): keep the rebound
                                        // absorb | off (v1912's)
        maxCorrectionCo 0.5;            // [0, 1], 0: off (default 0.5)
        densityAverage  volume;         // volume (default) | mass (v1912's)
        correctionLimitingMethod        // optional (default none)
        {
            type        relative;       // noCorrectionLimiting | absolute
            e           0.9;            // | relative (v1912's)
        }
    }
    \endverbatim

SourceFiles
    BoundedImplicit.C

\*---------------------------------------------------------------------------*/

#ifndef BoundedImplicit_H
#define BoundedImplicit_H

#include "PackingModel.H"
#include "CorrectionLimitingMethod.H"
#include "AveragingMethod.H"
#include "parcelRequests.H"
#include "innerPackingModel.H"
#include "Enum.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace PackingModels
{

/*---------------------------------------------------------------------------*\
                      Class BoundedImplicit Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class BoundedImplicit
:
    public PackingModel<CloudType>,
    public parcelRequests,
    public innerPackingModel
{
public:

    //- The correction move at a wall: v1912's (the rebound lost), the
    //  patch interaction's rebound kept, or the normal part absorbed
    enum class wall
    {
        off,
        on,
        absorb
    };

    static const Enum<wall> wallNames;

private:

    // Private data

        //- The coefficients (boundedImplicitCoeffs)
        const dictionary coeffs_;

        //- v1912's implicit model on the same coefficients
        autoPtr<PackingModel<CloudType>> implicit_;

        //- What the correction move does at a wall
        const wall wallImpulse_;

        //- Largest correction displacement per step, in cell widths
        const scalar maxCo_;

        //- Smallest width of each cell (V/|Sf| over its faces)
        scalarField delta_;

        //- Divide the stress by sum(m)/sum(V) instead of v1912's
        //  sum(m rho)/sum(m)
        const bool volumeDensity_;

        //- v1912's correction limiting method, if any
        autoPtr<CorrectionLimitingMethod> limiting_;

        //- Mean particle velocity, for the limiting method
        const AveragingMethod<vector>* uAverage_;


    // Private Member Functions

        //- The implicit model, with coeffs as its implicitCoeffs
        static autoPtr<PackingModel<CloudType>> newImplicit
        (
            const dictionary& coeffs,
            CloudType& owner
        );

        //- Smallest width of each cell
        static tmp<scalarField> cellWidths(const fvMesh& mesh);


public:

    //- The density the stress gradient is divided by: v1912's
    //  sum(m rho)/sum(m), or sum(m)/sum(V)
    enum class density
    {
        mass,
        volume
    };

    static const Enum<density> densityNames;

    //- Runtime type information
    TypeName("boundedImplicit");


    // Constructors

        //- Construct from the subModels dictionary and the cloud
        BoundedImplicit(const dictionary& dict, CloudType& owner);

        //- Not available: MPPIC is transient only, nothing clones it
        virtual autoPtr<PackingModel<CloudType>> clone() const;


    //- Destructor
    virtual ~BoundedImplicit() = default;


    // Member Functions

        //- Solve the implicit model's volume-fraction equation
        virtual void cacheFields(const bool store);

        //- The implicit model's correction, bounded
        virtual vector velocityCorrection
        (
            typename CloudType::parcelType& p,
            const scalar deltaT
        ) const;

        //- Whether the correction move keeps what a wall does to it
        virtual bool keepWallImpulse() const
        {
            return wallImpulse_ != wall::off;
        }

        //- Whether a wall absorbs the correction's normal component
        virtual bool absorbWallCorrection() const
        {
            return wallImpulse_ == wall::absorb;
        }

        //- Close pack of its particle stress model
        virtual scalar alphaPacked() const;

        //- Its implicit model's face fluxes bound the crossing volume
        virtual bool hasCorrectionFlux() const
        {
            return true;
        }

        //- The face flux of its implicit model's correction
        virtual const surfaceScalarField& correctionFlux() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace PackingModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "BoundedImplicit.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
