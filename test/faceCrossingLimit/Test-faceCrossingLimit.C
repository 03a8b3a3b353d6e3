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
    Test-faceCrossingLimit

Description
    Verification of limitFaceCrossing on two stacked 10 x 10 x 2 mm
    cells (case/, inner face at z = 2 mm, walls around).  In cell 0 a
    sheet of 10 parcels of 1e-11 m^3 lies below the inner face at
    distances 5e-8 ... 5e-7 m, each with a correction of 1 cm/s up and
    0.3 cm/s along x; dt = 1e-4 s, so each would cross.  The cell volume
    fractions are 0.5 and 0.4 and the face's correction flux is
    1 cm/s times the face area, so the face may take theta_0 phi dt =
    5e-11 m^3: the five nearest parcels.  Checked, each to round-off:
    - those five keep their correction; the other five keep their x part
      and move half way to the face, and the count returned is 5;
    - with the flux reversed none crosses upwards (all ten held);
    - with no flux but a bulk velocity of cell 0 of 1 cm/s up: five again;
    - a parcel 1 mm below the face, and one at the floor moving down
      (a wall face, left to the tracking), keep their corrections;
    - parcels of cell 1 moving down against an upward flux are held.
    Prints each check with its numbers; exit status 1 on any failure.

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "faceCrossingLimit.H"

#include "testChecks.H"

using namespace Foam;


int main(int argc, char *argv[])
{
    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"

    const scalar dt = 1e-4, w = 1e-2, V = 1e-11, zFace = 2e-3;
    const scalarList theta({0.5, 0.4});
    const label nSheet = 10;

    label innerFace = -1;
    forAll(mesh.faceOwner(), f)
    {
        if (mesh.isInternalFace(f)) innerFace = f;
    }
    const scalar A = mag(mesh.faceAreas()[innerFace]);
    // Sign of the face normal along z: the owner is the cell below?
    const scalar up = (mesh.faceAreas()[innerFace].z() > 0 ? 1 : -1);

    surfaceScalarField phi
    (
        IOobject("phi", runTime.timeName(), mesh),
        mesh,
        dimensionedScalar(dimVolume/dimTime, Zero)
    );

    // The sheet in cell 0 (the cell below the face), then extra parcels
    labelList cellOf;
    List<point> x;
    scalarList vol;
    List<vector> U;
    auto add = [&](label c, point p, vector u)
    {
        cellOf.append(c); x.append(p); vol.append(V); U.append(u);
    };
    const label below = mesh.findCell(point(5e-3, 5e-3, 1e-3));
    const label above = mesh.findCell(point(5e-3, 5e-3, 3e-3));
    for (label i = 1; i <= nSheet; ++i)
    {
        // Listed farthest first: the order of the list must not matter
        const scalar d = (nSheet + 1 - i)*5e-8;
        add(below, point(5e-3, 5e-3, zFace - d), vector(3e-3, 0, w));
    }
    const List<point> x0(x);
    const List<vector> U0(U);
    // Round-off: the distance to the face is a difference of coordinates
    // near zFace (eps zFace each), divided by dt; the velocity's own eps w
    const scalar tol = 2*eps*(2*zFace/dt + w);

    auto sheet = [&]
    (
        const string& what,
        const scalar flux,
        const vector& bulk,
        const label nThrough
    )
    {
        List<vector> u(U0);
        phi[innerFace] = up*flux*A;
        const List<vector> Ubulk({bulk, Zero});
        const label nHeld =
            limitFaceCrossing
            (
                mesh, cellOf, x0, vol, theta, phi, Ubulk, dt, u
            );
        check(nHeld == nSheet - nThrough, what + ": parcels held", nHeld, 0);
        scalar err = 0;
        forAll(u, i)
        {
            const scalar d = zFace - x0[i].z();
            const bool through = (i >= nSheet - nThrough);  // the nearest
            const vector expect =
                through ? U0[i] : vector(U0[i].x(), 0, 0.5*d/dt);
            err = max(err, mag(u[i] - expect));
        }
        check(err <= tol, what + ": max |U - expected| (m/s)", err, tol);
    };

    Info<< "Sheet of " << nSheet << " parcels below the inner face, theta "
        << theta << ", dt " << dt << endl;
    sheet("flux up", w, Zero, 5);
    sheet("flux down", -w, Zero, 0);
    sheet("no flux, bulk velocity up", 0, vector(0, 0, w), 5);

    // Parcels that must be left alone, and one of cell 1 against the flux
    {
        cellOf.clear(); x.clear(); vol.clear(); U.clear();
        add(below, point(5e-3, 5e-3, zFace - 1e-3), vector(0, 0, w));
        add(below, point(5e-3, 5e-3, 2e-8), vector(0, 0, -w));
        add(above, point(5e-3, 5e-3, zFace + 4e-7), vector(0, 0, -w));
        List<vector> u(U);
        phi[innerFace] = up*w*A;
        const label nHeld =
            limitFaceCrossing
            (
                mesh, cellOf, x, vol, theta, phi, List<vector>(2, Zero), dt, u
            );
        check(nHeld == 1, "far parcel, floor parcel, one against the flux: held", nHeld, 0);
        check(mag(u[0] - U[0]) == 0, "parcel 1 mm below the face: |dU|", mag(u[0] - U[0]), 0);
        check(mag(u[1] - U[1]) == 0, "parcel at the floor (wall): |dU|", mag(u[1] - U[1]), 0);
        const scalar err = mag(u[2] - vector(0, 0, -0.5*4e-7/dt));
        check(err <= tol, "parcel of cell 1 against the flux: half way, |U - expected|", err, tol);
    }

    return checksDone();
}


// ************************************************************************* //
