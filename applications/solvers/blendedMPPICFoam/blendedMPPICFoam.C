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

Application
    blendedMPPICFoam

Group
    grpLagrangianSolvers

Description
    Transient solver for a single kinematic MPPIC particle cloud coupled to
    an incompressible gas, with the volume fraction of the particles in the
    gas equations: OpenFOAM's MPPICFoam (DPMFoam.C with MPPIC) on the cloud
    type basicBlendedMPPICCloud, whose parcels record the forces-only
    velocity increment that the blended acceleration packing model needs.

    With a stock packing model it gives MPPICFoam's results to the last
    digit (test/stockIdentity).  It stops with a FatalError when a parcel
    moves faster than maxParcelSpeed (m/s, in the cloud's solution
    dictionary, default 1000): the cloud blew up (test/blowUpGuard).  The
    gas fields (createFields.H, ...) are DPMFoam's
    ($FOAM_SOLVERS/lagrangian/DPMFoam); its momentum and pressure
    equations (UcEqn.H, pEqn.H) are DPMFoam's with one choice added, how
    the face fluxes weight the cells' momentum coefficients
    (faceMomentum.H): with DPMFoam's weighting a packed cell next to a
    dilute one puts part of its drag in no face's pressure gradient, and a
    bubbling bed's pressure drop falls short of the force the gas gives
    the parcels (6 % of the weight in scene 3; test/gasMomentum).

Usage
    In system/fvSolution:
    \verbatim
    PIMPLE
    {
        ...
        faceMomentum    on;     // default off: DPMFoam's face fluxes
    }
    \endverbatim
    In constant/kinematicCloudProperties, solution:
    \verbatim
    carrierVelocity     flux;   // default cell (carrierVelocity.H)
    maxParcelSpeed      1000;   // m/s
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"

#include "basicBlendedMPPICCloud.H"
#include "readInRange.H"
#define basicKinematicTypeCloud basicBlendedMPPICCloud

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient MPPIC solver for the coupled transport of a"
        " single kinematic particle cloud including the effect"
        " of the volume fraction of particles on the continuous phase,"
        " with the blended acceleration model for packed particles."
    );
    argList::addOption
    (
        "cloud",
        "name",
        "specify alternative cloud name. default is 'kinematicCloud'"
    );

    #include "postProcess.H"

    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createTimeControls.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    // Speed above which a parcel means the cloud blew up (checkParcelSpeed.H)
    const scalar maxParcelSpeedDefault = 1000;
    const allowedRange maxParcelSpeedRange{0, 1e9, true, false};
    const scalar maxParcelSpeed =
        readInRange
        (
            kinematicCloud.solution().dict(), "maxParcelSpeed",
            maxParcelSpeedDefault, maxParcelSpeedRange
        );

    #include "carrierVelocity.H"
    #include "faceMomentum.H"

    // DPMFoam's equations keep no old time of alpha_c, so a run's first
    // step has ddt(alpha_c) = 0.  Right at t = 0, where the bed appears in
    // that step; after a restart it would drop that step's change of the
    // particle volume from continuity (a pressure kick that model A passes
    // to every parcel).  A cloud read at start is the old time.
    if (returnReduce(kinematicCloud.size(), sumOp<label>()) > 0)
    {
        alphac.oldTime();
    }

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.run())
    {
        #include "readTimeControls.H"
        #include "CourantNo.H"
        #include "setDeltaT.H"

        ++runTime;

        Info<< "Time = " << runTime.timeName() << nl << endl;

        continuousPhaseTransport.correct();
        muc = rhoc*continuousPhaseTransport.nu();

        Info<< "Evolving " << kinematicCloud.name() << endl;
        if (carrierVelocity == carrierVelocityKind::flux)
        {
            // The cloud reads Uc: the flux velocity for the evolve only
            const vectorField UcCell(Uc.primitiveField());
            Uc.primitiveFieldRef() = fvc::reconstruct(phic)().primitiveField();
            kinematicCloud.evolve();
            Uc.primitiveFieldRef() = UcCell;
        }
        else
        {
            kinematicCloud.evolve();
        }
        #include "checkParcelSpeed.H"

        // Update continuous phase volume fraction field
        alphac = max(1.0 - kinematicCloud.theta(), alphacMin);
        alphac.correctBoundaryConditions();
        alphacf = fvc::interpolate(alphac);
        alphaPhic = alphacf*phic;

        fvVectorMatrix cloudSU(kinematicCloud.SU(Uc));
        volVectorField cloudVolSUSu
        (
            IOobject
            (
                "cloudVolSUSu",
                runTime.timeName(),
                mesh
            ),
            mesh,
            dimensionedVector(cloudSU.dimensions()/dimVolume, Zero),
            zeroGradientFvPatchVectorField::typeName
        );

        cloudVolSUSu.primitiveFieldRef() = -cloudSU.source()/mesh.V();
        cloudVolSUSu.correctBoundaryConditions();
        cloudSU.source() = Zero;

        // --- Pressure-velocity PIMPLE corrector loop
        while (pimple.loop())
        {
            #include "UcEqn.H"

            // --- PISO loop
            while (pimple.correct())
            {
                #include "pEqn.H"
            }

            if (pimple.turbCorr())
            {
                continuousPhaseTurbulence->correct();
            }
        }

        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
