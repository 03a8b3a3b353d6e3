// DPMFoam's pressure corrector (v1912, pEqn.H), with the face flux of
// H/A taken as faceMomentum.H says
{
    const volVectorField H(UcEqn.H());
    volVectorField HbyA(constrainHbyA(rAUc*H, Uc, p));

    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        (
            faceMomentum
          ? rAUcf*fvc::flux(H)
          : fvc::flux(HbyA)
        )
      + alphacf*rAUcf*fvc::ddtCorr(Uc, phic)
    );

    if (faceMomentum)
    {
        // Where the velocity is fixed, the flux is, as constrainHbyA makes
        // it; but for fixedFluxPressure, which sets the gradient to the
        // flux: from H, F and A on the face, its gradient carries the
        // implicit drag of the half cell next to it (DPMFoam's carries
        // only the explicit forces there)
        forAll(Uc.boundaryField(), patchi)
        {
            if
            (
               !Uc.boundaryField()[patchi].assignable()
            && !isA<fixedFluxPressureFvPatchScalarField>
                (
                    p.boundaryField()[patchi]
                )
            )
            {
                phiHbyA.boundaryFieldRef()[patchi] =
                    Uc.boundaryField()[patchi] & mesh.Sf().boundaryField()[patchi];
            }
        }
    }

    if (p.needReference())
    {
        adjustPhi(phiHbyA, Uc, p);
    }

    phiHbyA += phicForces;

    // Update the pressure BCs to ensure flux consistency
    constrainPressure(p, Uc, phiHbyA, rAUcf);

    // Non-orthogonal pressure corrector loop
    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(alphacf*rAUcf, p)
         ==
            fvc::ddt(alphac) + fvc::div(alphacf*phiHbyA)
        );

        pEqn.setReference(pRefCell, pRefValue);

        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phic = phiHbyA - pEqn.flux()/alphacf;

            p.relax();

            Uc = HbyA
              + rAUc*fvc::reconstruct((phicForces - pEqn.flux()/alphacf)/rAUcf);
            Uc.correctBoundaryConditions();
        }
    }
}

#include "continuityErrs.H"
