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
    Foam::BlendingFunctions::power

Description
    Power law of the volume fraction relative to close pack:
    phi = min((theta/alphaPacked)^n, 1).

Usage
    \verbatim
    blendingFunction
    {
        type        power;
        n           8;          // (0, 1000]
    }
    \endverbatim

SourceFiles
    powerBlending.C

\*---------------------------------------------------------------------------*/

#ifndef BlendingFunctions_power_H
#define BlendingFunctions_power_H

#include "BlendingFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace BlendingFunctions
{

/*---------------------------------------------------------------------------*\
                            Class power Declaration
\*---------------------------------------------------------------------------*/

class power
:
    public BlendingFunction
{
    // Private data

        //- Exponent
        const scalar n_;


public:

    //- Runtime type information
    TypeName("power");


    // Constructors

        power(const dictionary& dict, const scalar alphaPacked);


    //- Destructor
    virtual ~power() = default;


    // Member Functions

        virtual scalar value(const scalar theta) const
        {
            return min(pow(max(theta, 0)/alphaPacked_, n_), 1);
        }

        using BlendingFunction::value;

        virtual void info(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace BlendingFunctions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
