// How the gas's face fluxes weight the cells' momentum coefficients (the
// PIMPLE dictionary of system/fvSolution):
//   faceMomentum off;  DPMFoam's: the face takes the mean of its cells'
//                      1/A and of their (1/A) F (default)
//   faceMomentum on;   the face takes the mean of its cells' A, F and H,
//                      then divides: as twoPhaseEulerFoam's faceMomentum
// A holds the implicit drag.  DPMFoam's face pressure gradient is the two
// cells' net forces weighted by their 1/A: between a packed cell of fine
// particles and a dilute one it is nearly the dilute cell's alone, and part
// of the packed cell's drag is in no face's pressure gradient (scene 3's
// pressure drop is 0.06 of the bed's weight short of the gas's force on the
// parcels).  With the means of A, F and H each cell gives half of its force
// to each of its faces.  Off by default: it opens 0.004 of the weight in
// scene 2 (doc/findings.md, 'The gas's face fluxes').
const bool faceMomentum = readSwitch(pimple.dict(), "faceMomentum");
Info<< "Gas face fluxes from the mean of the cells' "
    << (faceMomentum ? "A, F and H" : "1/A and F/A")
    << " (faceMomentum " << (faceMomentum ? "on" : "off") << ")" << nl << endl;
