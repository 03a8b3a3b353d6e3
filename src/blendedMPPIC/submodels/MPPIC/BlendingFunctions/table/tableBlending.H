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
    Foam::BlendingFunctions::table

Description
    phi(theta) given by the user as any Function1 of theta (a table, a
    polynomial, a constant, ...): for a user who has the paper's curve.

    Checked at construction on 2001 points of [0, 2]: the values lie in
    [0, 1] and do not decrease with theta (over-packed cells reach theta
    1.4-2); beyond theta = 2 phi is held at phi(2).  Unlike the other forms, phi is
    not forced to 1 at close pack, so that phi = 0 everywhere (a constant
    0) selects the stock model exactly.

Usage
    \verbatim
    blendingFunction
    {
        type        table;
        phi         table ((0 0) (0.45 0) (0.55 1) (1 1));  // Function1
    }
    \endverbatim

SourceFiles
    tableBlending.C

\*---------------------------------------------------------------------------*/

#ifndef BlendingFunctions_table_H
#define BlendingFunctions_table_H

#include "BlendingFunction.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace BlendingFunctions
{

/*---------------------------------------------------------------------------*\
                            Class table Declaration
\*---------------------------------------------------------------------------*/

//- Largest theta at which a table phi is checked and evaluated
constexpr scalar thetaMax = 2;

class table
:
    public BlendingFunction
{
    // Private data

        //- phi as a function of theta
        autoPtr<Function1<scalar>> phi_;


public:

    //- Runtime type information
    TypeName("table");


    // Constructors

        table(const dictionary& dict, const scalar alphaPacked);


    //- Destructor
    virtual ~table() = default;


    // Member Functions

        virtual scalar value(const scalar theta) const
        {
            return phi_->value(min(theta, thetaMax));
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
