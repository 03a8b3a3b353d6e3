// DPMFoam's gas momentum equation (v1912, UcEqn.H), with the choice of how
// the face fluxes weight the cells' coefficients (faceMomentum.H)

fvVectorMatrix UcEqn
(
    fvm::ddt(alphac, Uc) + fvm::div(alphaPhic, Uc)
  - fvm::Sp(fvc::ddt(alphac) + fvc::div(alphaPhic), Uc)
  + continuousPhaseTurbulence->divDevRhoReff(Uc)
 ==
    (1.0/rhoc)*cloudSU
);

UcEqn.relax();

volScalarField rAUc(1.0/UcEqn.A());
surfaceScalarField rAUcf
(
    "Dp",
    faceMomentum ? 1.0/fvc::interpolate(UcEqn.A()) : fvc::interpolate(rAUc)
);

surfaceScalarField phicForces
(
    faceMomentum
  ? rAUcf*(fvc::flux(cloudVolSUSu/rhoc) + (g & mesh.Sf()))
  : fvc::flux(rAUc*cloudVolSUSu/rhoc) + rAUcf*(g & mesh.Sf())
);

if (pimple.momentumPredictor())
{
    solve
    (
        UcEqn
     ==
        fvc::reconstruct
        (
            phicForces/rAUcf - fvc::snGrad(p)*mesh.magSf()
        )
    );
}
