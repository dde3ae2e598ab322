/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "superficialVelocityInletFvPatchVectorField.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::superficialVelocityInletFvPatchVectorField::
superficialVelocityInletFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(p, iF),
    superficialVelocity_(),
    alphaName_("alphacf"),
    minAlpha_(0.1)
{}


Foam::superficialVelocityInletFvPatchVectorField::
superficialVelocityInletFvPatchVectorField
(
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const dictionary& dict
)
:
    fixedValueFvPatchVectorField(p, iF, dict, false),
    superficialVelocity_(Function1<vector>::New("superficialVelocity", dict)),
    alphaName_(dict.lookupOrDefault<word>("alpha", "alphacf")),
    minAlpha_(dict.lookupOrDefault<scalar>("minAlpha", 0.1))
{
    if (minAlpha_ <= 0 || minAlpha_ > 1)
    {
        FatalIOErrorInFunction(dict)
            << "minAlpha " << minAlpha_ << " on patch " << p.name()
            << " must be in (0, 1]" << exit(FatalIOError);
    }

    if (dict.found("value"))
    {
        fvPatchVectorField::operator=(vectorField("value", dict, p.size()));
    }
    else
    {
        // Until the fluid fraction is known: the air alone.
        fvPatchVectorField::operator=
        (
            superficialVelocity_->value(db().time().timeOutputValue())
        );
    }
}


Foam::superficialVelocityInletFvPatchVectorField::
superficialVelocityInletFvPatchVectorField
(
    const superficialVelocityInletFvPatchVectorField& ptf,
    const fvPatch& p,
    const DimensionedField<vector, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    fixedValueFvPatchVectorField(ptf, p, iF, mapper),
    superficialVelocity_(ptf.superficialVelocity_.clone()),
    alphaName_(ptf.alphaName_),
    minAlpha_(ptf.minAlpha_)
{}


Foam::superficialVelocityInletFvPatchVectorField::
superficialVelocityInletFvPatchVectorField
(
    const superficialVelocityInletFvPatchVectorField& ptf
)
:
    fixedValueFvPatchVectorField(ptf),
    superficialVelocity_(ptf.superficialVelocity_.clone()),
    alphaName_(ptf.alphaName_),
    minAlpha_(ptf.minAlpha_)
{}


Foam::superficialVelocityInletFvPatchVectorField::
superficialVelocityInletFvPatchVectorField
(
    const superficialVelocityInletFvPatchVectorField& ptf,
    const DimensionedField<vector, volMesh>& iF
)
:
    fixedValueFvPatchVectorField(ptf, iF),
    superficialVelocity_(ptf.superficialVelocity_.clone()),
    alphaName_(ptf.alphaName_),
    minAlpha_(ptf.minAlpha_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::superficialVelocityInletFvPatchVectorField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    if (!db().foundObject<surfaceScalarField>(alphaName_))
    {
        FatalErrorInFunction
            << "patch " << patch().name() << " of field "
            << internalField().name() << ": no face fluid-fraction field "
            << alphaName_ << " (surfaceScalarField) in the database;"
            << " superficialVelocityInlet needs the fraction the continuity"
            << " equation uses (cfdDemFoam's alphacf)" << exit(FatalError);
    }

    const scalarField& alphap =
        patch().lookupPatchField<surfaceScalarField, scalar>(alphaName_);

    const scalar smallest = gMin(alphap);
    if (smallest < minAlpha_)
    {
        FatalErrorInFunction
            << "patch " << patch().name() << ": face fluid fraction "
            << alphaName_ << " = " << smallest << " below minAlpha "
            << minAlpha_ << ": the inlet air would enter at "
            << mag(superficialVelocity_->value(db().time().timeOutputValue()))
              /smallest
            << " m/s" << exit(FatalError);
    }

    const vector Us = superficialVelocity_->value(db().time().timeOutputValue());
    operator==(Us*(1.0/alphap));

    fixedValueFvPatchVectorField::updateCoeffs();
}


void Foam::superficialVelocityInletFvPatchVectorField::write(Ostream& os) const
{
    fvPatchVectorField::write(os);
    superficialVelocity_->writeData(os);
    os.writeEntryIfDifferent<word>("alpha", "alphacf", alphaName_);
    os.writeEntryIfDifferent<scalar>("minAlpha", 0.1, minAlpha_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchVectorField,
        superficialVelocityInletFvPatchVectorField
    );
}

// ************************************************************************* //
