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

#include "Segregation.H"
#include "zeroGradientFvPatchFields.H"
#include "IOmanip.H"
#include "readInRange.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::Segregation<CloudType>::readJetsam(const dictionary& dict)
{
    if (!dict.found("jetsam"))
    {
        FatalIOErrorInFunction(dict)
            << "missing keyword 'jetsam' (the typeId of the sinking type,"
            << " >= 0) in " << dict.name() << exit(FatalIOError);
    }
    const label j = dict.get<label>("jetsam");
    if (j < 0)
    {
        FatalIOErrorInFunction(dict)
            << "jetsam = " << j << " in " << dict.name()
            << " is out of range: allowed >= 0 (a typeId)"
            << exit(FatalIOError);
    }
    return j;
}


template<class CloudType>
Foam::label Foam::Segregation<CloudType>::nTypes() const
{
    // Types that were there at the start stay when all their parcels are
    // gone
    label n = max(count0_.size(), alpha_.size());
    for (const auto& p : this->owner())
    {
        n = max(n, p.typeId() + 1);
    }
    return returnReduce(n, maxOp<label>());
}


template<class CloudType>
void Foam::Segregation<CloudType>::makeFields(const label n)
{
    const fvMesh& mesh = this->owner().mesh();

    // alpha.<cloud>.<typeId>, written by write()
    auto newField = [&](const word& prefix, const label k)
    {
        return new volScalarField
        (
            IOobject
            (
                prefix + "." + this->owner().name() + "." + Foam::name(k),
                mesh.time().timeName(),
                mesh,
                IOobject::NO_READ,
                IOobject::NO_WRITE
            ),
            mesh,
            dimensionedScalar(dimless, Zero),
            zeroGradientFvPatchScalarField::typeName
        );
    };

    const label n0 = alpha_.size();
    alpha_.setSize(n);
    if (window_ > 0)
    {
        alphaMean_.setSize(n);
    }
    for (label k = n0; k < n; ++k)
    {
        alpha_.set(k, newField("alpha", k));
        if (window_ > 0)
        {
            alphaMean_.set(k, newField("alphaMean", k));
        }
    }
}


template<class CloudType>
void Foam::Segregation<CloudType>::updateFields()
{
    const CloudType& cloud = this->owner();

    makeFields(nTypes());

    for (volScalarField& a : alpha_)
    {
        a.primitiveFieldRef() = Zero;
    }
    for (const auto& p : cloud)
    {
        if (p.typeId() >= 0)
        {
            alpha_[p.typeId()].primitiveFieldRef()[p.cell()] +=
                p.nParticle()*p.volume();
        }
    }

    const scalarField& V = cloud.mesh().V();
    const bool first = (step_ == 1);
    const scalar f = window_ > 0 ? cloud.time().deltaTValue()/window_ : 0;
    forAll(alpha_, k)
    {
        alpha_[k].primitiveFieldRef() /= V;
        alpha_[k].correctBoundaryConditions();
        if (window_ > 0)
        {
            volScalarField& m = alphaMean_[k];
            if (first)
            {
                m.primitiveFieldRef() = alpha_[k].primitiveField();
            }
            else
            {
                m.primitiveFieldRef() +=
                    min(f, 1)*(alpha_[k].primitiveField() - m.primitiveField());
            }
            m.correctBoundaryConditions();
        }
    }
}


