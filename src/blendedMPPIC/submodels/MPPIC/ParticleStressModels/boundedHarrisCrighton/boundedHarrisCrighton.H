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
    Foam::ParticleStressModels::boundedHarrisCrighton

Group
    grpLagrangianIntermediateMPPICParticleStressSubModels

Description
    v1912's HarrisCrighton particle stress up to alphaBound, continued
    beyond it by its tangent there, so that dTau/dTheta is finite and
    bounded for every volume fraction:

        tau(a)  = tauHC(min(a, aB)) + tauHC'(aB) max(a - aB, 0)
        tau'(a) = tauHC'(min(a, aB))

    Why: HarrisCrighton's denominator max(alphaPacked - a, eps (1 - a))
    falls to SMALL (1e-15) for a >= 1, so dTau/dTheta grows to about
    1e30 pSolid in an over-packed cell (theta 1.1-2 in the blow-ups of
    validation/stability), and that is the Laplacian coefficient of the
    implicit packing model's volume-fraction equation: the solution of an
    equation with coefficients 1e30 apart gives the correction fluxes that
    throw parcels out.  Below aB the stress is HarrisCrighton's, so a bed
    that stays below it sees no change.  The default aB is where
    HarrisCrighton's two branches meet, (alphaPacked - eps)/(1 - eps):
    beyond it the stress rises only through the eps regularisation,
    which is numerics, not physics.  With eps 1e-2 and alphaPacked 0.65
    (the scene tutorials) that is aB = 0.6465 and tau' <= 3.4e4 pSolid.
    An alphaBound below that point cuts into the stress itself: the
    tangent then holds a packed bed, softer than HarrisCrighton, and the
    bed compresses past alphaPacked (the settling column, 0.62 with eps
    1e-7: stock's cells reach 0.73).  The model warns at start-up.

    Reference:
        Harris, S.E., Crighton, D.G. (1994). Solitons, solitary waves,
        and voidage disturbances in Newtonian fluidized beds. J. Fluid
        Mech. 266, 243-276 (the stress of v1912's HarrisCrighton).
        doc/bam-model.md section 7 (why bounded).

Usage
    In a packing model's coefficients (implicit, boundedImplicit, the
    inner model of blendedAcceleration):
    \verbatim
    particleStressModel
    {
        type        boundedHarrisCrighton;
        alphaPacked 0.65;
        pSolid      5.0;
        beta        2.0;
        eps         1.0e-2;
        alphaBound  0.6465;     // optional, in (0, 1);
                                // default (alphaPacked - eps)/(1 - eps)
    }
    \endverbatim

SourceFiles
    boundedHarrisCrighton.C

\*---------------------------------------------------------------------------*/

#ifndef boundedHarrisCrighton_H
#define boundedHarrisCrighton_H

#include "HarrisCrighton.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ParticleStressModels
{

/*---------------------------------------------------------------------------*\
                    Class boundedHarrisCrighton Declaration
\*---------------------------------------------------------------------------*/

class boundedHarrisCrighton
:
    public HarrisCrighton
{
    // Private data

        //- Volume fraction beyond which tau' is held
        scalar alphaBound_;

        //- HarrisCrighton's tau and tau' at alphaBound
        scalar tauBound_;
        scalar dTauBound_;


    // Private Member Functions

        //- HarrisCrighton's (tau, tau') at one volume fraction
        Pair<scalar> atAlpha(const scalar a) const;


public:

    //- Runtime type information
    TypeName("boundedHarrisCrighton");


    // Constructors

        //- Construct from components
        boundedHarrisCrighton(const dictionary& dict);

        //- Construct copy
        boundedHarrisCrighton(const boundedHarrisCrighton& hc) = default;

        //- Clone
        virtual autoPtr<ParticleStressModel> clone() const
        {
            return autoPtr<ParticleStressModel>
            (
                new boundedHarrisCrighton(*this)
            );
        }


    //- Destructor
    virtual ~boundedHarrisCrighton() = default;


    // Member Functions

        //- The volume fraction beyond which tau' is held
        scalar alphaBound() const
        {
            return alphaBound_;
        }

        //- Collision stress
        virtual tmp<Field<scalar>> tau
        (
            const Field<scalar>& alpha,
            const Field<scalar>& rho,
            const Field<scalar>& uRms
        ) const;

        //- Collision stress derivative w.r.t. the volume fraction
        virtual tmp<Field<scalar>> dTaudTheta
        (
            const Field<scalar>& alpha,
            const Field<scalar>& rho,
            const Field<scalar>& uRms
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace ParticleStressModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
