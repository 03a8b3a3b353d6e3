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
    Foam::BlendingFunctions::smoothStep

Description
    Cubic C1 step (smoothstep) from theta1 to theta2:
    x = (theta - theta1)/(theta2 - theta1) clipped to [0, 1],
    phi = x^2 (3 - 2x).

Usage
    \verbatim
    blendingFunction
    {
        type        smoothStep;
        theta1      0.40;       // [0, alphaPacked), below theta2
        theta2      0.575;      // (0, alphaPacked]
    }
    \endverbatim

SourceFiles
    smoothStepBlending.C

\*---------------------------------------------------------------------------*/

#ifndef BlendingFunctions_smoothStep_H
#define BlendingFunctions_smoothStep_H

#include "linearBlending.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace BlendingFunctions
{

/*---------------------------------------------------------------------------*\
                         Class smoothStep Declaration
\*---------------------------------------------------------------------------*/

class smoothStep
:
    public linear
{
public:

    //- Runtime type information
    TypeName("smoothStep");


    // Constructors

        smoothStep(const dictionary& dict, const scalar alphaPacked);


    //- Destructor
    virtual ~smoothStep() = default;


    // Member Functions

        virtual scalar value(const scalar theta) const
        {
            const scalar x = ramp(theta);
            return x*x*(3 - 2*x);
        }

        using BlendingFunction::value;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace BlendingFunctions
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
