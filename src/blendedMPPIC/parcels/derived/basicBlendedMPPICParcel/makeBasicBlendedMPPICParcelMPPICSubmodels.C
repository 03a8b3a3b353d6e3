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
    Run-time selection tables of the MPPIC sub-models (damping, isotropy,
    packing, with the blended acceleration and the bounded implicit
    packing models) and the turbulent
    dispersion models for basicBlendedMPPICCloud.
    Kept apart from the kinematic ones so the two units compile in parallel.

\*---------------------------------------------------------------------------*/

#include "basicBlendedMPPICCloud.H"

// Implicit.C needs it and, unlike in the stock single unit, nothing before
// it here brings it in
#include "fvcDdt.H"

#include "makeMPPICParcelDampingModels.H"
#include "makeMPPICParcelIsotropyModels.H"
#include "makeMPPICParcelPackingModels.H"
#include "makeParcelTurbulenceDispersionModels.H"
#include "BlendedAcceleration.H"
#include "BoundedImplicit.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

makeMPPICParcelDampingModels(basicBlendedMPPICCloud);
makeMPPICParcelIsotropyModels(basicBlendedMPPICCloud);
makeMPPICParcelPackingModels(basicBlendedMPPICCloud);
makePackingModelType(BlendedAcceleration, basicBlendedMPPICCloud);
makePackingModelType(BoundedImplicit, basicBlendedMPPICCloud);

namespace Foam
{
    makeParcelTurbulenceDispersionModels(basicBlendedMPPICCloud);
}


// ************************************************************************* //
