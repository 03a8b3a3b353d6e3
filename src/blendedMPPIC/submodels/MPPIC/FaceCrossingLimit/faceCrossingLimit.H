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

Function
    Foam::limitFaceCrossing

Description
    Let no more particle volume cross a cell face in the correction pass
    than the correction's face flux carries.

    v1912's implicit contact correction is a velocity field: normal to a
    face it is the face flux velocity phi_f/|S_f|.  Moved by it, the parcels
    of a cell carry theta_c phi_f dt of particle volume across the face
    only if they are spread evenly.  Parcels gather in sheets on the faces,
    where the correction meets the opposing forces (the cell-binned volume
    fraction the stress sees does not change as they gather), and a sheet
    crosses its face whole when the flux turns: the receiving cell
    over-packs, the correction throws parcels back, and the exchange grows
    (doc/bam-model.md section 5).  Here the parcels that the correction displacement
    U_p dt takes out of their cell through an inner or coupled face are
    let through in the order in which they reach the face, while the
    volume let through is below

        V_f = theta_c max(0, phi_out + (Ubulk_c & S_out)) dt

    or one parcel, if V_f > 0 is less (phi_out the face's outward volume
    flux of the contact correction, Ubulk_c the cell's mean velocity of the
    rest of the correction: the blend's); the others keep
    their correction but for its outward normal part, which is cut to move
    them half way to the face.  Wall and empty faces are left to the
    tracking.  A parcel's exit face is the first face plane its straight
    displacement crosses; exact for the convex cells of blockMesh.

    No communication: each side of a processor face limits the parcels
    that leave it.

SourceFiles
    faceCrossingLimit.C

\*---------------------------------------------------------------------------*/

#ifndef faceCrossingLimit_H
#define faceCrossingLimit_H

#include "fvMesh.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

//- Limit the correction of each parcel (in place); returns the number
//  of parcels held back
label limitFaceCrossing
(
    const fvMesh& mesh,
    const labelUList& cellOf,       // cell of each parcel
    const UList<point>& x,          // position of each parcel
    const scalarUList& volume,      // particle volume (nParticle*V)
    const scalarUList& theta,       // cell volume fraction
    const surfaceScalarField& phi,  // correction volume flux
    const UList<vector>& Ubulk,     // cell velocity added to it
    const scalar dt,
    UList<vector>& U                // in/out: correction velocity
);

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
