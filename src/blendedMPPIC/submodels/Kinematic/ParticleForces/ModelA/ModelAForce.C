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

#include "ModelAForce.H"
#include "fvcGrad.H"
#include "readInRange.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace Foam
{
namespace
{

bool isDragName(const word& name)
{
    return name.size() > 4 && name.ends_with("Drag");
}

// Laws of a particle alone: with no suspension in them, alpha_c times
// their force is not the drag proper in a bed
bool isSingleParticleLaw(const word& name)
{
    return name == "sphereDrag" || name == "nonSphereDrag";
}

// Whether the selected packing model, or the inner model it selects in
// turn (blendedAcceleration's packingModel), adds v1912's gravity term
// (applyGravity), model B's buoyancy of the suspension; the Coeffs of
// models not selected do not count
bool packingAppliesGravity(const dictionary& subModels)
{
    const dictionary* d = &subModels;
    while (d->found("packingModel"))
    {
        const dictionary* coeffs =
            d->findDict(d->get<word>("packingModel") + "Coeffs");
        if (!coeffs)
        {
            return false;
        }
        if (coeffs->lookupOrDefault<Switch>("applyGravity", false))
        {
            return true;
        }
        d = coeffs;
    }
    return false;
}

} // End anonymous namespace
} // End namespace Foam


template<class CloudType>
Foam::word Foam::ModelAForce<CloudType>::dragName(const dictionary& dict)
{
    wordList allowed;
    for
    (
        const word& name
      : ParticleForce<CloudType>::dictionaryConstructorTablePtr_->sortedToc()
    )
    {
        if (isDragName(name) && !isSingleParticleLaw(name))
        {
            allowed.append(name);
        }
    }

    wordList laws;
    for (const entry& e : dict)
    {
        if (!e.isDict())
        {
            continue;
        }
        if (isSingleParticleLaw(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << e.keyword() << " in " << dict.name() << " is the drag of a"
                << " particle alone: alpha_c times it is not the drag in a"
                << " suspension, which model A needs; allowed " << allowed
                << exit(FatalIOError);
        }
        if (!allowed.found(e.keyword()))
        {
            FatalIOErrorInFunction(dict)
                << e.keyword() << " in " << dict.name()
                << " is not a drag law; allowed " << allowed
                << exit(FatalIOError);
        }
        laws.append(e.keyword());
    }
    if (laws.size() != 1)
    {
        FatalIOErrorInFunction(dict)
            << typeName << " in " << dict.name() << " needs exactly one drag"
            << " law as a sub-dictionary (e.g. PlessisMasliyahDrag { alphac"
            << " alpha.air; }), not " << laws.size() << " " << laws
            << "; allowed " << allowed << exit(FatalIOError);
    }
    return laws.first();
}


template<class CloudType>
Foam::word Foam::ModelAForce<CloudType>::alphacName
(
    const dictionary& dict,
    const word& drag
)
{
    const word lawName
    (
        dict.subDict(drag).lookupOrDefault<word>("alphac", word::null)
    );
    const word name(dict.lookupOrDefault<word>("alphac", lawName));
    if (!lawName.empty() && name != lawName)
    {
        FatalIOErrorInFunction(dict)
            << "alphac " << name << " in " << dict.name() << " is not the"
            << " alphac " << lawName << " of its drag law " << drag
            << ": the drag proper would use two carrier volume fractions;"
            << " allowed the same field in both, or one of them"
            << exit(FatalIOError);
    }
    if (name.empty())
    {
        FatalIOErrorInFunction(dict)
            << "missing keyword 'alphac' (the carrier volume fraction field,"
            << " e.g. alpha.air) in " << dict.name() << " or in its drag law"
            << exit(FatalIOError);
    }
    return name;
}


template<class CloudType>
const Foam::volScalarField& Foam::ModelAForce<CloudType>::alphacField
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& drag
)
{
    const word name(alphacName(dict, drag));
    if (!mesh.foundObject<volScalarField>(name))
    {
        FatalIOErrorInFunction(dict)
            << "alphac " << name << " in " << dict.name()
            << ": no such field (the carrier volume fraction)"
            << exit(FatalIOError);
    }
    return mesh.lookupObject<volScalarField>(name);
}


