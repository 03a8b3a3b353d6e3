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
    Foam::stockInner

Description
    innerPackingModel's answers for the v1912 packing models that BAM
    accepts as its inner model and that cannot derive from it:
    - implicit: alphaPacked of implicitCoeffs.particleStressModel, and the
      face flux its alpha equation registers as <cloud>:phiCorrect;
    - none: no contact stress and no face flux; alphaPacked given in BAM's
      own coefficients.
    v1912's explicit model is not among them: it corrects a parcel only
    when it moves towards denser packing relative to the local mean, the
    blend takes those relative velocities away, and a packed bed then
    over-packs (validation/stability, corner explicitInner).

SourceFiles
    stockInner.C

\*---------------------------------------------------------------------------*/

#ifndef stockInner_H
#define stockInner_H

#include "innerPackingModel.H"
#include "dictionary.H"
#include "wordList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class objectRegistry;

class stockInner
:
    public innerPackingModel
{
    // Private data

        //- implicit or none
        const word type_;

        //- Close pack
        const scalar alphaPacked_;

        //- Where v1912's implicit model registers its face flux
        const objectRegistry& db_;

        //- The cloud's name, which that flux's name starts with
        const word cloudName_;


public:

    //- The v1912 models it answers for
    static const wordList& types();

    //- The inner models BAM accepts, for its messages
    static string allowed();

    //- The face flux v1912's implicit model registers, <cloud>:phiCorrect,
    //  after its cacheFields(true) of the step (also boundedImplicit's,
    //  which wraps that model)
    static const surfaceScalarField& implicitFlux
    (
        const objectRegistry& db,
        const word& cloudName
    );

    //- Construct for the inner model type of BAM's coefficients, the mesh
    //  and the cloud's name; FatalIOError (naming the keyword) when its
    //  alphaPacked is missing, out of (0, 1) or given twice
    stockInner
    (
        const word& type,
        const dictionary& coeffs,
        const objectRegistry& db,
        const word& cloudName
    );

    virtual ~stockInner() = default;

    virtual scalar alphaPacked() const
    {
        return alphaPacked_;
    }

    virtual bool hasCorrectionFlux() const
    {
        return type_ == "implicit";
    }

    virtual const surfaceScalarField& correctionFlux() const;
};

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
