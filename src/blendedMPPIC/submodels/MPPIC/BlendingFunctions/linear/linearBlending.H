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
    Foam::BlendingFunctions::linear

Description
    Linear ramp: phi = 0 for theta <= theta1, 1 for theta >= theta2.

Usage
    \verbatim
    blendingFunction
    {
        type        linear;
        theta1      0.40;       // [0, alphaPacked), below theta2
        theta2      0.575;      // (0, alphaPacked]
    }
    \endverbatim

SourceFiles
    linearBlending.C

\*---------------------------------------------------------------------------*/

#ifndef BlendingFunctions_linear_H
#define BlendingFunctions_linear_H

#include "BlendingFunction.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace BlendingFunctions
{

/*---------------------------------------------------------------------------*\
                           Class linear Declaration
\*---------------------------------------------------------------------------*/

class linear
:
    public BlendingFunction
{
protected:

    // Protected data

        //- phi = 0 below
        const scalar theta1_;

        //- phi = 1 above
        const scalar theta2_;


    // Protected Member Functions

        //- Position in the ramp, clipped to [0, 1]
        scalar ramp(const scalar theta) const
        {
            return min(max((theta - theta1_)/(theta2_ - theta1_), 0), 1);
        }


public:

    //- Runtime type information
    TypeName("linear");


    // Constructors

        linear(const dictionary& dict, const scalar alphaPacked);


    //- Destructor
    virtual ~linear() = default;


    // Member Functions

        virtual scalar value(const scalar theta) const
        {
            return ramp(theta);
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
