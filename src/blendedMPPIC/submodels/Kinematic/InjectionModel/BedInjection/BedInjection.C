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

#include "BedInjection.H"
#include "mathematicalConstants.H"
#include "boundBox.H"
#include "Random.H"
#include "IOmanip.H"
#include "readInRange.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::dictionary Foam::BedInjection<CloudType>::withDefaults
(
    const dictionary& dict
)
{
    // The base class reads these; for a bed at t = 0 with each type's own
    // nParticle (setNumberOfParticles) they mean nothing ('mass' keeps the
    // base class from announcing a fixed nParticle)
    dictionary d(dict);
    d.add("SOI", scalar(0), false);
    d.add("massTotal", scalar(0), false);
    d.add("parcelBasisType", word("mass"), false);
    return d;
}


template<class CloudType>
void Foam::BedInjection<CloudType>::readTypes()
{
    const dictionary& typesDict = readSubDict
    (
        this->coeffDict(), "types",
        "(one sub-dictionary per particle type with typeId, d, rho,"
        " fraction, nParticle)"
    );

    DynamicList<particleType> types;
    scalar sumFraction = 0;
    for (const entry& e : typesDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(typesDict)
                << "entry '" << e.keyword() << "' in " << typesDict.name()
                << " is not a particle-type dictionary" << exit(FatalIOError);
        }
        const dictionary& t = e.dict();
        checkKeywords
        (
            t, {"typeId", "d", "rho", "fraction", "nParticle"},
            "a particle type of " + typeName
        );

        particleType pt;
        pt.name = e.keyword();
        if (!t.found("typeId"))
        {
            FatalIOErrorInFunction(t)
                << "missing keyword 'typeId' (a label >= 0) in " << t.name()
                << exit(FatalIOError);
        }
        pt.typeId = t.get<label>("typeId");
        if (pt.typeId < 0)
        {
            FatalIOErrorInFunction(t)
                << "typeId = " << pt.typeId << " in " << t.name()
                << " must be >= 0" << exit(FatalIOError);
        }
        for (const particleType& other : types)
        {
            if (other.typeId == pt.typeId)
            {
                FatalIOErrorInFunction(t)
                    << "typeId " << pt.typeId << " of " << pt.name
                    << " is also the typeId of " << other.name
                    << "; each type needs its own" << exit(FatalIOError);
            }
        }
        pt.d = readInRange(t, "d", {0, 1, true, false});
        pt.rho = readInRange(t, "rho", {0, 1e5, true, false});
        pt.fraction = readInRange(t, "fraction", {0, 1, true, false});
        // v1912 InjectionModel::inject silently drops parcels of fewer
        // than minParticlesPerParcel particles (default 1), and their mass
        const scalar nMin = this->minParticlesPerParcel_;
        pt.nParticle =
            readInRange
            (
                t, "nParticle", {nMin, 1e12, false, false},
                "(OpenFOAM drops parcels of fewer than minParticlesPerParcel"
                " particles)"
            );
        sumFraction += pt.fraction;
        types.append(pt);
    }

    if (types.empty())
    {
        FatalIOErrorInFunction(typesDict)
            << "no particle type in " << typesDict.name()
            << exit(FatalIOError);
    }
    if (mag(sumFraction - 1) > 1e-6)
    {
        FatalIOErrorInFunction(typesDict)
            << setprecision(6) << "the fractions in " << typesDict.name()
            << " add up to " << sumFraction << ": they must add up to 1"
            << exit(FatalIOError);
    }

    types_.transfer(types);
}