template<class CloudType>
void Foam::Segregation<CloudType>::openFiles(const label n)
{
    if (!Pstream::master() || table_.valid())
    {
        return;
    }
    const fileName dir(this->writeTimeDir());
    mkDir(dir);

    table_.reset(new OFstream(dir/"segregation.dat"));
    OFstream& t = table_();
    t   << "# Segregation of cloud " << this->owner().name()
        << ": jetsam typeId " << jetsam_ << ", M = x_J(h > "
        << upperFraction_ << " H)/x_J, H: height below which "
        << bedFraction_ << " of the particle mass lies" << nl
        << "# Time  H  M  x_J";
    for (label k = 0; k < n; ++k)
    {
        t   << "  n_" << k << "  mass_" << k << "  hMean_" << k;
    }
    t   << endl;

    layers_.reset(new OFstream(dir/"layers.dat"));
    OFstream& l = layers_();
    l   << "# Jetsam (typeId " << jetsam_ << ") mass fraction in "
        << nLayers_ << " equal layers from the bottom to ";
    if (layerHeight_ > 0)
    {
        l   << "the fixed height " << layerHeight_ << " m (layerHeight)";
    }
    else
    {
        l   << "the bed height H";
    }
    l   << nl << "# Time  H  x_J(layer 1, bottom) ... x_J(layer "
        << nLayers_ << ", top)" << endl;
}


