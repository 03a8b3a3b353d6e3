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
    Foam::ModelAForce

Group
    grpLagrangianIntermediateForceSubModels

Description
    The paper's particle equation ("model A"): the fluid force on a particle
    split into the drag proper and the fluid pressure gradient,

        F_p = alpha_c F_drag - V_p (grad(p) - rho_c g)

    where F_drag is the wrapped v1912 drag law's force, alpha_c the carrier
    volume fraction of the parcel's cell, V_p the particle volume, grad(p)
    the gas pressure gradient in real units (rho_c times DPMFoam's kinematic
    p, cell value) and g gravity.

    v1912's drag laws give the whole fluid force on a particle, buoyancy in
    the suspension included ("model B"): the gas carries the full grad(p),
    and a particle feels only drag and gravity with the gas's buoyancy,
    (1 - rho_c/rho_p) g.  In model A a particle feels -grad(p)/rho_p, which
    in a fluidized bed carries the bed's weight: a particle lighter than the
    suspension is pushed up whatever its drag.  For one type at equilibrium
    the two agree; for density mixtures they decide which type rises.

    The gravity force of v1912 is kept in the force list: its (1 -
    rho_c/rho_p) g plus the rho_c g V_p here is g, so that grad(p), which
    holds the hydrostatic part, counts buoyancy once.  Without a gravity
    force in the list the rho_c g term is left out as well.

    Refused at start-up, as what model A cannot be: a drag law of a
    particle alone (sphereDrag, nonSphereDrag), an alphac beside the drag
    law's that names another field, a p with the dimensions of a pressure
    (it is multiplied by rho_c), g not zero with no gravity force in the
    list, and applyGravity true in the packing model (model B's buoyancy).

    The force is coupled: the gas gets minus it, so its momentum equation
    carries -grad(p) + theta grad(p) = -alpha_c grad(p) and the drag proper,
    model A's gas equation, with no change to the solver.  The pressure
    gradient is the one of the start of the step (explicit).

    References:
        Andrews, M.J., O'Rourke, P.J. (1996). The multiphase particle-in-cell
        (MP-PIC) method for dense particulate flows. Int. J. Multiphase Flow
        22, 379-402.
        Snider, D.M. (2001). An incompressible three-dimensional multiphase
        particle-in-cell model for dense particle flows. J. Comput. Phys.
        170, 523-549.
        Zhou, Z.Y., Kuang, S.B., Chu, K.W., Yu, A.B. (2010). Discrete particle
        simulation of particle-fluid flow: model formulations and their
        applicability. J. Fluid Mech. 661, 482-510.

Usage
    In constant/kinematicCloudProperties, instead of the drag law alone:
    \verbatim
    particleForces
    {
        modelA
        {
            p       p;                  // the gas pressure (kinematic)
            PlessisMasliyahDrag         // any v1912 drag law, with its
            {                           // own entries
                alphac  alpha.air;
            }
            alphac  alpha.air;          // default: the drag law's alphac
        }
        gravity;
    }
    \endverbatim

SourceFiles
    ModelAForce.C

\*---------------------------------------------------------------------------*/

#ifndef ModelAForce_H
#define ModelAForce_H

#include "ParticleForce.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class ModelAForce Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class ModelAForce
:
    public ParticleForce<CloudType>
{
    // Private data

        //- The name of the gas pressure field
        const word pName_;

        //- The name of the wrapped drag law, its sub-dictionary
        const word dragName_;

        //- Carrier volume fraction (before the drag law, which would look
        //  its field up without naming the keyword)
        const volScalarField& alphac_;

        //- The wrapped drag law
        autoPtr<ParticleForce<CloudType>> drag_;

        //- Whether the force list holds v1912's gravity force, whose
        //  buoyancy is taken back here
        const bool withGravity_;

        //- Gradient of the kinematic pressure, cached for the step
        autoPtr<volVectorField> gradp_;


    // Private Member Functions

        //- The name of the drag law's sub-dictionary
        static word dragName(const dictionary& dict);

        //- The name of the carrier volume fraction field: dict's alphac,
        //  else the drag law's
        static word alphacName(const dictionary& dict, const word& drag);

        //- The carrier volume fraction field, with a clear error
        static const volScalarField& alphacField
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const word& drag
        );

        //- Whether the force list of dict holds the gravity force; refuses
        //  a drag law beside this force (it would count the drag twice)
        static bool checkForceList(const dictionary& dict);


public:

    //- Runtime type information
    TypeName("modelA");


    // Constructors

        //- Construct from mesh
        ModelAForce
        (
            CloudType& owner,
            const fvMesh& mesh,
            const dictionary& dict
        );

        //- Construct copy
        ModelAForce(const ModelAForce& f);

        //- Construct and return a clone
        virtual autoPtr<ParticleForce<CloudType>> clone() const
        {
            return autoPtr<ParticleForce<CloudType>>
            (
                new ModelAForce<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~ModelAForce() = default;


    // Member Functions

        //- Cache the pressure gradient and the drag law's fields
        virtual void cacheFields(const bool store);

        //- The drag proper and the pressure force
        virtual forceSuSp calcCoupled
        (
            const typename CloudType::parcelType& p,
            const typename CloudType::parcelType::trackingData& td,
            const scalar dt,
            const scalar mass,
            const scalar Re,
            const scalar muc
        ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ModelAForce.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
