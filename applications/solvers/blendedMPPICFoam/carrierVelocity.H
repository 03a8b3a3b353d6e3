// The gas velocity the parcels see (solution dictionary of the cloud):
//   carrierVelocity cell;   DPMFoam's cell velocity Uc (default)
//   carrierVelocity flux;   the velocity of the face fluxes,
//                           fvc::reconstruct(phic), in the cells
// In a dense bed the drag holds the cell velocity near the particles' and
// the pressure corrector moves the face fluxes, so the two differ where the
// pressure force is not the same on both sides of a cell.  At an inlet with
// fixedFluxPressure it is not: the inlet face's pressure gradient balances
// the body forces there, its reconstructed force is zero, and the cells
// next to the inlet get half the slip that carries their particles
// (validation/bedWeight).  The flux velocity is the one that carries the
// gas through the bed, as a staggered grid's face velocities (MFiX) are.
enum class carrierVelocityKind { cell, flux };
const Enum<carrierVelocityKind> carrierVelocityNames
({
    { carrierVelocityKind::cell, "cell" },
    { carrierVelocityKind::flux, "flux" },
});
const carrierVelocityKind carrierVelocity =
    readChoice
    (
        kinematicCloud.solution().dict(), "carrierVelocity",
        carrierVelocityNames, "a carrier velocity", carrierVelocityKind::cell
    );
Info<< "Parcels see the gas velocity of the "
    << (carrierVelocity == carrierVelocityKind::flux ? "face fluxes" : "cells")
    << " (carrierVelocity "
    << carrierVelocityNames[carrierVelocity] << ")" << nl << endl;