template<class CloudType>
void Foam::Segregation<CloudType>::writeTables()
{
    const CloudType& cloud = this->owner();
    const vector& up = up_;
    const scalar h0 = h0_, hTop = hTop_;

    const label n = nTypes();

    // Per type: count, mass, mass*height; mass histogram for H
    const label nBins = 2000;
    scalarField sums(3*n, Zero);
    scalarField hist(nBins, Zero);
    for (const auto& p : cloud)
    {
        const label k = p.typeId();
        if (k < 0) continue;
        const scalar m = p.nParticle()*p.mass();
        const scalar h = (p.position() & up) - h0;
        sums[3*k] += 1;
        sums[3*k + 1] += m;
        sums[3*k + 2] += m*h;
        hist[min(max(label(h/hTop*nBins), 0), nBins - 1)] += m;
    }
    reduce(sums, sumOp<scalarField>());
    reduce(hist, sumOp<scalarField>());

    const scalar mTotal = sum(hist);
    scalar H = hTop, cum = 0;
    for (label b = 0; b < nBins; ++b)
    {
        cum += hist[b];
        if (cum >= bedFraction_*mTotal)
        {
            H = (b + 1)*hTop/nBins;
            break;
        }
    }

    // Layers and upper part: jetsam mass, total mass
    const scalar HL = layerHeight_ > 0 ? layerHeight_ : H;
    scalarField lay(2*nLayers_ + 4, Zero);
    for (const auto& p : cloud)
    {
        if (p.typeId() < 0) continue;
        const scalar m = p.nParticle()*p.mass();
        const scalar mJ = p.typeId() == jetsam_ ? m : 0;
        const scalar h = (p.position() & up) - h0;
        if (h < HL)
        {
            const label i = min(label(h/HL*nLayers_), nLayers_ - 1);
            lay[2*i] += mJ;
            lay[2*i + 1] += m;
        }
        if (h >= upperFraction_*H)
        {
            lay[2*nLayers_] += mJ;
            lay[2*nLayers_ + 1] += m;
        }
        lay[2*nLayers_ + 2] += mJ;
        lay[2*nLayers_ + 3] += m;
    }
    reduce(lay, sumOp<scalarField>());

    const scalar nan = std::numeric_limits<scalar>::quiet_NaN();
    auto ratio = [nan](const scalar a, const scalar b)
    {
        return b > 0 ? a/b : nan;
    };
    const scalar xJ = ratio(lay[2*nLayers_ + 2], lay[2*nLayers_ + 3]);
    const scalar xUp = ratio(lay[2*nLayers_], lay[2*nLayers_ + 1]);
    const scalar M = xJ > 0 ? xUp/xJ : nan;

    // Conservation against the first evaluation
    if (count0_.empty())
    {
        count0_.setSize(n);
        mass0_.setSize(n);
        for (label k = 0; k < n; ++k)
        {
            count0_[k] = sums[3*k];
            mass0_[k] = sums[3*k + 1];
        }
        massWarned_ = mass0_;
    }
    else
    {
        for (label k = 0; k < count0_.size(); ++k)
        {
            // Warn at each new drift, not at every row
            const bool drift =
                sums[3*k] != count0_[k]
             || mag(sums[3*k + 1] - mass0_[k]) > 1e-10*mass0_[k];
            const bool changed = sums[3*k + 1] != massWarned_[k];
            if (drift && changed)
            {
                massWarned_[k] = sums[3*k + 1];
                WarningInFunction
                    << setprecision(12) << "cloud " << cloud.name()
                    << ", typeId " << k << ": " << count0_[k] << " parcels, "
                    << mass0_[k] << " kg at the start, now " << sums[3*k]
                    << " parcels, " << sums[3*k + 1] << " kg" << endl;
            }
        }
    }

    openFiles(n);
    if (Pstream::master())
    {
        const word t(cloud.time().timeName());
        OFstream& os = table_();
        os  << t << tab << H << tab << M << tab << xJ;
        for (label k = 0; k < n; ++k)
        {
            os  << tab << sums[3*k] << tab << sums[3*k + 1]
                << tab << ratio(sums[3*k + 2], sums[3*k + 1]);
        }
        os  << endl;

        OFstream& ol = layers_();
        ol  << t << tab << H;
        for (label i = 0; i < nLayers_; ++i)
        {
            ol  << tab << ratio(lay[2*i], lay[2*i + 1]);
        }
        ol  << endl;
    }
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

template<class CloudType>
void Foam::Segregation<CloudType>::write()
{
    for (const volScalarField& a : alpha_)
    {
        a.write();
    }
    for (const volScalarField& a : alphaMean_)
    {
        a.write();
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::Segregation<CloudType>::Segregation
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    jetsam_(readJetsam(this->coeffDict())),
    interval_
    (
        label(readInRange(this->coeffDict(), "interval", 1, {1, 1e9, false, false}))
    ),
    nLayers_
    (
        label(readInRange(this->coeffDict(), "nLayers", 10, {1, 10000, false, false}))
    ),
    upperFraction_
    (
        readInRange(this->coeffDict(), "upperFraction", 0.5, {0, 1, true, true})
    ),
    bedFraction_
    (
        readInRange(this->coeffDict(), "bedFraction", 0.99, {0, 1, true, false})
    ),
    layerHeight_
    (
        readInRange(this->coeffDict(), "layerHeight", 0, {0, 1e9, false, false})
    ),
    window_
    (
        readInRange(this->coeffDict(), "window", 0, {0, 1e9, false, false})
    ),
    step_(0)
{
    checkKeywords
    (
        this->coeffDict(),
        {
            "type", "jetsam", "interval", "nLayers", "upperFraction",
            "bedFraction", "layerHeight", "window"
        },
        "cloud function " + typeName
    );

    // Heights against gravity from the lowest point of the (static) mesh
    const vector g(owner.g().value());
    up_ = mag(g) > VSMALL ? -g/mag(g) : vector(0, 0, 1);
    const scalarField h(owner.mesh().points() & up_);
    h0_ = gMin(h);
    hTop_ = gMax(h) - h0_;
}


template<class CloudType>
Foam::Segregation<CloudType>::Segregation(const Segregation<CloudType>& s)
:
    CloudFunctionObject<CloudType>(s),
    jetsam_(s.jetsam_),
    interval_(s.interval_),
    nLayers_(s.nLayers_),
    upperFraction_(s.upperFraction_),
    bedFraction_(s.bedFraction_),
    layerHeight_(s.layerHeight_),
    window_(s.window_),
    alpha_(),
    alphaMean_(),
    count0_(s.count0_),
    mass0_(s.mass0_),
    massWarned_(s.massWarned_),
    table_(),
    layers_(),
    step_(s.step_),
    up_(s.up_),
    h0_(s.h0_),
    hTop_(s.hTop_)
{
    // The fields are made again at the next evaluation (a copy must not
    // register a second field of the same name), the files at the next row
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::Segregation<CloudType>::postEvolve()
{
    ++step_;

    const bool writeNow = this->owner().time().writeTime();
    if (writeNow || window_ > 0)
    {
        updateFields();
    }
    if ((step_ - 1) % interval_ == 0)
    {
        writeTables();
    }

    CloudFunctionObject<CloudType>::postEvolve();
}


// ************************************************************************* //
