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

#include "BlendedMPPICParcel.H"
#include "IOstreams.H"
#include "IOField.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

template<class ParcelType>
Foam::string Foam::BlendedMPPICParcel<ParcelType>::propertyList_ =
    Foam::BlendedMPPICParcel<ParcelType>::propertyList();


template<class ParcelType>
const std::size_t Foam::BlendedMPPICParcel<ParcelType>::sizeofFields
(
    sizeof(BlendedMPPICParcel<ParcelType>) - sizeof(ParcelType)
);


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class ParcelType>
Foam::BlendedMPPICParcel<ParcelType>::BlendedMPPICParcel
(
    const polyMesh& mesh,
    Istream& is,
    bool readFields,
    bool newFormat
)
:
    ParcelType(mesh, is, readFields, newFormat),
    dUForce_(Zero),
    DDt_(0),
    dUHeld_(Zero)
{
    if (readFields)
    {
        if (is.format() == IOstream::ASCII)
        {
            is >> dUForce_ >> DDt_ >> dUHeld_;
        }
        else if (!is.checkLabelSize<>() || !is.checkScalarSize<>())
        {
            // Non-native label or scalar size
            is.beginRawRead();
            readRawScalar(is, dUForce_.data(), vector::nComponents);
            readRawScalar(is, &DDt_);
            readRawScalar(is, dUHeld_.data(), vector::nComponents);
            is.endRawRead();
        }
        else
        {
            is.read(reinterpret_cast<char*>(&dUForce_), sizeofFields);
        }
    }

    is.check(FUNCTION_NAME);
}


template<class ParcelType>
template<class CloudType>
void Foam::BlendedMPPICParcel<ParcelType>::readFields(CloudType& c)
{
    const bool valid = c.size();

    ParcelType::readFields(c);

    // Optional: a case started from stock MPPIC output has neither, and
    // both are rebuilt in the first linear track anyway
    IOField<vector> dUForce
    (
        c.fieldIOobject("dUForce", IOobject::READ_IF_PRESENT),
        valid
    );
    IOField<scalar> DDt
    (
        c.fieldIOobject("DDt", IOobject::READ_IF_PRESENT),
        valid
    );

    label i = 0;
    for (BlendedMPPICParcel<ParcelType>& p : c)
    {
        if (dUForce.size() == c.size()) p.dUForce_ = dUForce[i];
        if (DDt.size() == c.size()) p.DDt_ = DDt[i];
        ++i;
    }
}


template<class ParcelType>
template<class CloudType>
void Foam::BlendedMPPICParcel<ParcelType>::writeFields(const CloudType& c)
{
    ParcelType::writeFields(c);

    const label np = c.size();

    IOField<vector> dUForce(c.fieldIOobject("dUForce", IOobject::NO_READ), np);
    IOField<scalar> DDt(c.fieldIOobject("DDt", IOobject::NO_READ), np);

    label i = 0;
    for (const BlendedMPPICParcel<ParcelType>& p : c)
    {
        dUForce[i] = p.dUForce();
        DDt[i] = p.DDt();
        ++i;
    }

    dUForce.write(np > 0);
    DDt.write(np > 0);
}


template<class ParcelType>
void Foam::BlendedMPPICParcel<ParcelType>::writeProperties
(
    Ostream& os,
    const wordRes& filters,
    const word& delim,
    const bool namesOnly
) const
{
    ParcelType::writeProperties(os, filters, delim, namesOnly);

    #undef  writeProp
    #define writeProp(Name, Value)                                            \
        ParcelType::writeProperty(os, Name, Value, namesOnly, delim, filters)

    writeProp("dUForce", dUForce_);
    writeProp("DDt", DDt_);

    #undef writeProp
}


template<class ParcelType>
template<class CloudType>
void Foam::BlendedMPPICParcel<ParcelType>::readObjects
(
    CloudType& c,
    const objectRegistry& obr
)
{
    ParcelType::readObjects(c, obr);

    if (!c.size()) return;

    const auto& dUForce = cloud::lookupIOField<vector>("dUForce", obr);
    const auto& DDt = cloud::lookupIOField<scalar>("DDt", obr);

    label i = 0;
    for (BlendedMPPICParcel<ParcelType>& p : c)
    {
        p.dUForce_ = dUForce[i];
        p.DDt_ = DDt[i];
        ++i;
    }
}


template<class ParcelType>
template<class CloudType>
void Foam::BlendedMPPICParcel<ParcelType>::writeObjects
(
    const CloudType& c,
    objectRegistry& obr
)
{
    ParcelType::writeObjects(c, obr);

    const label np = c.size();

    auto& dUForce = cloud::createIOField<vector>("dUForce", np, obr);
    auto& DDt = cloud::createIOField<scalar>("DDt", np, obr);

    label i = 0;
    for (const BlendedMPPICParcel<ParcelType>& p : c)
    {
        dUForce[i] = p.dUForce();
        DDt[i] = p.DDt();
        ++i;
    }
}


// * * * * * * * * * * * * * * * IOstream Operators  * * * * * * * * * * * * //

template<class ParcelType>
Foam::Ostream& Foam::operator<<
(
    Ostream& os,
    const BlendedMPPICParcel<ParcelType>& p
)
{
    if (os.format() == IOstream::ASCII)
    {
        os  << static_cast<const ParcelType&>(p)
            << token::SPACE << p.dUForce()
            << token::SPACE << p.DDt()
            << token::SPACE << p.dUHeld_;
    }
    else
    {
        os  << static_cast<const ParcelType&>(p);
        os.write
        (
            reinterpret_cast<const char*>(&p.dUForce_),
            BlendedMPPICParcel<ParcelType>::sizeofFields
        );
    }

    os.check(FUNCTION_NAME);
    return os;
}


// ************************************************************************* //