template<class CloudType>
Foam::List<Foam::point> Foam::BedInjection<CloudType>::place
(
    const point& lo,
    const point& hi,
    const label n,
    const bool stratified,
    const scalar jitter,
    Random& rnd
)
{
    List<point> p(n);
    const vector span = hi - lo;
    if (!stratified)
    {
        for (point& x : p)
        {
            x = lo + cmptMultiply(rnd.sample01<vector>(), span);
        }
        return p;
    }

    // A random point in each of n sites drawn without replacement from a
    // lattice of m >= n near-cubic sites, in random order.  Cell volume
    // fractions then scatter far less than with Poisson placement, which
    // put cells of a bed at 0.59 at 0.68, above close pack (0.65), where
    // the contact stress is near-singular.
    if (n == 0)
    {
        return p;
    }
    const scalar s = cbrt(span.x()*span.y()*span.z()/n);
    Vector<label> m
    (
        max(1, label(std::round(span.x()/s))),
        max(1, label(std::round(span.y()/s))),
        max(1, label(std::round(span.z()/s)))
    );
    while (m.x()*m.y()*m.z() < n)
    {
        // refine the direction with the coarsest sites
        direction d = 0;
        for (direction i = 1; i < 3; ++i)
        {
            if (span[i]/m[i] > span[d]/m[d])
            {
                d = i;
            }
        }
        ++m[d];
    }
    const label nSites = m.x()*m.y()*m.z();
    labelList site(identity(nSites));
    for (label i = 0; i < n; ++i)
    {
        Swap(site[i], site[i + rnd.position<label>(0, nSites - 1 - i)]);
    }
    const vector h(span.x()/m.x(), span.y()/m.y(), span.z()/m.z());
    forAll(p, i)
    {
        const label j = site[i];
        const vector ijk(j % m.x(), (j/m.x()) % m.y(), j/(m.x()*m.y()));
        p[i] =
            lo
          + cmptMultiply
            (
                ijk + 0.5*(1 - jitter)*vector::one
              + jitter*rnd.sample01<vector>(),
                h
            );
    }
    return p;
}


template<class CloudType>
Foam::labelList Foam::BedInjection<CloudType>::dealTypes
(
    const UList<point>& positions,
    const labelList& n,
    const labelList& order,
    const boundBox& box,
    Random& rnd
)
{
    // Along z the types follow in proportion (largest deficit next),
    // shuffled within bands about one lattice site thick, so every layer
    // of the bed starts at the requested composition to a parcel or so
    const label N = positions.size();
    labelList byZ(N);
    {
        scalarList z(N);
        forAll(z, i)
        {
            z[i] = positions[i].z();
        }
        sortedOrder(z, byZ);
    }
    labelList seq(N), given(n.size(), 0);
    forAll(seq, i)
    {
        label best = order[0];
        scalar most = -GREAT;
        for (const label k : order)
        {
            const scalar deficit = scalar(n[k])*(i + 1)/N - given[k];
            if (deficit > most + SMALL)
            {
                most = deficit;
                best = k;
            }
        }
        seq[i] = best;
        ++given[best];
    }
    const label band =
        max(1, label(std::round(N*cbrt(box.volume()/N)/box.span().z())));
    for (label i0 = 0; i0 < N; i0 += band)
    {
        const label i1 = min(N, i0 + band);
        for (label i = i0; i < i1 - 1; ++i)
        {
            Swap(seq[i], seq[i + rnd.position<label>(0, i1 - 1 - i)]);
        }
    }
    labelList typeOf(N);
    forAll(byZ, i)
    {
        typeOf[byZ[i]] = seq[i];
    }
    return typeOf;
}


