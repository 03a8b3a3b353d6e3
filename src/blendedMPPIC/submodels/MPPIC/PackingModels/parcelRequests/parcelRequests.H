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

Class
    Foam::parcelRequests

Description
    What a cloud's packing model asks of its BlendedMPPICParcels:
    - recordDrag: calc() records each parcel's drag coefficient over the
      step (DDt), which costs one more force evaluation per sub-step;
    - keepWallImpulse: the correction move keeps a wall rebound (v1912's
      MPPICParcel sets U to the correction for the move and then
      overwrites U, so a rebound during the correction move is lost);
    - absorbWallCorrection: in that move a wall takes the correction's
      normal component instead of reflecting it.
    The answers are the packing model's, so two clouds with different
    settings do not share them; a packing model that does not derive
    from this class asks for neither.  of(model) gives a model's requests
    and casts once per model object, not on every sub-step of every parcel
    (a cast per call cost 4 % of a step of BAM split at 1e5 parcels).

\*---------------------------------------------------------------------------*/

#ifndef parcelRequests_H
#define parcelRequests_H

#include <typeinfo>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class parcelRequests
{
public:

    //- The requests of a packing model: the model itself when it derives
    //  from this class, else none.  An object's dynamic type is fixed, so
    //  the cast is redone only when another object (or type) is asked.
    template<class Model>
    static const parcelRequests& of(const Model& model)
    {
        static const parcelRequests none;
        static const Model* last = nullptr;
        static const std::type_info* lastType = nullptr;
        static const parcelRequests* answer = &none;

        const std::type_info& type = typeid(model);
        if (&model != last || &type != lastType)
        {
            const parcelRequests* r =
                dynamic_cast<const parcelRequests*>(&model);
            answer = r ? r : &none;
            last = &model;
            lastType = &type;
        }
        return *answer;
    }

    virtual ~parcelRequests() = default;

    //- Whether the parcels of this cloud record DDt in the linear track
    virtual bool recordDrag() const
    {
        return false;
    }

    //- Whether the correction move keeps wall rebounds
    virtual bool keepWallImpulse() const
    {
        return false;
    }

    //- Whether, in the correction move, a wall absorbs the correction's
    //  component into it (else the patch interaction reflects it)
    virtual bool absorbWallCorrection() const
    {
        return false;
    }
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
