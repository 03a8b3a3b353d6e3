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
    Foam::BlendingFunction

Description
    Blending function phi(theta) of the blended acceleration model: the
    weight, between 0 (dilute: the parcel's own MP-PIC acceleration) and 1
    (close pack: the mass-averaged acceleration of the cell), as a function
    of the particle volume fraction theta alone.

    Requirements (O'Rourke & Snider 2014, as far as the published abstract
    states them): phi depends on theta only, phi(0) = 0, phi = 1 at close
    pack, monotone.  The paper's own function and constants are not
    available to us; the forms here are our reconstruction and a user with
    the paper's curve can give it as a table.

    Parameters are checked at construction against the close-pack volume
    fraction alphaPacked of the packing model; a bad value is a FatalIOError
    that names the keyword, the value and the allowed range.

Usage
    In the blendedAcceleration coefficients:
    \verbatim
    blendingFunction
    {
        type        smoothStep;     // linear | smoothStep | power | table
        theta1      0.40;           // linear, smoothStep: phi = 0 below
        theta2      0.575;          // linear, smoothStep: phi = 1 above
    }
    \endverbatim

SourceFiles
    BlendingFunction.C
    BlendingFunctionNew.C

\*---------------------------------------------------------------------------*/

#ifndef BlendingFunction_H
#define BlendingFunction_H

#include "dictionary.H"
#include "scalarField.H"
#include "autoPtr.H"
#include "runTimeSelectionTables.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                      Class BlendingFunction Declaration
\*---------------------------------------------------------------------------*/

class BlendingFunction
{
protected:

    // Protected data

        //- The dictionary it was read from (for error messages)
        const dictionary& dict_;

        //- Close-pack volume fraction
        const scalar alphaPacked_;


    // Protected Member Functions

        //- Read a scalar keyword and check lower < value < upper (or <=)
        scalar readInRange
        (
            const word& key,
            const scalar lower,
            const scalar upper,
            const bool lowerOpen = true,
            const bool upperOpen = false
        ) const;


public:

    //- Runtime type information
    TypeName("blendingFunction");


    // Declare runtime constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            BlendingFunction,
            dictionary,
            (
                const dictionary& dict,
                const scalar alphaPacked
            ),
            (dict, alphaPacked)
        );


    // Constructors

        //- Construct from the blendingFunction dictionary
        BlendingFunction(const dictionary& dict, const scalar alphaPacked);

        //- No copy construct
        BlendingFunction(const BlendingFunction&) = delete;


    //- Selector: reads the keyword 'type'
    static autoPtr<BlendingFunction> New
    (
        const dictionary& dict,
        const scalar alphaPacked
    );


    //- Destructor
    virtual ~BlendingFunction() = default;


    // Member Functions

        //- Close-pack volume fraction
        scalar alphaPacked() const
        {
            return alphaPacked_;
        }

        //- phi(theta), in [0, 1]
        virtual scalar value(const scalar theta) const = 0;

        //- phi of a field of theta
        tmp<scalarField> value(const scalarField& theta) const;

        //- One line for the log
        virtual void info(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
