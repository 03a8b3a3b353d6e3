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

\*---------------------------------------------------------------------------*/

#include "faceCrossingLimit.H"
#include "SortableList.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::label Foam::limitFaceCrossing
(
    const fvMesh& mesh,
    const labelUList& cellOf,
    const UList<point>& x,
    const scalarUList& volume,
    const scalarUList& theta,
    const surfaceScalarField& phi,
    const UList<vector>& Ubulk,
    const scalar dt,
    UList<vector>& U
)
{
    const cellList& cells = mesh.cells();
    const labelUList& own = mesh.faceOwner();
    const vectorField& Sf = mesh.faceAreas();
    const vectorField& Cf = mesh.faceCentres();
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const label nInternal = mesh.nInternalFaces();

    // Faces limited here: inner and coupled; the others (walls, empty,
    // symmetry) are left to the tracking
    auto limited = [&](const label f)
    {
        return f < nInternal || patches[patches.whichPatch(f)].coupled();
    };

    // Unit normal of face f out of cell c
    auto outNormal = [&](const label f, const label c)
    {
        return (own[f] == c ? Sf[f] : -Sf[f])/mag(Sf[f]);
    };

    // Outward volume flux of a limited face f from cell c
    auto outFlux = [&](const label f, const label c)
    {
        scalar value;
        if (f < nInternal)
        {
            value = phi[f];
        }
        else
        {
            const label patchi = patches.whichPatch(f);
            value = phi.boundaryField()[patchi][f - patches[patchi].start()];
        }
        return (own[f] == c ? value : -value);
    };

    // Each leaving parcel: its exit face and the fraction of its
    // displacement at which it reaches the face plane
    labelList exitFace(cellOf.size(), -1);
    scalarField reach(cellOf.size(), GREAT);
    label nLeaving = 0;
    forAll(cellOf, p)
    {
        const label c = cellOf[p];
        const vector d = U[p]*dt;
        for (const label f : cells[c])
        {
            const vector n = outNormal(f, c);
            const scalar a = n & (Cf[f] - x[p]);
            const scalar b = n & d;
            if (b > max(a, 0) && a/b < reach[p])
            {
                reach[p] = max(a, 0)/b;
                exitFace[p] = f;
            }
        }
        if (exitFace[p] != -1 && limited(exitFace[p]))
        {
            ++nLeaving;
        }
        else
        {
            exitFace[p] = -1;
        }
    }
    if (nLeaving == 0)
    {
        return 0;
    }

    // Leaving parcels in the order they reach their face
    labelList leaving(nLeaving);
    SortableList<scalar> order(nLeaving);
    nLeaving = 0;
    forAll(exitFace, p)
    {
        if (exitFace[p] != -1)
        {
            leaving[nLeaving] = p;
            order[nLeaving] = reach[p];
            ++nLeaving;
        }
    }
    order.sort();

    // Volume let through each face from each of its two sides
    // (2f from the owner, 2f + 1 from the neighbour)
    scalarField through(2*mesh.nFaces(), Zero);
    label nHeld = 0;
    for (const label k : order.indices())
    {
        const label p = leaving[k];
        const label c = cellOf[p];
        const label f = exitFace[p];
        scalar& done = through[2*f + (own[f] == c ? 0 : 1)];
        const vector n = outNormal(f, c);
        const scalar out = outFlux(f, c) + (Ubulk[c] & n)*mag(Sf[f]);
        const scalar allowed = theta[c]*max(out, 0)*dt;

        if
        (
            allowed > 0
         && (done == 0 || done + volume[p] <= allowed)
        )
        {
            done += volume[p];
        }
        else
        {
            const scalar a = max(n & (Cf[f] - x[p]), 0);
            U[p] -= n*((n & U[p]) - 0.5*a/dt);
            ++nHeld;
        }
    }

    return nHeld;
}


// ************************************************************************* //
