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

#include "BlendedAcceleration.H"
#include "IOmanip.H"
#include "readInRange.H"
#include "blendedAccelerationKernel.H"
#include "faceCrossingLimit.H"
#include "surfaceFields.H"
#include "zeroGradientFvPatchFields.H"
#include "stockInner.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class CloudType>
const Foam::Enum
<
    typename Foam::PackingModels::BlendedAcceleration<CloudType>::scheme
>
Foam::PackingModels::BlendedAcceleration<CloudType>::schemeNames
({
    { scheme::split, "split" },
    { scheme::implicit, "implicit" },
});


template<class CloudType>
const Foam::Enum
<
    typename Foam::PackingModels::BlendedAcceleration<CloudType>::exchange
>
Foam::PackingModels::BlendedAcceleration<CloudType>::exchangeNames
({
    { exchange::none, "none" },
    { exchange::constant, "constant" },
    { exchange::collision, "collision" },
});


template<class CloudType>
const Foam::Enum
<
    typename Foam::PackingModels::BlendedAcceleration<CloudType>::measure
>
Foam::PackingModels::BlendedAcceleration<CloudType>::measureNames
({
    { measure::cell, "cell" },
    { measure::hold, "hold" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::word Foam::PackingModels::BlendedAcceleration<CloudType>::innerType
(
    const dictionary& coeffs
)
{
    // Any packing model with the inner interface (innerPackingModel), and
    // the v1912 ones stockInner answers for; none makes BAM a pure blend of
    // drag and gravity.  Refused by name, before they are built: this
    // model itself, and v1912's explicit model, which corrects a parcel
    // only when it moves towards denser packing relative to the local
    // mean: the blend takes those relative velocities away, so a packed
    // bed over-packs (cell volume fraction 0.78-0.92 against close pack
    // 0.65 in all five variants of the stability corner explicitInner, dt
    // down to a quarter included)
    const string allowed(stockInner::allowed());

    if (!coeffs.found("packingModel"))
    {
        FatalIOErrorInFunction(coeffs)
            << setprecision(6) << "missing keyword 'packingModel' (the inner contact-stress"
            << " model) in " << coeffs.name() << "; allowed " << allowed
            << exit(FatalIOError);
    }
    const word type(coeffs.get<word>("packingModel"));
    if (type == "explicit")
    {
        FatalIOErrorInFunction(coeffs)
            << setprecision(6) << "packingModel explicit in " << coeffs.name()
            << " is not an allowed inner packing model: the blend removes the"
            << " relative velocities its correction acts on, and a packed bed"
            << " over-packs (validation/stability, corner explicitInner); allowed "
            << allowed << "; implicit: v1912's implicitCoeffs"
            << exit(FatalIOError);
    }
    if (type == typeName)
    {
        FatalIOErrorInFunction(coeffs)
            << setprecision(6) << "packingModel " << type << " in " << coeffs.name()
            << " is not an allowed inner packing model; allowed " << allowed
            << exit(FatalIOError);
    }
    return type;
}


template<class CloudType>
Foam::autoPtr<Foam::PackingModel<CloudType>>
Foam::PackingModels::BlendedAcceleration<CloudType>::newInner
(
    const dictionary& coeffs,
    CloudType& owner
)
{
    innerType(coeffs);
    return PackingModel<CloudType>::New(coeffs, owner);
}


template<class CloudType>
Foam::autoPtr<Foam::innerPackingModel>
Foam::PackingModels::BlendedAcceleration<CloudType>::newStockInner() const
{
    if (dynamic_cast<const innerPackingModel*>(&inner_()))
    {
        return nullptr;
    }
    const word type(coeffs_.get<word>("packingModel"));
    if (!stockInner::types().found(type))
    {
        FatalIOErrorInFunction(coeffs_)
            << setprecision(6) << "packingModel " << type << " in " << coeffs_.name()
            << " is not an allowed inner packing model; allowed "
            << stockInner::allowed() << exit(FatalIOError);
    }
    return autoPtr<innerPackingModel>
    (
        new stockInner(type, coeffs_, this->owner().mesh(), this->owner().name())
    );
}


template<class CloudType>
const Foam::innerPackingModel&
Foam::PackingModels::BlendedAcceleration<CloudType>::innerModel() const
{
    return
        stock_.valid()
      ? stock_()
      : dynamic_cast<const innerPackingModel&>(inner_());
}


template<class CloudType>
Foam::scalar
Foam::PackingModels::BlendedAcceleration<CloudType>::alphaPacked() const
{
    const scalar inner = innerModel().alphaPacked();
    if
    (
        coeffs_.found("alphaPacked")
     && coeffs_.get<word>("packingModel") != "none"
    )
    {
        // One close pack for the stress and for phi: a second one would be
        // ignored without a word
        FatalIOErrorInFunction(coeffs_)
            << setprecision(6) << "alphaPacked "
            << coeffs_.get<scalar>("alphaPacked") << " in " << coeffs_.name()
            << " is given beside the inner model's close pack, alphaPacked "
            << inner << " (packingModel " << coeffs_.get<word>("packingModel")
            << "): give it once, in the inner model (alphaPacked in "
            << coeffs_.name() << " is for the inner packingModel none)"
            << exit(FatalIOError);
    }
    return inner;
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::readExchange()
{
    if (!coeffs_.found("typeExchange"))
    {
        return;
    }
    const dictionary& d =
        readSubDict(coeffs_, "typeExchange", "(type none | constant | collision)");
    exchange_ = readChoice(d, "type", exchangeNames, "a type exchange rate");
    switch (exchange_)
    {
        case exchange::none:
            checkKeywords(d, {"type"}, "typeExchange none");
            break;
        case exchange::constant:
            checkKeywords(d, {"type", "tau", "thetaMin"}, "typeExchange constant");
            exchangeTau_ = readInRange(d, "tau", allowedRange{0, GREAT, true, true});
            exchangeThetaMin_ =
                readInRange(d, "thetaMin", 0, allowedRange{0, 1, false, true});
            break;
        case exchange::collision:
            checkKeywords(d, {"type", "e"}, "typeExchange collision");
            exchangeE_ = readInRange(d, "e", allowedRange{0, 1, false, true});
            break;
    }
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::readMeasure()
{
    if (coeffs_.found("packingMeasure"))
    {
        const dictionary& d =
            readSubDict(coeffs_, "packingMeasure", "(type cell | hold)");
        measure_ = readChoice(d, "type", measureNames, "a packing measure");
        switch (measure_)
        {
            case measure::cell:
                checkKeywords(d, {"type"}, "packingMeasure cell");
                break;
            case measure::hold:
                checkKeywords(d, {"type", "tau"}, "packingMeasure hold");
                holdTau_ = readInRange(d, "tau", allowedRange{0, GREAT, true, true});
                break;
        }
    }
    if (measure_ != measure::hold)
    {
        return;
    }

    // A restart goes on from the held theta it wrote.  A new run starts it
    // at zero, which its first step's max(theta, (1 - a) theta) makes that
    // step's theta
    IOobject io(outputIO(this->owner(), "thetaHoldBAM"));
    io.readOpt() = IOobject::READ_IF_PRESENT;
    thetaHold_.reset
    (
        new volScalarField
        (
            io,
            this->owner().mesh(),
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        )
    );
}


template<class CloudType>
Foam::IOobject
Foam::PackingModels::BlendedAcceleration<CloudType>::outputIO
(
    const CloudType& owner,
    const word& name
)
{
    return IOobject
    (
        owner.name() + ":" + name,
        owner.db().time().timeName(),
        owner.mesh(),
        IOobject::NO_READ,
        IOobject::AUTO_WRITE
    );
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::report
(
    const labelUList& cellOf,
    const scalarUList& mass
) const
{
    // sum m, sum m phi, parcels at phi = 1
    vector sums(Zero);
    forAll(cellOf, p)
    {
        const scalar f = phi_[cellOf[p]];
        sums += vector(mass[p], mass[p]*f, f >= 1 ? 1 : 0);
    }
    reduce(sums, sumOp<vector>());
    const label n = returnReduce(cellOf.size(), sumOp<label>());

    Info<< "    Blended acceleration: mean phi = "
        << (sums.x() > 0 ? sums.y()/sums.x() : 0)
        << ", fraction of parcels at phi = 1: " << (n > 0 ? sums.z()/n : 0)
        << endl;
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::checkMomentum
(
    const labelUList& cellOf,
    const scalarUList& mass,
    const UList<vector>& dU,
    const UList<vector>& corr
) const
{
    // What the blend adds to the particle momentum of each cell, relative
    // to the momentum change sum m |dU| of the cell over the step: zero to
    // round-off for split; for implicit it is the change of the drag
    // impulse, which the gas gets back through UTrans
    const label nCells = phi_.size();
    vectorField added(nCells, Zero);
    scalarField scale(nCells, Zero);
    forAll(cellOf, p)
    {
        added[cellOf[p]] += mass[p]*corr[p];
        scale[cellOf[p]] += mass[p]*mag(dU[p]);
    }
    scalar worst = 0;
    forAll(added, c)
    {
        if (scale[c] > 0)
        {
            worst = max(worst, mag(added[c])/scale[c]);
        }
    }
    Info<< "    Blended acceleration check: max over cells |sum m dU_BAM|"
        << "/sum m |dU| = " << returnReduce(worst, maxOp<scalar>())
        << ", total sum m dU_BAM = " << returnReduce(sum(added), sumOp<vector>())
        << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PackingModels::BlendedAcceleration<CloudType>::BlendedAcceleration
(
    const dictionary& dict,
    CloudType& owner
)
:
    PackingModel<CloudType>(owner),
    coeffs_
    (
        readSubDict(dict, typeName + "Coeffs", "(packingModel " + typeName + ")")
    ),
    scheme_
    (
        readChoice(coeffs_, "scheme", schemeNames, "a blended acceleration scheme")
    ),
    packedDamping_(Foam::readSwitch(coeffs_, "packedDamping")),
    faceLimit_(Foam::readSwitch(coeffs_, "faceCrossingLimit")),
    exchange_(exchange::none),
    exchangeTau_(0),
    exchangeThetaMin_(0),
    exchangeE_(0),
    measure_(measure::cell),
    holdTau_(0),
    thetaHold_(),
    inner_(newInner(coeffs_, owner)),
    stock_(newStockInner()),
    innerWallImpulse_(parcelRequests::of(inner_()).keepWallImpulse()),
    innerWallAbsorb_(parcelRequests::of(inner_()).absorbWallCorrection()),
    blending_(),
    theta_
    (
        outputIO(owner, "thetaBAM"),
        owner.mesh(),
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    phi_
    (
        outputIO(owner, "phiBAM"),
        owner.mesh(),
        dimensionedScalar(dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    )
{
    checkKeywords
    (
        coeffs_,
        {
            "scheme", "packingModel", "packedDamping", "faceCrossingLimit",
            "typeExchange", "packingMeasure", "blendingFunction",
            "alphaPacked", "*Coeffs"
        },
        "packingModel " + typeName
    );

    readExchange();
    readMeasure();

    if (faceLimit_ && !innerModel().hasCorrectionFlux())
    {
        FatalIOErrorInFunction(coeffs_)
            << "faceCrossingLimit on in " << coeffs_.name()
            << " needs the face fluxes of an inner packing model that has"
            << " them (implicit, boundedImplicit), not "
            << coeffs_.get<word>("packingModel") << exit(FatalIOError);
    }

    blending_ =
        BlendingFunction::New
        (
            readSubDict
            (
                coeffs_, "blendingFunction",
                "(type linear | smoothStep | power | table)"
            ),
            alphaPacked()
        );

    Info<< "    Blended acceleration: scheme " << schemeNames[scheme_]
        << ", inner packing model " << inner_->type()
        << ", packed damping " << (packedDamping_ ? "on" : "off")
        << ", face crossing limit " << (faceLimit_ ? "on" : "off")
        << ", type exchange " << exchangeNames[exchange_]
        << ", packing measure " << measureNames[measure_];
    if (measure_ == measure::hold)
    {
        Info<< " (tau " << holdTau_ << " s)";
    }
    Info<< ", phi ";
    blending_->info(Info);
    Info<< endl;
}


template<class CloudType>
Foam::autoPtr<Foam::PackingModel<CloudType>>
Foam::PackingModels::BlendedAcceleration<CloudType>::clone() const
{
    FatalErrorInFunction
        << "The blended acceleration model cannot be cloned: MPPIC is"
        << " transient only and nothing copies its packing model"
        << exit(FatalError);

    return nullptr;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::parcelArrays::
setSize
(
    const label n,
    const bool drag,
    const bool implicit,
    const bool limit,
    const bool exchange,
    const bool collision
)
{
    // DynamicLists: reallocated only when the cloud outgrows them (a step
    // that allocated them anew page-faulted on every one: 6 % of a step
    // at 1e5 parcels, validation/performance/benchmark)
    cell.setSize(n);
    mass.setSize(n);
    inner.setSize(n);
    dU.setSize(n);
    corr.setSize(n);
    if (drag || exchange)
    {
        DDt.setSize(n);
        U.setSize(n);
    }
    if (exchange)
    {
        type.setSize(n);
    }
    if (collision)
    {
        nd2.setSize(n);
        nd3.setSize(n);
    }
    if (implicit)
    {
        u0.setSize(n);
        dUA.setSize(n);
    }
    if (limit)
    {
        x.setSize(n);
        vol.setSize(n);
    }
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::gather
(
    const scalar dt
)
{
    typedef typename CloudType::parcelType parcelType;

    CloudType& cloud = this->owner();
    const bool drag = needsDrag();
    const bool exch = exchange_ != exchange::none;
    const bool coll = exchange_ == exchange::collision;

    parcelArrays& w = work_;
    w.setSize(cloud.size(), drag, scheme_ == scheme::implicit, faceLimit_, exch, coll);

    scalarField& theta = theta_.primitiveFieldRef();
    theta = Zero;

    // The increment of each parcel over the step that is blended: the
    // forces (linear track).  The damping correction (already applied by
    // the damping passes) and the inner model's contact correction (with
    // the averages of this pass) act on each parcel as their models make
    // them.  Damping relaxes a parcel towards the local mean velocity: its
    // cell average is about zero, so blending it would switch it off where
    // phi = 1 and leave the relative velocities there undamped (a settled
    // binary sediment then kept velocity fluctuations of 2 cm/s and
    // re-mixed, in a trial of that blend).  The contact correction carries
    // the sub-cell structure that keeps a bed from over-packing (the
    // implicit model's normal flux blended with the position in the cell),
    // which a cell average destroys, and the implicit model's is the same
    // for all particles at a location already (blending it too let a packed
    // bed over-pack to theta = 1.4 and fail within 500 steps).
    // One pass over the cloud (a linked list: each pass is a cache miss
    // per parcel) gathers all that the later stages need.
    label i = 0;
    for (parcelType& p : cloud)
    {
        w.cell[i] = p.cell();
        w.mass[i] = p.nParticle()*p.mass();
        w.inner[i] = inner_->velocityCorrection(p, dt);
        w.dU[i] = p.dUForce();
        const scalar vol = p.nParticle()*p.volume();
        theta[w.cell[i]] += vol;
        if (faceLimit_)
        {
            w.x[i] = p.position();
            w.vol[i] = vol;
        }
        if (drag)
        {
            w.DDt[i] = p.DDt();
        }
        if (drag || exch)
        {
            w.U[i] = p.U();
        }
        if (exch)
        {
            w.type[i] = p.typeId();
        }
        if (coll)
        {
            const scalar d2 = p.nParticle()*sqr(p.d());
            w.nd2[i] = d2;
            w.nd3[i] = d2*p.d();
        }
        ++i;
    }
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::packing
(
    const scalar dt
)
{
    // theta_ holds each cell's particle volume (gather)
    theta_.primitiveFieldRef() /= this->owner().mesh().V();
    theta_.correctBoundaryConditions();

    if (measure_ == measure::hold)
    {
        volScalarField& hold = thetaHold_();
        BAM::holdPacking
        (
            theta_.primitiveField(), Foam::exp(-dt/holdTau_), hold.primitiveFieldRef()
        );
        hold.correctBoundaryConditions();
    }
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::weight()
{
    const volScalarField& theta =
        measure_ == measure::hold ? thetaHold_() : theta_;
    phi_.primitiveFieldRef() = blending_->value(theta.primitiveField());
    phi_.correctBoundaryConditions();
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::blend()
{
    CloudType& cloud = this->owner();
    const label nCells = cloud.mesh().nCells();
    const scalarField& phi = phi_.primitiveField();
    parcelArrays& w = work_;

    if (scheme_ == scheme::split)
    {
        BAM::splitCorrection(nCells, w.cell, w.mass, w.dU, phi, w.corr);
        return;
    }

    // The stock velocity U1 before the contact correction written as
    // an Euler implicit step u1 = (u0 + dUA)/(1 + DDt) with the
    // recorded DDt: the correction is then exactly zero where phi = 0.
    // u0 = U1 - dUForce holds the damping correction: damping counts
    // as applied before the blended drag step
    forAll(w.cell, i)
    {
        w.u0[i] = w.U[i] - w.dU[i];
        w.dUA[i] = w.dU[i] + w.DDt[i]*w.U[i];
    }

    // u1 into corr, then the correction from it
    BAM::implicitVelocity
    (
        nCells, w.cell, w.mass, w.DDt, w.dUA, w.u0, phi, w.corr
    );
    forAll(w.corr, i)
    {
        w.corr[i] -= (w.u0[i] + w.dUA[i])/(1 + w.DDt[i]);
    }

    // The particles' drag impulse changed: the gas gets the opposite
    if (cloud.solution().coupled())
    {
        vectorField& UTrans = cloud.UTrans().field();
        forAll(w.corr, i)
        {
            UTrans[w.cell[i]] -= w.mass[i]*w.corr[i];
        }
    }
}


template<class CloudType>
const Foam::UList<Foam::vector>&
Foam::PackingModels::BlendedAcceleration<CloudType>::afterBlend()
{
    parcelArrays& w = work_;
    w.u1.setSize(w.U.size());
    forAll(w.u1, i)
    {
        w.u1[i] = w.U[i] + w.corr[i];
    }
    return w.u1;
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::dampPacked()
{
    parcelArrays& w = work_;

    // Relative to the cell's mean velocity after the blend
    BAM::packedDamping
    (
        this->owner().mesh().nCells(), w.cell, w.mass, w.DDt, afterBlend(),
        phi_.primitiveField(), w.corr
    );
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::exchangeTypes
(
    const scalar dt
)
{
    const label nCells = this->owner().mesh().nCells();
    const scalarField& theta = theta_.primitiveField();
    parcelArrays& w = work_;

    // The velocities after the blend (and packed damping)
    const UList<vector>& u = afterBlend();

    scalarList x(nCells, Zero);
    if (exchange_ == exchange::constant)
    {
        forAll(x, c)
        {
            x[c] = theta[c] >= exchangeThetaMin_ ? dt/exchangeTau_ : 0;
        }
    }
    else
    {
        // v1912's equilibrium collision time scale (O'Rourke & Snider,
        // Chem. Eng. Sci. 65 (2010) 6014), with the cell's theta, Sauter
        // radius and velocity spread about its mean:
        //     1/tau = a theta sigma/r32 alphaPacked/(alphaPacked - theta),
        //     a = 16/sqrt(3 pi) (1 - e^2)/4;
        // over-packed cells lock their types together (x large)
        const scalar a =
            16.0/sqrt(3.0*constant::mathematical::pi)*0.25*(1 - sqr(exchangeE_));
        const scalar ap = blending_->alphaPacked();
        const scalarList sigma(BAM::cellAgitation(nCells, w.cell, w.mass, u));
        scalarList s2(nCells, Zero), s3(nCells, Zero);
        forAll(w.cell, i)
        {
            s2[w.cell[i]] += w.nd2[i];
            s3[w.cell[i]] += w.nd3[i];
        }
        forAll(x, c)
        {
            if (s2[c] > 0)
            {
                const scalar r32 = 0.5*s3[c]/s2[c];
                x[c] =
                    dt*a*theta[c]*sigma[c]/r32
                   *ap/max(ap - theta[c], SMALL);
            }
        }
    }

    BAM::typeExchange(nCells, w.cell, w.type, w.mass, u, x, w.corr);
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::limitFaces
(
    const scalar dt
)
{
    typedef typename CloudType::parcelType parcelType;

    CloudType& cloud = this->owner();
    const fvMesh& mesh = cloud.mesh();
    const label nCells = mesh.nCells();
    parcelArrays& w = work_;

    // The blend's part of the correction moves a cell as a whole
    const List<vector> Ubulk(BAM::cellMean(nCells, w.cell, w.mass, w.corr));

    // inner keeps the whole correction: what the limit takes from the
    // parcels it holds back goes to their cell's parcels (below)
    forAll(w.corr, i)
    {
        w.corr[i] += w.inner[i];
        w.inner[i] = w.corr[i];
    }
    const label nHeld = limitFaceCrossing
    (
        mesh, w.cell, w.x, w.vol, theta_.primitiveField(),
        innerModel().correctionFlux(), Ubulk, dt, w.corr
    );

    // The held parcels stop at the face as against a packed wall: their
    // outward velocity goes to the parcels of their cell, mass weighted,
    // as a velocity increment after the move (dUHeld), so that the limit
    // keeps each cell's particle momentum, and the gas coupling corrected
    // by blend() stays right.  Taking it from the velocities instead (the
    // limit's first form) took momentum out of the particles without a
    // counterpart; keeping it in the held parcels' own velocities
    // (displacement-only) let them cross the next step and failed A3
    // (0.215 against 0.077)
    forAll(w.corr, i)
    {
        w.inner[i] -= w.corr[i];
    }
    const List<vector> held(BAM::cellMean(nCells, w.cell, w.mass, w.inner));
    label i = 0;
    for (parcelType& p : cloud)
    {
        p.dUHeld() = held[w.cell[i]];
        w.inner[i] = Zero;
        ++i;
    }
    Info<< "    Blended acceleration: face crossing limit held back "
        << returnReduce(nHeld, sumOp<label>()) << " parcels" << endl;
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::scatter()
{
    typedef typename CloudType::parcelType parcelType;

    const parcelArrays& w = work_;
    label i = 0;
    for (parcelType& p : this->owner())
    {
        p.UCorrect() = w.inner[i] + w.corr[i];
        ++i;
    }
}


template<class CloudType>
void Foam::PackingModels::BlendedAcceleration<CloudType>::cacheFields
(
    const bool store
)
{
    typedef typename CloudType::parcelType parcelType;

    inner_->cacheFields(store);

    if (!store)
    {
        // After the correction move: each parcel's share of the outward
        // momentum the face crossing limit took from its cell's held parcels
        if (faceLimit_)
        {
            for (parcelType& p : this->owner())
            {
                p.U() += p.dUHeld();
                p.dUHeld() = Zero;
            }
        }
        return;
    }

    const scalar dt = this->owner().db().time().deltaTValue();

    gather(dt);
    packing(dt);
    weight();
    blend();
    if (packedDamping_)
    {
        dampPacked();
    }
    if (exchange_ != exchange::none)
    {
        exchangeTypes(dt);
    }
    if (faceLimit_)
    {
        limitFaces(dt);
    }
    scatter();

    if (debug)
    {
        checkMomentum(work_.cell, work_.mass, work_.dU, work_.corr);
    }
    report(work_.cell, work_.mass);
}


template<class CloudType>
Foam::vector
Foam::PackingModels::BlendedAcceleration<CloudType>::velocityCorrection
(
    typename CloudType::parcelType& p,
    const scalar deltaT
) const
{
    return p.UCorrect();
}


// ************************************************************************* //
