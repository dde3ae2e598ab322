/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "diffusionSmoothing.H"
#include "fvm.H"
#include "fvc.H"
#include "fvMatrices.H"
#include "zeroGradientFvPatchFields.H"
#include "laplacianScheme.H"
#include "surfaceFields.H"
#include "IStringStream.H"
#include "addToRunTimeSelectionTable.H"

namespace
{
    Foam::label sumIterations(const Foam::label n) { return n; }

    template<class Cmpts>
    Foam::label sumIterations(const Cmpts& n) { return Foam::cmptSum(n); }
}

namespace Foam
{
namespace smoothingModels
{
    defineTypeNameAndDebug(diffusionSmoothing, 0);
    addToRunTimeSelectionTable(smoothingModel, diffusionSmoothing, dictionary);
}
}


Foam::smoothingModels::diffusionSmoothing::diffusionSmoothing
(
    const dictionary& dict,
    const fvMesh& mesh
)
:
    smoothingModel(dict, mesh),
    L_("smoothingLength", dimLength, dict)
{
    if (L_.value() <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "smoothingLength " << L_.value() << " must be > 0"
            << exit(FatalIOError);
    }
}


template<class Type>
Foam::label Foam::smoothingModels::diffusionSmoothing::spread
(
    GeometricField<Type, fvPatchField, volMesh>& field
) const
{
    typedef GeometricField<Type, fvPatchField, volMesh> fieldType;

    // Zero gradient on every physical boundary (constraint patches such as
    // processor and wedge keep their own type): no flux leaves the domain.
    fieldType phiStar
    (
        IOobject(field.name() + "Smoothed", mesh_.time().timeName(), mesh_),
        field,
        zeroGradientFvPatchField<Type>::typeName
    );
    phiStar.correctBoundaryConditions();

    // The two-point (uncorrected) Laplacian, fixed here rather than taken from
    // fvSchemes: its matrix is an M-matrix, so the spread field stays >= 0, and
    // the explicit flux form below uses exactly the operator that was solved. A
    // non-orthogonal correction would be evaluated on the spiky unspread field
    // and break both (seen on the tetrahedral jet mesh: negative solid volume).
    tmp<fv::laplacianScheme<Type, scalar>> laplacian
    (
        fv::laplacianScheme<Type, scalar>::New
        (
            mesh_,
            IStringStream("Gauss linear uncorrected")()
        )
    );
    const surfaceScalarField L2
    (
        IOobject("smoothingLength2", mesh_.time().timeName(), mesh_),
        mesh_,
        sqr(L_)
    );

    fvMatrix<Type> smoothEqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1.0), phiStar)
      - laplacian.ref().fvmLaplacian(L2, phiStar)
     ==
        field
    );
    const label nIter =
        sumIterations(smoothEqn.solve(mesh_.solver("smoothing")).nIterations());

    field.primitiveFieldRef() +=
        laplacian.ref().fvcLaplacian(L2, phiStar)().primitiveField();
    field.correctBoundaryConditions();
    return nIter;
}


Foam::label Foam::smoothingModels::diffusionSmoothing::smooth
(
    volScalarField& field
) const
{
    return spread(field);
}


Foam::label Foam::smoothingModels::diffusionSmoothing::smooth
(
    volVectorField& field
) const
{
    return spread(field);
}
