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

#include "blendedAccelerationKernel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace
{

// Mass-weighted sum over each cell of a parcel quantity
template<class Type>
void cellMassSum
(
    const label nCells,
    const labelUList& cellOf,
    const scalarUList& mass,
    const UList<Type>& value,
    List<Type>& sum
)
{
    sum.setSize(nCells);
    sum = Zero;
    forAll(cellOf, p)
    {
        sum[cellOf[p]] += mass[p]*value[p];
    }
}

// Mass-weighted mean over each cell of a parcel quantity (cell masses M)
template<class Type>
void cellMassMean
(
    const label nCells,
    const labelUList& cellOf,
    const scalarUList& mass,
    const scalarUList& M,
    const UList<Type>& value,
    List<Type>& mean
)
{
    cellMassSum(nCells, cellOf, mass, value, mean);
    forAll(mean, c)
    {
        if (M[c] > 0)
        {
            mean[c] /= M[c];
        }
    }
}

// Mass of each cell
scalarList cellMass
(
    const label nCells,
    const labelUList& cellOf,
    const scalarUList& mass
)
{
    scalarList M(nCells, Zero);
    forAll(cellOf, p)
    {
        M[cellOf[p]] += mass[p];
    }
    return M;
}

} // End anonymous namespace
} // End namespace Foam


Foam::List<Foam::vector> Foam::BAM::cellMean
(
    const label nCells,
    const labelUList& cellOf,
    const scalarUList& mass,
    const UList<vector>& value
)
{
    List<vector> mean;
    cellMassMean(nCells, cellOf, mass, cellMass(nCells, cellOf, mass), value, mean);
    return mean;
}


void Foam::BAM::splitCorrection
(
    const label nCells,
    const labelUList& cellOf,
    const scalarUList& mass,
    const UList<vector>& dU,
    const scalarUList& phi,
    UList<vector>& correction
)
{
    const scalarList M(cellMass(nCells, cellOf, mass));

    List<vector> meanDU;
    cellMassMean(nCells, cellOf, mass, M, dU, meanDU);

    forAll(cellOf, p)
    {
        const label c = cellOf[p];
        correction[p] = phi[c]*(meanDU[c] - dU[p]);
    }
}


void Foam::BAM::packedDamping
(
    const label nCells,
    const labelUList& cellOf,
    const scalarUList& mass,
    const scalarUList& DDt,
    const UList<vector>& u,
    const scalarUList& phi,
    UList<vector>& correction
)
{
    const scalarList M(cellMass(nCells, cellOf, mass));

    List<vector> ubar;
    cellMassMean(nCells, cellOf, mass, M, u, ubar);

    // The relaxation of parcel p towards ubar, computed twice rather than
    // stored: no per-parcel list on the hot path
    auto relax = [&](const label p, const label c)
    {
        return -DDt[p]/(1 + DDt[p])*(u[p] - ubar[c]);
    };

    // Parcels of different drag relax at different rates: the sum of m du
    // is not zero by itself
    List<vector> sumMdu(nCells, Zero);
    forAll(cellOf, p)
    {
        const label c = cellOf[p];
        if (phi[c] >= 1)
        {
            sumMdu[c] += mass[p]*relax(p, c);
        }
    }
    forAll(cellOf, p)
    {
        const label c = cellOf[p];
        if (phi[c] >= 1)
        {
            correction[p] += relax(p, c) - sumMdu[c]/M[c];
        }
    }
}


void Foam::BAM::implicitVelocity
(
    const label nCells,
    const labelUList& cellOf,
    const scalarUList& mass,
    const scalarUList& DDt,
    const UList<vector>& dUA,
    const UList<vector>& u0,
    const scalarUList& phi,
    UList<vector>& u1
)
{
    const scalarList M(cellMass(nCells, cellOf, mass));

    // M*Abar*dt
    List<vector> MdUA;
    cellMassSum(nCells, cellOf, mass, dUA, MdUA);

    // u1 holds b_p/a_p from here on
    List<vector> MDb(nCells, Zero);     // sum m_p DDt_p b_p/a_p
    scalarList MDa(nCells, Zero);       // sum m_p DDt_p/a_p
    forAll(cellOf, p)
    {
        const label c = cellOf[p];
        const scalar f = phi[c];
        const scalar a = 1 + (1 - f)*DDt[p];
        u1[p] = (u0[p] + (1 - f)*dUA[p] + f*MdUA[c]/M[c])/a;
        MDb[c] += mass[p]*DDt[p]*u1[p];
        MDa[c] += mass[p]*DDt[p]/a;
    }

    forAll(cellOf, p)
    {
        const label c = cellOf[p];
        const scalar f = phi[c];
        if (f > 0)
        {
            // dt*phi*S with S = (MDb/M)/(1 + phi*MDa/M)
            const vector phiSdt = f*MDb[c]/(M[c] + f*MDa[c]);
            u1[p] -= phiSdt/(1 + (1 - f)*DDt[p]);
        }
    }
}


void Foam::BAM::typeExchange
(
    const label nCells,
    const labelUList& cellOf,
    const labelUList& typeOf,
    const scalarUList& mass,
    const UList<vector>& u,
    const scalarUList& x,
    UList<vector>& correction
)
{
    label nTypes = 0;
    forAll(typeOf, p)
    {
        nTypes = max(nTypes, typeOf[p] + 1);
    }

    const scalarList M(cellMass(nCells, cellOf, mass));
    List<vector> Uc;
    cellMassMean(nCells, cellOf, mass, M, u, Uc);

    // Each (cell, type)'s mass and momentum
    scalarList Mt(nCells*nTypes, Zero);
    List<vector> Pt(nCells*nTypes, Zero);
    forAll(cellOf, p)
    {
        const label k = cellOf[p]*nTypes + typeOf[p];
        Mt[k] += mass[p];
        Pt[k] += mass[p]*u[p];
    }
    forAll(Pt, k)
    {
        if (Mt[k] > 0)
        {
            const label c = k/nTypes;
            Pt[k] = -(x[c]/(1 + x[c]))*(Pt[k]/Mt[k] - Uc[c]);
        }
    }
    forAll(cellOf, p)
    {
        correction[p] += Pt[cellOf[p]*nTypes + typeOf[p]];
    }
}


Foam::scalarList Foam::BAM::cellAgitation
(
    const label nCells,
    const labelUList& cellOf,
    const scalarUList& mass,
    const UList<vector>& u
)
{
    const scalarList M(cellMass(nCells, cellOf, mass));
    List<vector> Uc;
    cellMassMean(nCells, cellOf, mass, M, u, Uc);

    scalarList var(nCells, Zero);
    forAll(cellOf, p)
    {
        var[cellOf[p]] += mass[p]*magSqr(u[p] - Uc[cellOf[p]]);
    }
    forAll(var, c)
    {
        var[c] = M[c] > 0 ? sqrt(var[c]/M[c]) : 0;
    }
    return var;
}


void Foam::BAM::holdPacking
(
    const scalarUList& theta,
    const scalar a,
    UList<scalar>& hold
)
{
    forAll(theta, c)
    {
        hold[c] = max(theta[c], a*hold[c] + (1 - a)*theta[c]);
    }
}


// ************************************************************************* //
