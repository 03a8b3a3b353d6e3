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
    Run-time selection tables of the kinematic sub-models (forces,
    injection, patch interaction, ...) for basicBlendedMPPICCloud, as
    OpenFOAM builds them for basicKinematicMPPICCloud.

\*---------------------------------------------------------------------------*/

#include "basicBlendedMPPICCloud.H"

#include "makeParcelCloudFunctionObjects.H"
#include "makeParcelForces.H"
#include "makeParcelDispersionModels.H"
#include "makeParcelInjectionModels.H"
#include "makeParcelPatchInteractionModels.H"
#include "makeParcelStochasticCollisionModels.H"
#include "makeParcelSurfaceFilmModels.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeParcelCloudFunctionObjects(basicBlendedMPPICCloud);

makeParcelForces(basicBlendedMPPICCloud);

makeParcelDispersionModels(basicBlendedMPPICCloud);
makeParcelInjectionModels(basicBlendedMPPICCloud);
makeParcelPatchInteractionModels(basicBlendedMPPICCloud);
makeParcelStochasticCollisionModels(basicBlendedMPPICCloud);
makeParcelSurfaceFilmModels(basicBlendedMPPICCloud);


// ************************************************************************* //
