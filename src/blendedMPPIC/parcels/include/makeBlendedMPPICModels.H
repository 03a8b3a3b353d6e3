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

Description
    makeBlendedMPPICModels(CloudType): registers the models of the library
    that work on any kinematic cloud (the bed injection, the segregation
    and momentum-budget function objects and the model-A particle force) for a cloud type whose
    run-time tables exist already (liblagrangianIntermediate's clouds, ours).

\*---------------------------------------------------------------------------*/

#ifndef makeBlendedMPPICModels_H
#define makeBlendedMPPICModels_H

#include "BedInjection.H"
#include "Segregation.H"
#include "MomentumBudget.H"
#include "ModelAForce.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#define makeBlendedMPPICModels(CloudType)                                      \
                                                                               \
    makeInjectionModelType(BedInjection, CloudType);                           \
    makeCloudFunctionObjectType(Segregation, CloudType);                       \
    makeCloudFunctionObjectType(MomentumBudget, CloudType);                    \
    makeParticleForceModelType(ModelAForce, CloudType)


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
