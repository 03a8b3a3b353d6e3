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

#include "BoundedImplicit.H"
#include "readInRange.H"
#include "stockInner.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class CloudType>
const Foam::Enum
<
    typename Foam::PackingModels::BoundedImplicit<CloudType>::wall
>
Foam::PackingModels::BoundedImplicit<CloudType>::wallNames
({
    { wall::off, "off" },
    { wall::on, "on" },
    { wall::absorb, "absorb" },
});


template<class CloudType>
const Foam::Enum
<
    typename Foam::PackingModels::BoundedImplicit<CloudType>::density
>
Foam::PackingModels::BoundedImplicit<CloudType>::densityNames
({
    { density::mass, "mass" },
    { density::volume, "volume" },
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class CloudType>
Foam::autoPtr<Foam::PackingModel<CloudType>>
Foam::PackingModels::BoundedImplicit<CloudType>::newImplicit
(
    const dictionary& coeffs,
    CloudType& owner
)
{
    // v1912's selector, so the implicit model is the one MPPICFoam runs;
    // it ignores the keywords it does not know
    dictionary d;
    d.name() = coeffs.name();
    d.add("packingModel", word("implicit"));
    d.add("implicitCoeffs", coeffs);
    return PackingModel<CloudType>::New(d, owner);
}


template<class CloudType>
Foam::tmp<Foam::scalarField>
Foam::PackingModels::BoundedImplicit<CloudType>::cellWidths
(
    const fvMesh& mesh
)
{
    // V/|Sf| is the width across a face of a hexahedron: the least over
    // the faces is the cell's smallest width (the depth of a one cell deep
    // pseudo-2-D cell if that is the smallest)
    tmp<scalarField> tdelta(new scalarField(mesh.nCells(), GREAT));
    scalarField& delta = tdelta.ref();
    const vectorField& Sf = mesh.faceAreas();
    const cellList& cells = mesh.cells();
    forAll(cells, c)
    {
        for (const label f : cells[c])
        {
            delta[c] = min(delta[c], mesh.V()[c]/max(mag(Sf[f]), VSMALL));
        }
    }
    return tdelta;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class CloudType>
Foam::PackingModels::BoundedImplicit<CloudType>::BoundedImplicit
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
    implicit_(newImplicit(coeffs_, owner)),
    wallImpulse_
    (
        readChoice
        (
            coeffs_, "wallImpulse", wallNames,
            "what the correction move does at a wall", wall::on
        )
    ),
    maxCo_
    (
        readInRange(coeffs_, "maxCorrectionCo", 0.5, allowedRange{0, 1, false, false})
    ),
    delta_(cellWidths(owner.mesh())),
    volumeDensity_
    (
        readChoice
        (
            coeffs_, "densityAverage", densityNames, "a density average",
            density::volume
        )
     == density::volume
    ),
    limiting_(),
    uAverage_(nullptr)
{
    // v1912's implicit model's keywords and ours
    checkKeywords
    (
        coeffs_,
        {
            "alphaMin", "rhoMin", "applyLimiting", "applyGravity",
            "particleStressModel", "wallImpulse", "maxCorrectionCo",
            "densityAverage", "correctionLimitingMethod"
        },
        "packingModel " + typeName
    );

    if (coeffs_.found("correctionLimitingMethod"))
    {
        limiting_ = CorrectionLimitingMethod::New
        (
            readSubDict
            (
                coeffs_, "correctionLimitingMethod",
                "(type noCorrectionLimiting | absolute | relative)"
            )
        );
    }

    Info<< "    Bounded implicit packing: wall impulse "
        << (
               wallImpulse_ == wall::on ? "kept"
             : wallImpulse_ == wall::absorb ? "absorbed (normal part)"
             : "lost (v1912)"
           )
        << ", max correction Courant number "
        << (maxCo_ > 0 ? Foam::name(maxCo_) : word("off"))
        << ", density "
        << (volumeDensity_ ? "sum(m)/sum(V)" : "sum(m rho)/sum(m) (v1912)")
        << ", correction limiting "
        << (limiting_.valid() ? limiting_->type() : word("none"))
        << ", particle stress "
        << coeffs_.subDict("particleStressModel").get<word>("type")
        << endl;
}


template<class CloudType>
Foam::autoPtr<Foam::PackingModel<CloudType>>
Foam::PackingModels::BoundedImplicit<CloudType>::clone() const
{
    FatalErrorInFunction
        << "The bounded implicit packing model cannot be cloned: MPPIC is"
        << " transient only and nothing copies its packing model"
        << exit(FatalError);

    return nullptr;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class CloudType>
void Foam::PackingModels::BoundedImplicit<CloudType>::cacheFields
(
    const bool store
)
{
    if (store && volumeDensity_)
    {
        // The implicit model reads the density from the cloud's
        // rhoAverage: it sees sum(m)/sum(V) during its solve, and the
        // other users of rhoAverage see v1912's average again after it
        const fvMesh& mesh = this->owner().mesh();
        const word& name = this->owner().name();
        typedef AveragingMethod<scalar> average;
        average& rho =
            const_cast<average&>
            (
                mesh.template lookupObject<average>(name + ":rhoAverage")
            );
        const average& mass =
            mesh.template lookupObject<average>(name + ":massAverage");
        const average& volume =
            mesh.template lookupObject<average>(name + ":volumeAverage");

        const FieldField<Field, scalar> rhoMass(rho);
        forAll(rho, i)
        {
            forAll(rho[i], j)
            {
                if (volume[i][j] > VSMALL)
                {
                    rho[i][j] = mass[i][j]/volume[i][j];
                }
            }
        }
        implicit_->cacheFields(store);
        static_cast<FieldField<Field, scalar>&>(rho) = rhoMass;
    }
    else
    {
        implicit_->cacheFields(store);
    }

    uAverage_ =
        (store && limiting_.valid())
      ? &this->owner().mesh().template lookupObject<AveragingMethod<vector>>
        (
            this->owner().name() + ":uAverage"
        )
      : nullptr;
}


template<class CloudType>
Foam::vector
Foam::PackingModels::BoundedImplicit<CloudType>::velocityCorrection
(
    typename CloudType::parcelType& p,
    const scalar deltaT
) const
{
    vector dU = implicit_->velocityCorrection(p, deltaT);

    if (uAverage_)
    {
        const vector uMean =
            uAverage_->interpolate(p.coordinates(), p.currentTetIndices());
        dU = limiting_->limitedVelocity(p.U(), dU, uMean);
    }

    if (maxCo_ > 0)
    {
        const scalar bound = maxCo_*delta_[p.cell()]/deltaT;
        const scalar m = mag(dU);
        if (m > bound)
        {
            dU *= bound/m;
        }
    }

    return dU;
}


template<class CloudType>
Foam::scalar
Foam::PackingModels::BoundedImplicit<CloudType>::alphaPacked() const
{
    // Read by v1912's particle stress model, which requires it
    return coeffs_.subDict("particleStressModel").get<scalar>("alphaPacked");
}


template<class CloudType>
const Foam::surfaceScalarField&
Foam::PackingModels::BoundedImplicit<CloudType>::correctionFlux() const
{
    return stockInner::implicitFlux(this->owner().mesh(), this->owner().name());
}


// ************************************************************************* //
