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
    Test-bamKernel

Description
    Verification of the BAM kernel without a mesh (bam-model.md sections 4
    and 5):
    - A1 discrete recursion (I + dt K) v' = v + dt c for 2 and 4 particle
      types (several parcels per type, several cells): the implicit scheme
      matches it to 1e-12 relative;
    - A1 exact solution (2 types): the implicit scheme converges at first
      order (error ratio 2 when dt halves);
    - random parcels: the split correction leaves sum m dU of every cell
      unchanged, and the implicit scheme's momentum change equals the
      impulse sum m dt (A - D u'), to round-off;
    - phi = 0 gives the input back exactly (split: zero correction;
      implicit: the Euler implicit update, bit for bit);
    - phi = 1 gives one increment for all parcels of a cell;
    - packed damping: nothing where phi < 1, cell momentum unchanged to
      round-off where phi = 1, and with one drag rate per cell the velocity
      relative to the cell mean shrinks by exactly 1/(1 + D dt).
    Prints each check with its numbers; exit status 1 on any failure.

\*---------------------------------------------------------------------------*/

#include "blendedAccelerationKernel.H"
#include "Random.H"
#include "IOstreams.H"
#include "SquareMatrix.H"

#include "testChecks.H"

using namespace Foam;


// Solve A x = b by Gaussian elimination with partial pivoting (n small)
static scalarList solveDense(SquareMatrix<scalar> A, scalarList b)
{
    const label n = b.size();
    for (label k = 0; k < n; ++k)
    {
        label piv = k;
        for (label i = k + 1; i < n; ++i)
        {
            if (mag(A(i, k)) > mag(A(piv, k))) piv = i;
        }
        for (label j = 0; j < n; ++j) Swap(A(k, j), A(piv, j));
        Swap(b[k], b[piv]);
        for (label i = k + 1; i < n; ++i)
        {
            const scalar f = A(i, k)/A(k, k);
            for (label j = k; j < n; ++j) A(i, j) -= f*A(k, j);
            b[i] -= f*b[k];
        }
    }
    scalarList x(n);
    for (label i = n - 1; i >= 0; --i)
    {
        scalar s = b[i];
        for (label j = i + 1; j < n; ++j) s -= A(i, j)*x[j];
        x[i] = s/A(i, i);
    }
    return x;
}


// A homogeneous cell: nTypes types, nPer parcels each, fluid at rest.
// One component (z) is enough: the scheme acts per component.
struct A1Setup
{
    scalarList D, G, w;     // per type
    scalar phi;
};


// v after nSteps of the recursion (I + dt K) v' = v + dt c, per type
static scalarList recursion
(
    const A1Setup& s, const scalarList& v0, const scalar dt, const label nSteps
)
{
    const label n = s.D.size();
    SquareMatrix<scalar> IK(n, Zero);
    scalarList c(n, Zero);
    scalar Gbar = 0;
    forAll(s.G, j) Gbar += s.w[j]*s.G[j];
    for (label i = 0; i < n; ++i)
    {
        for (label j = 0; j < n; ++j)
        {
            IK(i, j) = (i == j ? 1 + dt*(1 - s.phi)*s.D[i] : 0)
                     + dt*s.phi*s.w[j]*s.D[j];
        }
        c[i] = (1 - s.phi)*s.G[i] + s.phi*Gbar;
    }
    scalarList v(v0);
    for (label k = 0; k < nSteps; ++k)
    {
        scalarList rhs(n);
        forAll(rhs, i) rhs[i] = v[i] + dt*c[i];
        v = solveDense(IK, rhs);
    }
    return v;
}


// The same with the kernel: parcels of each type spread over nCells cells
// of identical composition, unequal parcel masses within a type
static scalarList kernelA1
(
    const A1Setup& s, const scalarList& v0, const scalar dt, const label nSteps,
    const label nPer, const label nCells, scalar& spread
)
{
    const label n = s.D.size();
    const label N = n*nPer*nCells;
    labelList cellOf(N), typeOf(N);
    scalarList mass(N), DDt(N);
    List<vector> dUA(N), u(N), u1(N);
    scalarList phi(nCells, s.phi);

    label p = 0;
    for (label c = 0; c < nCells; ++c)
    {
        for (label i = 0; i < n; ++i)
        {
            // parcel masses 1, 2, ..., nPer scaled to the type's fraction
            const scalar sum = nPer*(nPer + 1)/2.0;
            for (label k = 0; k < nPer; ++k)
            {
                cellOf[p] = c;
                typeOf[p] = i;
                mass[p] = s.w[i]*(k + 1)/sum;
                DDt[p] = dt*s.D[i];
                dUA[p] = vector(0, 0, dt*s.G[i]);
                u[p] = vector(0, 0, v0[i]);
                ++p;
            }
        }
    }

    for (label k = 0; k < nSteps; ++k)
    {
        BAM::implicitVelocity(nCells, cellOf, mass, DDt, dUA, u, phi, u1);
        u = u1;
    }

    // all parcels of a type must agree
    scalarList v(n, Zero);
    spread = 0;
    forAll(u, q)
    {
        v[typeOf[q]] = u[q].z();
    }
    forAll(u, q)
    {
        spread = max(spread, mag(u[q].z() - v[typeOf[q]]));
    }
    return v;
}


// Exact solution for 2 types (bam-model.md A1): (V, delta) at time t
static scalarList exactA1(const A1Setup& s, const scalarList& v0, const scalar t)
{
    const scalar D1 = s.D[0], D2 = s.D[1], w1 = s.w[0], w2 = s.w[1];
    const scalar G1 = s.G[0], G2 = s.G[1], f = s.phi;
    const scalar Dbar = w1*D1 + w2*D2, Dtil = w2*D1 + w1*D2, dD = D1 - D2;
    const scalar M11 = Dbar, M12 = w1*w2*dD, M21 = (1 - f)*dD, M22 = (1 - f)*Dtil;
    const scalar tr = Dbar + (1 - f)*Dtil, det = (1 - f)*D1*D2;
    const scalar disc = Foam::sqrt(tr*tr - 4*det);
    const scalar l1 = 0.5*(tr + disc), l2 = 0.5*(tr - disc);
    const scalar Vinf = w1*G1/D1 + w2*G2/D2, dinf = G1/D1 - G2/D2;
    const scalar y1 = w1*v0[0] + w2*v0[1] - Vinf, y2 = v0[0] - v0[1] - dinf;
    const scalar e1 = Foam::exp(-l1*t), e2 = Foam::exp(-l2*t);
    // [e1 (M - l2 I) - e2 (M - l1 I)] y / (l1 - l2)
    const scalar V = Vinf
      + ((e1*(M11 - l2) - e2*(M11 - l1))*y1 + (e1 - e2)*M12*y2)/(l1 - l2);
    const scalar d = dinf
      + ((e1 - e2)*M21*y1 + (e1*(M22 - l2) - e2*(M22 - l1))*y2)/(l1 - l2);
    // back to type velocities: v1 = V + w2 d, v2 = V - w1 d
    scalarList v(2);
    v[0] = V + w2*d;
    v[1] = V - w1*d;
    return v;
}


static void testA1Recursion(const A1Setup& s, const word& name)
{
    const scalarList v0(s.D.size(), Zero);
    const scalar dt = 1e-3;
    const label nSteps = 200;
    scalar spread;
    const scalarList ref = recursion(s, v0, dt, nSteps);
    const scalarList got = kernelA1(s, v0, dt, nSteps, 3, 4, spread);
    scalar err = 0, scale = 0;
    forAll(ref, i)
    {
        err = max(err, mag(got[i] - ref[i]));
        scale = max(scale, mag(ref[i]));
    }
    // 200 steps of a contraction: round-off does not accumulate beyond
    // a few hundred ulps
    check(err <= 1e-12*scale, "A1 recursion " + name + ", max |v - v_ref|/max|v_ref|", err/scale, 1e-12);
    check(spread <= 1e-13*scale, "A1 " + name + ", parcels of one type agree", spread/scale, 1e-13);
}


static void testA1Convergence(const A1Setup& s)
{
    const scalarList v0(2, Zero);
    const scalar T = 0.1;
    scalarList err(2);
    forAll(err, k)
    {
        const scalar dt = 2e-3/(1 << k);
        const label nSteps = label(T/dt + 0.5);
        scalar spread;
        const scalarList got = kernelA1(s, v0, dt, nSteps, 2, 1, spread);
        const scalarList ex = exactA1(s, v0, T);
        err[k] = max(mag(got[0] - ex[0]), mag(got[1] - ex[1]));
        Info<< "  A1 exact, dt = " << dt << ": v = (" << got[0] << ", "
            << got[1] << "), exact (" << ex[0] << ", " << ex[1]
            << "), error " << err[k] << endl;
    }
    const scalar ratio = err[0]/err[1];
    // first order: the error halves with dt (the next term is O(dt^2))
    check(ratio > 1.8 && ratio < 2.2, "A1 exact solution, error ratio dt/(dt/2)", ratio, 0.2);
}


// Random parcels in a few cells
struct Cloud
{
    labelList cellOf;
    scalarList mass, DDt;
    List<vector> dU, dUA, u0;
};

static Cloud randomCloud(const label N, const label nCells, Random& rnd)
{
    Cloud c;
    c.cellOf.setSize(N);
    c.mass.setSize(N);
    c.DDt.setSize(N);
    c.dU.setSize(N);
    c.dUA.setSize(N);
    c.u0.setSize(N);
    forAll(c.cellOf, p)
    {
        c.cellOf[p] = rnd.position<label>(0, nCells - 1);
        c.mass[p] = pow(10, rnd.position<scalar>(-9, -5));
        c.DDt[p] = pow(10, rnd.position<scalar>(-3, 2));
        c.dU[p] = rnd.sample01<vector>() - vector::uniform(0.5);
        c.dUA[p] = rnd.sample01<vector>() - vector::uniform(0.5);
        c.u0[p] = rnd.sample01<vector>() - vector::uniform(0.5);
    }
    return c;
}


static void testRandom()
{
    Random rnd(1234);
    const label N = 2000, nCells = 7;
    const Cloud c = randomCloud(N, nCells, rnd);
    scalarList phi(nCells);
    forAll(phi, i) phi[i] = rnd.sample01<scalar>();

    // split: sum m correction = 0 per cell, relative to sum m |dU|
    List<vector> corr(N);
    BAM::splitCorrection(nCells, c.cellOf, c.mass, c.dU, phi, corr);
    List<vector> sumMC(nCells, Zero);
    scalarList sumMdU(nCells, Zero);
    forAll(corr, p)
    {
        sumMC[c.cellOf[p]] += c.mass[p]*corr[p];
        sumMdU[c.cellOf[p]] += c.mass[p]*mag(c.dU[p]);
    }
    scalar worst = 0;
    forAll(sumMC, i) worst = max(worst, mag(sumMC[i])/sumMdU[i]);
    // round-off of a sum of about N/nCells terms, relative to sum |terms|
    const scalar tolSum = 2*N/nCells*eps;
    check(worst <= tolSum, "split: |sum m correction|/sum m|dU| per cell, random parcels", worst, tolSum);

    // implicit: sum m (u1 - u0) = sum m (dUA - DDt u1) per cell
    List<vector> u1(N);
    BAM::implicitVelocity(nCells, c.cellOf, c.mass, c.DDt, c.dUA, c.u0, phi, u1);
    List<vector> lhs(nCells, Zero), rhs(nCells, Zero);
    scalarList scale(nCells, Zero);
    forAll(u1, p)
    {
        const label i = c.cellOf[p];
        lhs[i] += c.mass[p]*(u1[p] - c.u0[p]);
        rhs[i] += c.mass[p]*(c.dUA[p] - c.DDt[p]*u1[p]);
        scale[i] += c.mass[p]*(mag(c.dUA[p]) + c.DDt[p]*mag(u1[p]) + mag(c.u0[p]));
    }
    worst = 0;
    forAll(lhs, i) worst = max(worst, mag(lhs[i] - rhs[i])/scale[i]);
    check(worst <= tolSum, "implicit: |sum m du - sum m dt(A - D u')|/scale per cell", worst, tolSum);

    // phi = 0: input back exactly
    const scalarList phi0(nCells, Zero);
    BAM::splitCorrection(nCells, c.cellOf, c.mass, c.dU, phi0, corr);
    scalar maxCorr = 0;
    forAll(corr, p) maxCorr = max(maxCorr, mag(corr[p]));
    check(maxCorr == 0, "split, phi = 0: max |correction|", maxCorr, 0);

    BAM::implicitVelocity(nCells, c.cellOf, c.mass, c.DDt, c.dUA, c.u0, phi0, u1);
    scalar maxDiff = 0;
    forAll(u1, p)
    {
        const vector euler = (c.u0[p] + c.dUA[p])/(1 + c.DDt[p]);
        maxDiff = max(maxDiff, mag(u1[p] - euler));
    }
    check(maxDiff == 0, "implicit, phi = 0: max |u' - Euler implicit|", maxDiff, 0);

    // phi = 1: one increment for all parcels of a cell
    const scalarList phi1(nCells, 1.0);
    BAM::splitCorrection(nCells, c.cellOf, c.mass, c.dU, phi1, corr);
    List<vector> first(nCells, vector::max);
    scalar spreadSplit = 0, spreadImpl = 0;
    forAll(corr, p)
    {
        const vector inc = c.dU[p] + corr[p];
        vector& f = first[c.cellOf[p]];
        if (f == vector::max) f = inc;
        spreadSplit = max(spreadSplit, mag(inc - f));
    }
    BAM::implicitVelocity(nCells, c.cellOf, c.mass, c.DDt, c.dUA, c.u0, phi1, u1);
    first = vector::max;
    forAll(u1, p)
    {
        const vector inc = u1[p] - c.u0[p];
        vector& f = first[c.cellOf[p]];
        if (f == vector::max) f = inc;
        spreadImpl = max(spreadImpl, mag(inc - f));
    }
    // a few ulps of the terms (all of order 1 here)
    const scalar tolOne = 8*eps;
    check(spreadSplit <= tolOne, "split, phi = 1: spread of the increments in a cell", spreadSplit, tolOne);
    check(spreadImpl <= tolOne, "implicit, phi = 1: spread of the increments in a cell", spreadImpl, tolOne);
}


static void testPackedDamping()
{
    Random rnd(4321);
    const label N = 2000, nCells = 8;
    Cloud c = randomCloud(N, nCells, rnd);
    // even cells packed, odd cells not
    scalarList phi(nCells);
    forAll(phi, i) phi[i] = (i % 2 == 0) ? 1 : 0.999;

    List<vector> corr(N, Zero);
    BAM::packedDamping(nCells, c.cellOf, c.mass, c.DDt, c.u0, phi, corr);
    scalar maxLoose = 0;
    List<vector> sumMC(nCells, Zero);
    scalarList scale(nCells, Zero);
    forAll(corr, p)
    {
        const label i = c.cellOf[p];
        if (phi[i] < 1) maxLoose = max(maxLoose, mag(corr[p]));
        sumMC[i] += c.mass[p]*corr[p];
        scale[i] += c.mass[p]*mag(c.u0[p]);
    }
    check(maxLoose == 0, "packed damping, phi < 1: max |correction|", maxLoose, 0);
    scalar worst = 0;
    forAll(sumMC, i) worst = max(worst, mag(sumMC[i])/scale[i]);
    const scalar tolSum = 2*N/nCells*eps;
    check(worst <= tolSum, "packed damping: |sum m du|/sum m|u| per packed cell", worst, tolSum);

    // one drag rate per cell: u_p - ubar -> (u_p - ubar)/(1 + DDt)
    forAll(c.DDt, p) c.DDt[p] = 0.1*(1 + c.cellOf[p]);
    corr = Zero;
    BAM::packedDamping(nCells, c.cellOf, c.mass, c.DDt, c.u0, phi, corr);
    List<vector> ubar(nCells, Zero);
    scalarList M(nCells, Zero);
    forAll(c.u0, p)
    {
        ubar[c.cellOf[p]] += c.mass[p]*c.u0[p];
        M[c.cellOf[p]] += c.mass[p];
    }
    forAll(ubar, i) ubar[i] /= M[i];
    scalar err = 0;
    forAll(c.u0, p)
    {
        const label i = c.cellOf[p];
        if (phi[i] < 1) continue;
        const vector rel1 = c.u0[p] + corr[p] - ubar[i];
        err = max(err, mag(rel1 - (c.u0[p] - ubar[i])/(1 + c.DDt[p])));
    }
    // the cell mean carries the round-off of its sum (velocities of order 1)
    check(err <= tolSum, "packed damping, one rate: max |rel' - rel/(1 + D dt)|", err, tolSum);
}


// Type exchange: each type's cell mean relaxes towards the cell's by
// 1/(1 + x); parcels' velocities about their type's mean are kept; every
// cell keeps its momentum; x = 0 changes nothing
static void testTypeExchange()
{
    Random rnd(4321);
    const label N = 3000, nCells = 5, nTypes = 3;
    const Cloud c = randomCloud(N, nCells, rnd);
    labelList typeOf(N);
    forAll(typeOf, p) typeOf[p] = rnd.position<label>(0, nTypes - 1);
    scalarList x(nCells);
    forAll(x, i) x[i] = pow(10, rnd.position<scalar>(-3, 3));

    List<vector> corr(N, Zero);
    BAM::typeExchange(nCells, c.cellOf, typeOf, c.mass, c.u0, x, corr);

    // the means before and after, per cell and per (cell, type)
    scalarList M(nCells, Zero), Mt(nCells*nTypes, Zero);
    List<vector> P0(nCells, Zero), P1(nCells, Zero);
    List<vector> Pt0(nCells*nTypes, Zero), Pt1(nCells*nTypes, Zero);
    scalarList scale(nCells, Zero);
    forAll(c.cellOf, p)
    {
        const label i = c.cellOf[p], k = i*nTypes + typeOf[p];
        const vector u1 = c.u0[p] + corr[p];
        M[i] += c.mass[p];
        Mt[k] += c.mass[p];
        P0[i] += c.mass[p]*c.u0[p];
        P1[i] += c.mass[p]*u1;
        Pt0[k] += c.mass[p]*c.u0[p];
        Pt1[k] += c.mass[p]*u1;
        scale[i] += c.mass[p]*mag(c.u0[p]);
    }
    scalar worstP = 0, worstRate = 0, worstFluct = 0;
    forAll(M, i)
    {
        worstP = max(worstP, mag(P1[i] - P0[i])/scale[i]);
        const vector Uc = P0[i]/M[i];
        for (label t = 0; t < nTypes; ++t)
        {
            const label k = i*nTypes + t;
            if (Mt[k] == 0) continue;
            const vector want = Uc + (Pt0[k]/Mt[k] - Uc)/(1 + x[i]);
            worstRate = max(worstRate, mag(Pt1[k]/Mt[k] - want));
        }
    }
    // every parcel of a (cell, type) gets the same increment
    List<vector> first(nCells*nTypes, vector::uniform(GREAT));
    forAll(corr, p)
    {
        const label k = c.cellOf[p]*nTypes + typeOf[p];
        if (first[k].x() == GREAT) first[k] = corr[p];
        worstFluct = max(worstFluct, mag(corr[p] - first[k]));
    }
    const scalar tolSum = 2*N/nCells*eps;
    check(worstP <= tolSum, "type exchange: |sum m du|/sum m|u| per cell", worstP, tolSum);
    check(worstRate <= tolSum, "type exchange: max |U_t' - (U_c + (U_t - U_c)/(1 + x))|", worstRate, tolSum);
    check(worstFluct == 0, "type exchange: spread of the increments of one type in a cell", worstFluct, 0);

    x = Zero;
    corr = Zero;
    BAM::typeExchange(nCells, c.cellOf, typeOf, c.mass, c.u0, x, corr);
    scalar maxCorr = 0;
    forAll(corr, p) maxCorr = max(maxCorr, mag(corr[p]));
    check(maxCorr == 0, "type exchange, x = 0: max |correction|", maxCorr, 0);

    // the agitation of one cell of two parcels of equal mass at +-v: v
    const labelList one(2, Zero);
    const scalarList m2(2, 1e-6);
    const List<vector> u2({vector(0.3, 0, 0), vector(-0.3, 0, 0)});
    const scalar sigma = BAM::cellAgitation(1, one, m2, u2)[0];
    check(mag(sigma - 0.3) <= 4*eps, "agitation of two parcels at +-0.3 m/s", mag(sigma - 0.3), 4*eps);
}


// Held packing: a steady theta is its own held theta; a rise is taken at
// once; after a fall from theta0 to theta1 at t = 0 the held theta is
// theta1 + (theta0 - theta1) exp(-t/tau) at every step, exactly (the
// recursion is that exponential sampled at the steps, to round-off); and
// it never falls below the cell's theta
static void testHoldPacking()
{
    const scalar tau = 0.05, dt = 2e-4, a = Foam::exp(-dt/tau);
    const scalar th0 = 0.58, th1 = 0.31;
    scalarList hold({0.45, 0.2, 0.6});
    const scalarList steady(hold);
    BAM::holdPacking(steady, a, hold);
    scalar err = max(mag(hold - steady));
    check(err <= 4*eps, "held packing, steady theta: max |theta_h - theta|", err, 4*eps);

    scalarList theta({th1, th0, th1});
    hold = scalarList({th0, 0.1, th1});
    BAM::holdPacking(theta, a, hold);
    check(hold[1] == th0, "held packing, a rise: theta_h = theta at once", mag(hold[1] - th0), 0);

    scalar worst = 0, below = 0;
    hold = scalarList({th0, th0, th0});
    const label n = 1000;
    for (label k = 1; k <= n; ++k)
    {
        BAM::holdPacking(theta, a, hold);
        const scalar want = th1 + (th0 - th1)*Foam::exp(-k*dt/tau);
        worst = max(worst, mag(hold[0] - want));
        below = max(below, theta[0] - hold[0]);
    }
    // each step's error grows by one rounding of (th0 - th1) a^k
    const scalar tol = 4*n*eps;
    check(worst <= tol, "held packing, a fall: max |theta_h - (theta1 + dtheta e^{-t/tau})|", worst, tol);
    check(below <= 0, "held packing: theta - theta_h, largest", below, 0);
}


int main(int argc, char *argv[])
{
    Info<< "BAM kernel verification" << nl << endl;

    A1Setup two;
    two.D = scalarList({50, 8});          // 1/s
    two.G = scalarList({-9.81*0.6, -9.81*0.9});
    two.w = scalarList({0.4, 0.6});
    for (const scalar f : {0.0, 0.3, 0.7, 1.0})
    {
        two.phi = f;
        testA1Recursion(two, "2 types, phi " + name(f));
    }
    two.phi = 0.5;
    testA1Convergence(two);

    A1Setup four;
    four.D = scalarList({120, 40, 9, 2.5});
    four.G = scalarList({-3, -6, -8, -9.5});
    four.w = scalarList({0.1, 0.2, 0.3, 0.4});
    for (const scalar f : {0.0, 0.5, 0.95})
    {
        four.phi = f;
        testA1Recursion(four, "4 types, phi " + name(f));
    }

    testRandom();
    testPackedDamping();
    testTypeExchange();
    testHoldPacking();

    return checksDone();
}


// ************************************************************************* //
