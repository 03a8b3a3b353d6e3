// How the gas's face fluxes weight the cells' momentum coefficients (the
// PIMPLE dictionary of system/fvSolution):
//   faceMomentum off;  DPMFoam's: the face takes the mean of its cells'
//                      1/A and of their (1/A) F (default)
//   faceMomentum on;   the face takes the mean of its cells' A, F and H,
//                      then divides: as twoPhaseEulerFoam's faceMomentum
// A holds the implicit drag.  Between a packed cell and a dilute one, 1/A
// differs tenfold and more, so DPMFoam's face pressure gradient is nearly
// the dilute cell's alone: half the packed cell's drag on the gas is in no
// face's pressure gradient.  The bed's pressure drop is then short of the
// force the gas gives the parcels by about half a cell's drag per
// interface, which a bed's top and every bubble is.  With the means of A,
// F and H each cell gives half of its force to each of its faces, so the
// pressure drop across a column is the sum of the cells' forces.
const bool faceMomentum = readSwitch(pimple.dict(), "faceMomentum");
Info<< "Gas face fluxes from the mean of the cells' "
    << (faceMomentum ? "A, F and H" : "1/A and F/A")
    << " (faceMomentum " << (faceMomentum ? "on" : "off") << ")" << nl << endl;
