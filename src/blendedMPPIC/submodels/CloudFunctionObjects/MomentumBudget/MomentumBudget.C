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

#include "MomentumBudget.H"
#include "patchImpulses.H"
#include "volFields.H"
#include "readInRange.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::label Foam::MomentumBudget<CloudType>::readPatch
(
    const dictionary& dict,
    const word& key,
    const polyMesh& mesh
)
{
    const polyBoundaryMesh& bm = mesh.boundaryMesh();
    wordList names(bm.nNonProcessor());
    forAll(names, i)
    {
        names[i] = bm[i].name();
    }
    if (!dict.found(key))
    {
        FatalIOErrorInFunction(dict)
            << "missing keyword '" << key << "' in " << dict.name()
            << "; allowed a patch: " << names << exit(FatalIOError);
    }
    const word name(dict.get<word>(key));
    const label patchi = bm.findPatchID(name);
    if (patchi < 0 || patchi >= names.size())
    {
        FatalIOErrorInFunction(dict)
            << key << " " << name << " in " << dict.name()
            << " is not a patch; allowed " << names << exit(FatalIOError);
    }
    return patchi;
}


template<class CloudType>
Foam::vector Foam::MomentumBudget<CloudType>::up() const
{
    const vector g(this->owner().g().value());
    return mag(g) > VSMALL ? -g/mag(g) : vector(0, 0, 1);
}


template<class CloudType>
Foam::vector Foam::MomentumBudget<CloudType>::momentum() const
{
    vector P(Zero);
    for (const auto& p : this->owner())
    {
        P += p.nParticle()*p.mass()*p.U();
    }
    return returnReduce(P, sumOp<vector>());
}


template<class CloudType>
Foam::scalar Foam::MomentumBudget<CloudType>::pressureDrop() const
{
    const CloudType& cloud = this->owner();
    const fvMesh& mesh = cloud.mesh();
    const volScalarField* pPtr = mesh.findObject<volScalarField>(pName_);
    if (!pPtr)
    {
        return 0;
    }
    const volScalarField& p = *pPtr;
    const volScalarField& rhoc = cloud.rho();
    const bool kinematic = (p.dimensions() != dimPressure);
    const vector u(up());

    // Area means of p, rho_c and the height on a patch
    auto means = [&](const label patchi)
    {
        const scalarField& magSf = mesh.magSf().boundaryField()[patchi];
        const scalar A = gSum(magSf);
        FixedList<scalar, 4> m;
        m[0] = gSum(magSf*p.boundaryField()[patchi])/A;
        m[1] = gSum(magSf*rhoc.boundaryField()[patchi])/A;
        m[2] = gSum(magSf*(mesh.Cf().boundaryField()[patchi] & u))/A;
        m[3] = A;
        return m;
    };
    const FixedList<scalar, 4> lo(means(lower_)), hi(means(upper_));

    const scalar rho = lo[1];
    const scalar dp = (kinematic ? rho : 1)*(lo[0] - hi[0]);
    const scalar head = rho*mag(cloud.g().value())*(hi[2] - lo[2]);
    return (dp - head)*lo[3];
}


