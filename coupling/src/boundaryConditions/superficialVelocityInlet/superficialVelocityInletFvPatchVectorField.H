/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::superficialVelocityInletFvPatchVectorField

Description
    Velocity inlet that holds the superficial velocity alpha U of the air, not
    its interstitial velocity U (SPEC section 2): the compressor fixes the air
    supply, so solids entering with the air must not cut it. On each face

        U_f = U_s / alpha_f,

    with U_s the given superficial velocity (a Function1 of time) and alpha_f
    the fluid fraction that the continuity equation d(alpha)/dt +
    div(alpha_f phi) = 0 uses on that face, looked up as the surface field
    named by `alpha' (cfdDemFoam's "alphacf": the void fraction in two-way
    coupling, 1 when the air ignores the particles, so the inlet mass flow
    rho sum(alpha_f U_f . S_f) = rho U_s . S is the same in every coupling
    mode). OpenFOAM's interstitialInletVelocity divides by a named volume
    field instead, which in one-way coupling would be the particles' void
    fraction although the air equations use 1.

    A face fraction below `minAlpha' is refused (a fatal error naming the
    patch and the value): U_s / alpha there would be an inlet jet faster than
    the mesh and the time step were set up for.

    Example:
    \verbatim
    inlet
    {
        type                superficialVelocityInlet;
        superficialVelocity constant (75 0 0);
        alpha               alphacf;      // optional, default alphacf
        minAlpha            0.1;          // optional, default 0.1
        value               uniform (75 0 0);
    }
    \endverbatim

SourceFiles
    superficialVelocityInletFvPatchVectorField.C

\*---------------------------------------------------------------------------*/

#ifndef superficialVelocityInletFvPatchVectorField_H
#define superficialVelocityInletFvPatchVectorField_H

#include "fixedValueFvPatchFields.H"
#include "Function1.H"

namespace Foam
{

class superficialVelocityInletFvPatchVectorField
:
    public fixedValueFvPatchVectorField
{
    // Private data

        //- Superficial velocity alpha U held on the patch [m/s]
        autoPtr<Function1<vector>> superficialVelocity_;

        //- Name of the face fluid-fraction field of the continuity equation
        word alphaName_;

        //- Smallest accepted face fluid fraction
        scalar minAlpha_;


public:

    //- Runtime type information
    TypeName("superficialVelocityInlet");


    // Constructors

        superficialVelocityInletFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&
        );

        superficialVelocityInletFvPatchVectorField
        (
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const dictionary&
        );

        //- Map onto a new patch
        superficialVelocityInletFvPatchVectorField
        (
            const superficialVelocityInletFvPatchVectorField&,
            const fvPatch&,
            const DimensionedField<vector, volMesh>&,
            const fvPatchFieldMapper&
        );

        superficialVelocityInletFvPatchVectorField
        (
            const superficialVelocityInletFvPatchVectorField&
        );

        virtual tmp<fvPatchVectorField> clone() const
        {
            return tmp<fvPatchVectorField>
            (
                new superficialVelocityInletFvPatchVectorField(*this)
            );
        }

        superficialVelocityInletFvPatchVectorField
        (
            const superficialVelocityInletFvPatchVectorField&,
            const DimensionedField<vector, volMesh>&
        );

        virtual tmp<fvPatchVectorField> clone
        (
            const DimensionedField<vector, volMesh>& iF
        ) const
        {
            return tmp<fvPatchVectorField>
            (
                new superficialVelocityInletFvPatchVectorField(*this, iF)
            );
        }


    // Member functions

        //- Set U_f = U_s / alpha_f from the current face fluid fraction
        virtual void updateCoeffs();

        virtual void write(Ostream&) const;
};


} // End namespace Foam

#endif

// ************************************************************************* //
