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
    Foam::patchImpulses

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The momentum that parcels give each patch, summed between two reads:
    m (U_before - U_after) of every patch interaction (a rebound, a stick,
    an escape keeps U), kept apart for the linear track (the particles'
    own rebounds) and the correction move (the contact correction's
    bounce, boundedImplicit with wallImpulse on).  Registered on the mesh
    as <cloud>:patchImpulses by the momentumBudget function object; the
    parcel (BlendedMPPICParcel::hitPatch) adds to it when it is there.

SourceFiles
    patchImpulses.C

\*---------------------------------------------------------------------------*/

#ifndef patchImpulses_H
#define patchImpulses_H

#include "regIOobject.H"
#include "vectorField.H"
#include "polyMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class patchImpulses Declaration
\*---------------------------------------------------------------------------*/

class patchImpulses
:
    public regIOobject
{
    // Private data

        //- Impulse [N s] on each patch in the linear track and in the
        //  correction move; the patches that are not processor patches,
        //  the same on every processor
        vectorField track_;
        vectorField correction_;


public:

    //- Runtime type information
    TypeName("patchImpulses");


    // Constructors

        //- Zero impulses on every patch of mesh but the processor ones, registered as
        //  <cloudName>:patchImpulses
        patchImpulses(const polyMesh& mesh, const word& cloudName);


    // Member Functions

        //- The registry name for a cloud
        static word registryName(const word& cloudName)
        {
            return cloudName + ":patchImpulses";
        }

        //- Add the impulse J [N s] given to patch patchi; a processor
        //  patch takes none
        void add(const label patchi, const bool correction, const vector& J)
        {
            if (patchi < track_.size())
            {
                (correction ? correction_ : track_)[patchi] += J;
            }
        }

        //- The sums over processors since the last reset
        tmp<vectorField> track() const;
        tmp<vectorField> correction() const;

        //- Start a new sum
        void reset();

        //- Nothing to write
        virtual bool writeData(Ostream&) const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