template<class CloudType>
void Foam::BedInjection<CloudType>::generate()
{
    const dictionary& coeffs = this->coeffDict();

    if (!coeffs.found("box"))
    {
        FatalIOErrorInFunction(coeffs)
            << "missing keyword 'box' (min and max corners, e.g."
            << " (0 0 0) (0.1 0.01 0.2)) in " << coeffs.name()
            << exit(FatalIOError);
    }
    const boundBox box(coeffs.lookup("box"));
    const boundBox& mesh = this->owner().mesh().bounds();
    const vector span = box.span();
    const scalar tol = 1e-9*mag(mesh.span());
    if (cmptMin(span) <= 0)
    {
        FatalIOErrorInFunction(coeffs)
            << "box " << box << " in " << coeffs.name()
            << " is empty: min must be below max in x, y and z"
            << exit(FatalIOError);
    }
    if
    (
        cmptMin(box.min() - mesh.min()) < -tol
     || cmptMax(box.max() - mesh.max()) > tol
    )
    {
        FatalIOErrorInFunction(coeffs)
            << "box " << box << " in " << coeffs.name()
            << " is not inside the mesh " << mesh << exit(FatalIOError);
    }

    const scalar alpha =
        readInRange
        (
            coeffs, "alpha", {0, 0.9, true, false},
            "(particle volume fraction of the bed)"
        );

    const word arrangement(coeffs.lookupOrDefault<word>("arrangement", "mixed"));
    labelList order(identity(types_.size()));
    if (arrangement == "layered")
    {
        if (!coeffs.found("layers"))
        {
            FatalIOErrorInFunction(coeffs)
                << "missing keyword 'layers' (the type names from bottom to"
                << " top) for arrangement layered in " << coeffs.name()
                << exit(FatalIOError);
        }
        const wordList layers(coeffs.get<wordList>("layers"));
        wordList names(types_.size());
        forAll(types_, k)
        {
            names[k] = types_[k].name;
        }
        bool ok = layers.size() == names.size();
        for (label i = 0; ok && i < layers.size(); ++i)
        {
            order[i] = names.find(layers[i]);
            ok = order[i] >= 0 && layers.find(layers[i]) == i;
        }
        if (!ok)
        {
            FatalIOErrorInFunction(coeffs)
                << "layers " << layers << " in " << coeffs.name()
                << " must name each type of " << names
                << " exactly once, from bottom to top" << exit(FatalIOError);
        }
    }
    else if (arrangement != "mixed")
    {
        FatalIOErrorInFunction(coeffs)
            << "arrangement " << arrangement << " in " << coeffs.name()
            << " is unknown: allowed mixed, layered" << exit(FatalIOError);
    }

    const word placement
    (
        coeffs.lookupOrDefault<word>("placement", "stratified")
    );
    if (placement != "stratified" && placement != "random")
    {
        FatalIOErrorInFunction(coeffs)
            << "placement " << placement << " in " << coeffs.name()
            << " is unknown: allowed stratified, random" << exit(FatalIOError);
    }
    // 0 puts each parcel at its site's centre: a DEM bed then starts with
    // no overlaps where the sites are wider than the particles
    const scalar jitter = readInRange(coeffs, "jitter", 1, {0, 1, false, false});

    const label seed = coeffs.lookupOrDefault<label>("seed", 1);
    Random rnd(seed);

    // Parcels per type; a mixed bed is one region for all types, a layered
    // bed a slab of the box per type in proportion to its share
    labelList n(types_.size());
    scalar V = 0;
    for (const label k : order)
    {
        const particleType& t = types_[k];
        const scalar Vparcel =
            t.nParticle*constant::mathematical::pi/6*pow3(t.d);
        n[k] = std::round(t.fraction*alpha*box.volume()/Vparcel);
        V += n[k]*Vparcel;
        Info<< "    " << t.name << ": typeId " << t.typeId << ", "
            << n[k] << " parcels of " << t.nParticle << " particles, d = "
            << t.d << " m, rho = " << t.rho << " kg/m3" << endl;
    }

    DynamicList<point> positions;
    DynamicList<label> typeOf;
    const bool stratified = (placement == "stratified");
    if (arrangement == "mixed")
    {
        positions.append(place(box.min(), box.max(), sum(n), stratified, jitter, rnd));
        if (stratified)
        {
            typeOf.append(dealTypes(positions, n, order, box, rnd));
        }
        else
        {
            for (const label k : order)
            {
                typeOf.append(labelList(n[k], k));
            }
        }
    }
    else
    {
        scalar z0 = box.min().z();
        for (const label k : order)
        {
            point lo = box.min(), hi = box.max();
            lo.z() = z0;
            hi.z() = z0 + types_[k].fraction*span.z();
            z0 = hi.z();
            positions.append(place(lo, hi, n[k], stratified, jitter, rnd));
            typeOf.append(labelList(n[k], k));
        }
    }

    positions_.transfer(positions);
    typeOf_.transfer(typeOf);
    this->volumeTotal_ = V;

    Info<< "    " << arrangement << ", " << placement << " bed of "
        << positions_.size()
        << " parcels in " << box << ", particle volume fraction "
        << V/box.volume() << " (target " << alpha << ")" << endl;
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CloudType>
Foam::scalar Foam::BedInjection<CloudType>::setNumberOfParticles
(
    const label,
    const scalar,
    const scalar,
    const scalar
)
{
    // v1912's InjectionModel::inject moves a new parcel over the rest of
    // the step and the cloud then tracks it over the whole step again: the
    // bed would move twice in its first step (the gas source 2x, age 2 dt).
    // A bed starts at rest at t = 0, so mark its parcels as having done
    // this step; this is the last call between checkParcelProperties,
    // which sets stepFraction, and that move.
    if (parcel_)
    {
        parcel_->stepFraction() = 1;
        parcel_ = nullptr;
    }
    return types_[current_].nParticle;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::BedInjection<CloudType>::BedInjection
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    InjectionModel<CloudType>(withDefaults(dict), owner, modelName, typeName),
    types_(),
    U0_(this->coeffDict().template lookupOrDefault<vector>("U0", Zero)),
    positions_(),
    typeOf_(),
    current_(0),
    parcel_(nullptr)
{
    // v1912's InjectionModel's keywords and ours
    checkKeywords
    (
        this->coeffDict(),
        {
            "type", "SOI", "massTotal", "parcelBasisType", "nParticle",
            "minParticlesPerParcel", "injectorID", "box", "alpha",
            "arrangement", "layers", "placement", "jitter", "seed", "types",
            "U0"
        },
        "injection model " + typeName
    );
    readTypes();
    generate();
    updateMesh();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::BedInjection<CloudType>::updateMesh()
{
    cells_.setSize(positions_.size());
    tetFaces_.setSize(positions_.size());
    tetPts_.setSize(positions_.size());

    // Every processor holds all positions; the one that owns the cell
    // injects (cell -1 elsewhere)
    forAll(positions_, i)
    {
        this->findCellAtPosition
        (
            cells_[i],
            tetFaces_[i],
            tetPts_[i],
            positions_[i],
            true
        );
    }
}


template<class CloudType>
Foam::scalar Foam::BedInjection<CloudType>::timeEnd() const
{
    // Instantaneous, with a finite interval as ManualInjection
    return ROOTVSMALL;
}


template<class CloudType>
Foam::label Foam::BedInjection<CloudType>::parcelsToInject
(
    const scalar time0,
    const scalar time1
)
{
    return (0 >= time0 && 0 < time1) ? positions_.size() : 0;
}


template<class CloudType>
Foam::scalar Foam::BedInjection<CloudType>::volumeToInject
(
    const scalar time0,
    const scalar time1
)
{
    return (0 >= time0 && 0 < time1) ? this->volumeTotal_ : 0;
}


template<class CloudType>
void Foam::BedInjection<CloudType>::setPositionAndCell
(
    const label parcelI,
    const label,
    const scalar,
    vector& position,
    label& cellOwner,
    label& tetFacei,
    label& tetPti
)
{
    position = positions_[parcelI];
    cellOwner = cells_[parcelI];
    tetFacei = tetFaces_[parcelI];
    tetPti = tetPts_[parcelI];
}


template<class CloudType>
void Foam::BedInjection<CloudType>::setProperties
(
    const label parcelI,
    const label,
    const scalar,
    typename CloudType::parcelType& parcel
)
{
    current_ = typeOf_[parcelI];
    const particleType& t = types_[current_];

    parcel_ = &parcel;
    parcel.U() = U0_;
    parcel.d() = t.d;
    parcel.rho() = t.rho;

    // InjectionModel::inject gives every parcel injectorID_ as its typeId
    // after this call: make it this parcel's type
    this->injectorID_ = t.typeId;
}


// ************************************************************************* //
