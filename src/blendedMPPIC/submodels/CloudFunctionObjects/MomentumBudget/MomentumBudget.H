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
    Foam::MomentumBudget

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Where the weight of a bed goes: the particles' momentum balance along
    gravity, and the gas pressure drop, step by step, as fractions of the
    particles' buoyant weight W = sum(n m |g| (1 - rho_c/rho_p)).

    In a fluidized bed the gas carries the whole bed: the pressure drop
    across it, the gas head taken off, times the area is W.  What the gas
    does not carry, a patch or the contact model does.  Every 'interval'
    steps a row in postProcessing/lagrangian/<cloud>/<name>/<startTime>/
    budget.dat holds the means over those steps of the upward forces on the
    particles, each over W:
    - dp: (rho_c (p_lower - p_upper) - rho_c |g| (h_upper - h_lower)) A,
      the pressure drop between two patches (area means; A the lower
      patch's area; p kinematic as DPMFoam's, or in Pa);
    - gas: the coupled particle forces (drag, and model A's pressure
      gradient) from the cloud's momentum source, -sum(UTrans)/dt.  dp -
      gas is the gas side's own residual (its wall friction, its
      acceleration, the lag of the semi-implicit source);
    - accel: d/dt sum(n m U), the particles' acceleration;
    - contact: accel - gas + 1 - sum of the patches: what holds the
      particles besides the gas and the patch impulses (the packing model's
      correction, which the bottom carries);
    - for each patch, the impulse per step of the particles' rebounds in
      the linear track (<patch>) and of the correction move (<patch>.corr),
      m (U_before - U_after), from BlendedMPPICParcel::hitPatch.  Other
      parcel types (a DEM's colliding parcels) record none: their walls
      are then in 'contact'.
    So gas + sum(patches) + contact - accel = 1 by construction, and the
    physics is in how W is shared: dp = 1 for a fluidized bed, dp = 0 and
    the bottom and contact 1 for a bed at rest in still gas.

Usage
    In constant/kinematicCloudProperties:
    \verbatim
    cloudFunctions
    {
        momentumBudget
        {
            type            momentumBudget;
            interval        100;    // steps a row, >= 1
            lowerPatch      bottom; // the pressure drop between these
            upperPatch      top;
            p               p;      // default p
        }
    }
    \endverbatim

SourceFiles
    MomentumBudget.C

\*---------------------------------------------------------------------------*/

#ifndef MomentumBudget_H
#define MomentumBudget_H

#include "CloudFunctionObject.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class MomentumBudget Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class MomentumBudget
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- Steps a row
        const label interval_;

        //- The patches of the pressure drop
        const label lower_, upper_;

        //- Name of the gas pressure
        const word pName_;

        //- Particle momentum at the start of the step
        vector P0_;

        //- Sums over the steps of the current row: W, dp, gas, accel
        //  (forces, N) and the patch impulses per step (N)
        scalar steps_;
        FixedList<scalar, 4> sums_;
        scalarField track_, correction_;

        //- Output file (master)
        autoPtr<OFstream> table_;


    // Private Member Functions

        //- A patch by the name under key, with a clear error
        static label readPatch
        (
            const dictionary& dict,
            const word& key,
            const polyMesh& mesh
        );

        //- Unit vector against gravity
        vector up() const;

        //- Sum of n m U over the cloud and the processors
        vector momentum() const;

        //- The pressure drop across the bed, gas head off, times A [N]
        scalar pressureDrop() const;

        //- Open the output file (master)
        void openFile();


public:

    //- Runtime type information
    TypeName("momentumBudget");


    // Constructors

        MomentumBudget
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy: the settings
        MomentumBudget(const MomentumBudget<CloudType>& mb);

        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new MomentumBudget<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~MomentumBudget() = default;


    // Member Functions

        //- Before the step: the particles' momentum
        virtual void preEvolve();

        //- After the step: the forces; a row every interval steps
        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "MomentumBudget.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