template<class CloudType>
bool Foam::ModelAForce<CloudType>::checkForceList(const dictionary& dict)
{
    const dictionary& forces = dict.parent();
    for (const entry& e : forces)
    {
        if (isDragName(e.keyword()))
        {
            FatalIOErrorInFunction(forces)
                << e.keyword() << " beside " << typeName << " in "
                << forces.name() << " would count the drag twice: give the"
                << " drag law inside " << typeName << " only"
                << exit(FatalIOError);
        }
    }
    return forces.found("gravity");
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::ModelAForce<CloudType>::ModelAForce
(
    CloudType& owner,
    const fvMesh& mesh,
    const dictionary& dict
)
:
    ParticleForce<CloudType>(owner, mesh, dict, typeName, true),
    pName_(dict.lookupOrDefault<word>("p", "p")),
    dragName_(dragName(dict)),
    alphac_(alphacField(mesh, dict, dragName_)),
    drag_
    (
        ParticleForce<CloudType>::New
        (
            owner,
            mesh,
            dict.subDict(dragName_),
            dragName_
        )
    ),
    withGravity_(checkForceList(dict)),
    gradp_()
{
    checkKeywords(dict, {"p", "alphac", dragName_}, "particle force " + typeName);

    if (!mesh.foundObject<volScalarField>(pName_))
    {
        FatalIOErrorInFunction(dict)
            << "p " << pName_ << " in " << dict.name() << ": no such field"
            << " (the gas pressure, kinematic as DPMFoam's; default p)"
            << exit(FatalIOError);
    }
    const dimensionSet pDims
    (
        mesh.lookupObject<volScalarField>(pName_).dimensions()
    );
    if (pDims != dimPressure/dimDensity)
    {
        FatalIOErrorInFunction(dict)
            << "p " << pName_ << " in " << dict.name() << " has dimensions "
            << pDims << ": model A multiplies it by rho_c, so it must be the"
            << " kinematic pressure p/rho_c of DPMFoam, dimensions "
            << dimPressure/dimDensity << exit(FatalIOError);
    }

    // Without the gravity force the gas would keep theta rho_c g
    if (!withGravity_ && mag(owner.g().value()) > 0)
    {
        FatalIOErrorInFunction(dict.parent())
            << "no gravity force in " << dict.parent().name() << " beside "
            << typeName << ", but g = " << owner.g().value() << ": the"
            << " particles would not carry their weight and the gas would"
            << " keep theta rho_c g; allowed: gravity in the force list, or"
            << " g = 0" << exit(FatalIOError);
    }

    if (packingAppliesGravity(owner.subModelProperties()))
    {
        FatalIOErrorInFunction(owner.subModelProperties())
            << "applyGravity true in the packing model of "
            << owner.subModelProperties().name() << " with " << typeName
            << ": that is model B's buoyancy of the suspension, which model"
            << " A's pressure gradient already gives; allowed applyGravity"
            << " false" << exit(FatalIOError);
    }

    Info<< "    modelA: " << drag_->type() << " times " << alphac_.name()
        << ", -V grad(rho_c " << pName_ << ")"
        << (withGravity_ ? " + V rho_c g (gravity's buoyancy taken back)" : "")
        << endl;
}


template<class CloudType>
Foam::ModelAForce<CloudType>::ModelAForce(const ModelAForce& f)
:
    ParticleForce<CloudType>(f),
    pName_(f.pName_),
    dragName_(f.dragName_),
    alphac_(f.alphac_),
    drag_(f.drag_->clone()),
    withGravity_(f.withGravity_),
    gradp_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::ModelAForce<CloudType>::cacheFields(const bool store)
{
    drag_->cacheFields(store);

    if (store)
    {
        const volScalarField& p =
            this->mesh().template lookupObject<volScalarField>(pName_);

        gradp_.reset
        (
            new volVectorField
            (
                IOobject
                (
                    this->owner().name() + ":gradp",
                    this->mesh().time().timeName(),
                    this->mesh(),
                    IOobject::NO_READ,
                    IOobject::NO_WRITE,
                    false
                ),
                fvc::grad(p)
            )
        );
    }
    else
    {
        gradp_.clear();
    }
}


template<class CloudType>
Foam::forceSuSp Foam::ModelAForce<CloudType>::calcCoupled
(
    const typename CloudType::parcelType& p,
    const typename CloudType::parcelType::trackingData& td,
    const scalar dt,
    const scalar mass,
    const scalar Re,
    const scalar muc
) const
{
    // v1912's laws are the total fluid force per particle; the drag proper
    // is alpha_c times it (Zhou et al. 2010, eq. for model A)
    forceSuSp value = drag_->calcCoupled(p, td, dt, mass, Re, muc);
    const scalar alphac = alphac_[p.cell()];
    value.Su() *= alphac;
    value.Sp() *= alphac;

    // grad(p) holds the hydrostatic rho_c g; gravity's (1 - rho_c/rho_p) g
    // already gave the particle its share of that, so it is taken out
    vector gradP = td.rhoc()*gradp_()[p.cell()];
    if (withGravity_)
    {
        gradP -= td.rhoc()*this->owner().g().value();
    }
    value.Su() -= (mass/p.rho())*gradP;

    return value;
}


// ************************************************************************* //
