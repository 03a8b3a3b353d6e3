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

Namespace
    Foam::BAM

Description
    The kernel of the blended acceleration model (BAM, O'Rourke & Snider,
    Powder Technol. 256 (2014) 39-51): per-parcel arrays in, velocities
    out, for any number of particle types and parcels.  No mesh: the cell
    of each parcel is a label, phi is given per cell.

    Every parcel p of a cell c gets the blend of its own acceleration a_p
    and the mass average of the accelerations of the cell,
        a_p^BAM = (1 - phi_c) a_p + phi_c sum_q w_q a_q,   w_q = m_q/M_c,
    which conserves the particle momentum of every cell (the contact forces
    between the particles of a cell cancel).  Two discretisations
    (doc/bam-model.md section 4, our reconstruction):

    split:     from each parcel's velocity increment dU_p over the step
               (forces and contact corrections, implicit drag inside),
                   correction_p = phi_c (<dU>_c - dU_p),
               <dU>_c the mass average over the cell.  Sum_c m_p
               correction_p = 0 to round-off.

    implicit:  drag implicit inside the blended equation,
                   (u'_p - u_p)/dt = (1 - phi)(A_p - D_p u'_p)
                                   + phi sum_q w_q (A_q - D_q u'_q),
               A_p = D_p u_f + G_p the explicit acceleration (drag towards
               the gas velocity, gravity, contact), D_p the drag coefficient
               per unit mass.  Closed form, O(N) per cell:
                   a_p = 1 + dt (1 - phi) D_p
                   b_p = u_p + dt [(1 - phi) A_p + phi Abar],
                         Abar = sum w_q A_q
                   S   = [sum w_p D_p b_p/a_p]/[1 + dt phi sum w_p D_p/a_p]
                   u'_p = (b_p - dt phi S)/a_p
               At phi = 0 it is the Euler implicit update of each parcel.
               The arguments are DDt_p = dt D_p and dUA_p = dt A_p.
    packed damping (an option): in cells at phi = 1 each parcel's
               velocity relative to the cell's mass-mean velocity ubar
               relaxes at its own drag rate, Euler implicit,
                   du_p = -DDt_p/(1 + DDt_p) (u_p - ubar) - <du>_c,
               the cell's mass mean <du>_c subtracted so that the particle
               momentum of every cell is unchanged.  The blend removes
               the drag's differential forcing there, this restores its
               damping of relative motion, which the blend also removes.
    type exchange (an option, our addition): each particle type's
               mass-mean velocity in a cell, U_t, relaxes towards the
               cell's, U_c, at a rate 1/tau_c, Euler implicit,
                   dU_t = -(x_c/(1 + x_c)) (U_t - U_c),   x_c = dt/tau_c,
               added to every parcel of that type and cell: a parcel's
               velocity about its type's mean is left alone, and
               sum_t M_t dU_t = 0, so the particle momentum of every cell
               is unchanged.
    held packing (an option, our addition): the theta that phi is taken
               of rises with the cell's theta at once and relaxes towards
               it over a time tau when it falls,
                   theta_h' = max(theta, a theta_h + (1 - a) theta),
                   a = exp(-dt/tau),
               so that a cell keeps the packing of its emulsion for about
               tau after a bubble or a void has passed; a steady theta is
               its own theta_h.

SourceFiles
    blendedAccelerationKernel.C

\*---------------------------------------------------------------------------*/

#ifndef blendedAccelerationKernel_H
#define blendedAccelerationKernel_H

#include "scalarList.H"
#include "vectorList.H"
#include "labelList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace BAM
{

//- Split scheme: correction of each parcel, phi_c (<dU>_c - dU_p)
void splitCorrection
(
    const label nCells,
    const labelUList& cellOf,       // cell of each parcel
    const scalarUList& mass,        // mass of each parcel (nParticle*m)
    const UList<vector>& dU,        // velocity increment over the step
    const scalarUList& phi,         // blending weight of each cell
    UList<vector>& correction       // out: velocity correction
);


//- Implicit scheme: velocity of each parcel at the end of the step
void implicitVelocity
(
    const label nCells,
    const labelUList& cellOf,       // cell of each parcel
    const scalarUList& mass,        // mass of each parcel (nParticle*m)
    const scalarUList& DDt,         // dt times drag coefficient per mass
    const UList<vector>& dUA,       // dt times explicit acceleration
    const UList<vector>& u0,        // velocity at the start of the step
    const scalarUList& phi,         // blending weight of each cell
    UList<vector>& u1               // out: velocity at the end of the step
);


//- Packed damping: velocity change of each parcel in cells at phi >= 1
//  (zero elsewhere), added to correction
void packedDamping
(
    const label nCells,
    const labelUList& cellOf,       // cell of each parcel
    const scalarUList& mass,        // mass of each parcel (nParticle*m)
    const scalarUList& DDt,         // dt times drag coefficient per mass
    const UList<vector>& u,         // velocity
    const scalarUList& phi,         // blending weight of each cell
    UList<vector>& correction       // in/out: velocity correction
);


//- Type exchange: each type's cell-mean velocity relaxes towards the
//  cell's, Euler implicit over x_c = dt/tau_c; added to correction
void typeExchange
(
    const label nCells,
    const labelUList& cellOf,       // cell of each parcel
    const labelUList& typeOf,       // particle type of each parcel, >= 0
    const scalarUList& mass,        // mass of each parcel (nParticle*m)
    const UList<vector>& u,         // velocity
    const scalarUList& x,           // dt/tau of each cell, >= 0
    UList<vector>& correction       // in/out: velocity correction
);


//- Held packing: theta_h of each cell after a step over which the
//  held one decays towards theta by the factor a = exp(-dt/tau)
void holdPacking
(
    const scalarUList& theta,       // the cell's theta over the step
    const scalar a,                 // exp(-dt/tau), in [0, 1]
    UList<scalar>& hold             // in/out: theta_h of each cell
);


//- Mass-weighted rms of the parcels' velocities about their cell's mass
//  mean (zero in cells without parcels)
scalarList cellAgitation
(
    const label nCells,
    const labelUList& cellOf,       // cell of each parcel
    const scalarUList& mass,        // mass of each parcel (nParticle*m)
    const UList<vector>& u          // velocity
);


//- Mass-weighted mean over each cell of a parcel vector (zero in cells
//  without parcels)
List<vector> cellMean
(
    const label nCells,
    const labelUList& cellOf,       // cell of each parcel
    const scalarUList& mass,        // mass of each parcel (nParticle*m)
    const UList<vector>& value
);

} // End namespace BAM
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