template<class CloudType>
void Foam::MomentumBudget<CloudType>::openFile()
{
    if (!Pstream::master() || table_.valid())
    {
        return;
    }
    const fileName dir(this->writeTimeDir());
    mkDir(dir);
    table_.reset(new OFstream(dir/"budget.dat"));
    OFstream& t = table_();
    const polyBoundaryMesh& bm = this->owner().mesh().boundaryMesh();
    t   << "# Momentum budget of cloud " << this->owner().name()
        << " along -g: means over " << interval_ << " steps of the upward"
        << " forces on the particles over their buoyant weight W [N]" << nl
        << "# dp: pressure drop " << bm[lower_].name() << " - "
        << bm[upper_].name() << ", gas head off, times the area; gas:"
        << " coupled forces; accel: dP/dt; contact: the rest; <patch>,"
        << " <patch>.corr: rebound impulses of the track and of the"
        << " correction move" << nl
        << "# Time  W  dp  gas  accel  contact";
    forAll(track_, i)
    {
        t   << "  " << bm[i].name() << "  " << bm[i].name() << ".corr";
    }
    t   << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::MomentumBudget<CloudType>::MomentumBudget
(
    const dictionary& dict,
    CloudType& owner,
    const word& modelName
)
:
    CloudFunctionObject<CloudType>(dict, owner, modelName, typeName),
    interval_
    (
        label(readInRange(this->coeffDict(), "interval", 1, {1, 1e9, false, false}))
    ),
    lower_(readPatch(this->coeffDict(), "lowerPatch", owner.mesh())),
    upper_(readPatch(this->coeffDict(), "upperPatch", owner.mesh())),
    pName_(this->coeffDict().template getOrDefault<word>("p", "p")),
    P0_(Zero),
    steps_(0),
    sums_(Zero),
    track_(owner.mesh().boundaryMesh().nNonProcessor(), Zero),
    correction_(track_.size(), Zero)
{
    checkKeywords
    (
        this->coeffDict(),
        {"type", "interval", "lowerPatch", "upperPatch", "p"},
        "cloud function " + typeName
    );

    if (lower_ == upper_)
    {
        FatalIOErrorInFunction(this->coeffDict())
            << "lowerPatch and upperPatch are both "
            << owner.mesh().boundaryMesh()[lower_].name() << " in "
            << this->coeffDict().name() << "; allowed two different patches"
            << exit(FatalIOError);
    }

    // The parcels add their patch impulses to it when they can
    const fvMesh& mesh = owner.mesh();
    if (!mesh.foundObject<patchImpulses>(patchImpulses::registryName(owner.name())))
    {
        (new patchImpulses(mesh, owner.name()))->store();
    }
}


template<class CloudType>
Foam::MomentumBudget<CloudType>::MomentumBudget
(
    const MomentumBudget<CloudType>& mb
)
:
    CloudFunctionObject<CloudType>(mb),
    interval_(mb.interval_),
    lower_(mb.lower_),
    upper_(mb.upper_),
    pName_(mb.pName_),
    P0_(Zero),
    steps_(0),
    sums_(Zero),
    track_(mb.track_.size(), Zero),
    correction_(mb.track_.size(), Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::MomentumBudget<CloudType>::preEvolve()
{
    P0_ = momentum();
    this->owner().mesh().template lookupObjectRef<patchImpulses>
    (
        patchImpulses::registryName(this->owner().name())
    ).reset();
}


template<class CloudType>
void Foam::MomentumBudget<CloudType>::postEvolve()
{
    const CloudType& cloud = this->owner();
    const scalar dt = cloud.db().time().deltaTValue();
    const vector u(up());
    const scalar g = mag(cloud.g().value());

    scalar W = 0;
    const scalarField& rhoc = cloud.rho().primitiveField();
    for (const auto& p : cloud)
    {
        W += p.nParticle()*p.mass()*g*(1 - rhoc[p.cell()]/p.rho());
    }
    reduce(W, sumOp<scalar>());

    sums_[0] += W;
    sums_[1] += pressureDrop();
    sums_[2] += -(gSum(cloud.UTrans().field()) & u)/dt;
    sums_[3] += ((momentum() - P0_) & u)/dt;

    patchImpulses& J =
        cloud.mesh().template lookupObjectRef<patchImpulses>
        (
            patchImpulses::registryName(cloud.name())
        );
    // The patch's force on the particles is minus their impulse on it
    track_ -= (J.track() & u)/dt;
    correction_ -= (J.correction() & u)/dt;
    J.reset();

    steps_ += 1;
    if (steps_ < interval_)
    {
        return;
    }

    openFile();
    if (Pstream::master())
    {
        const scalar Wm = sums_[0]/steps_;
        const scalar n = steps_*max(Wm, VSMALL);
        const scalar patches = sum(track_) + sum(correction_);
        const scalar contact = (sums_[3] - sums_[2] - patches)/n + 1;
        OFstream& t = table_();
        t   << cloud.time().timeName() << tab << Wm
            << tab << sums_[1]/n << tab << sums_[2]/n << tab << sums_[3]/n
            << tab << contact;
        forAll(track_, i)
        {
            t   << tab << track_[i]/n << tab << correction_[i]/n;
        }
        t   << endl;
    }
    steps_ = 0;
    sums_ = Zero;
    track_ = Zero;
    correction_ = Zero;
}


// ************************************************************************* //
