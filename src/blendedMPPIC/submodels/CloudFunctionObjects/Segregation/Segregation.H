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
    Foam::Segregation

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Per-type output of a cloud of several particle types (typeId >= 0), and
    the segregation of a binary bed, reduced over processors:
    - the volume fraction field of each type, alpha.<cloud>.<typeId> (sum
      of nParticle V_p over the cell / cell volume), written at write times;
      with a window, also its running mean alphaMean.<cloud>.<typeId>
      (exponential, as fieldAverage's window: m += dt/window (alpha - m));
    - every 'interval' steps a row in postProcessing/lagrangian/<cloud>/
      <name>/<startTime>/segregation.dat: per type the parcel count, the
      particle mass and the mass-weighted mean height; the bed height H
      (the height below which 'bedFraction' of the particle mass lies); the
      mean jetsam mass fraction x_J; the mixing index
          M = x_J(upper part) / x_J,
      the upper part being all particles higher than upperFraction H
      (1: mixed, 0: no jetsam up there); and in layers.dat the jetsam mass
      fraction of each of nLayers equal layers of the bed from the bottom
      to H, like the sections of a defluidized bed, or, with layerHeight,
      to that fixed height: then a few parcels thrown above a packed bed,
      which raise H, do not move the layer boundaries.
    Heights are measured against gravity from the lowest point of the mesh.
    The parcel count and mass of each type are checked against the first
    evaluation; a drift (any lost parcel, or mass by more than 1e-10
    relative) is reported as a warning with the numbers, once for each new
    value.

    Unlike VoidFraction, the fields are binned from the parcels' positions
    at the end of the step (postEvolve), not accumulated in postMove, which
    MPPIC's correction passes would count again.

Usage
    In constant/kinematicCloudProperties:
    \verbatim
    cloudFunctions
    {
        segregation
        {
            type            segregation;
            jetsam          1;      // typeId of the jetsam (sinking) type
            interval        10;     // steps between table rows, >= 1
            nLayers         10;     // >= 1
            upperFraction   0.5;    // (0, 1), default 0.5: upper half
            bedFraction     0.99;   // (0, 1], default 0.99
            layerHeight     0;      // m, >= 0, default 0: layers up to H
                                    // of each row; > 0: up to this height
            window          0;      // s, >= 0, default 0: no running mean
        }
    }
    \endverbatim

SourceFiles
    Segregation.C

\*---------------------------------------------------------------------------*/

#ifndef Segregation_H
#define Segregation_H

#include "CloudFunctionObject.H"
#include "volFields.H"
#include "OFstream.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class Segregation Declaration
\*---------------------------------------------------------------------------*/

template<class CloudType>
class Segregation
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- typeId of the jetsam
        const label jetsam_;

        //- Steps between rows of the table
        const label interval_;

        //- Number of layers of the profile
        const label nLayers_;

        //- Upper part of the bed for M, as a fraction of H
        const scalar upperFraction_;

        //- Fraction of the particle mass below H
        const scalar bedFraction_;

        //- Top of the layers (0: the bed height H of each row)
        const scalar layerHeight_;

        //- Time scale of the running mean of the fields (0: none)
        const scalar window_;

        //- Volume fraction field of each type (index typeId)
        PtrList<volScalarField> alpha_;

        //- Running means
        PtrList<volScalarField> alphaMean_;

        //- Count and mass of each type at the first evaluation
        scalarList count0_, mass0_;

        //- Mass of each type at its last warning
        scalarList massWarned_;

        //- Output files (master)
        autoPtr<OFstream> table_, layers_;

        //- Steps since the start
        label step_;

        //- Unit vector against gravity, lowest height of the mesh and the
        //  height of the mesh above it
        vector up_;
        scalar h0_;
        scalar hTop_;


    // Private Member Functions

        //- The jetsam typeId, with a clear error when missing
        static label readJetsam(const dictionary& dict);

        //- Number of types: max typeId + 1 over processors, and at least
        //  as many as at the first evaluation
        label nTypes() const;

        //- Make the fields of types 0 .. n-1
        void makeFields(const label n);

        //- Bin the parcels into the per-type fields
        void updateFields();

        //- Write a row of the table and of the layer profile
        void writeTables();

        //- Open the output files
        void openFiles(const label n);


protected:

        //- Write the fields
        virtual void write();


public:

    //- Runtime type information
    TypeName("segregation");


    // Constructors

        Segregation
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy: the settings and the conservation reference
        Segregation(const Segregation<CloudType>& s);

        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new Segregation<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~Segregation() = default;


    // Member Functions

        //- After each step: fields, table, conservation check
        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "Segregation.C"
#endif

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
