/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "diffusionSmoothing.H"
#include "fvm.H"
#include "zeroGradientFvPatchFields.H"
#include "laplacianScheme.H"
#include "surfaceFields.H"
#include "IStringStream.H"
#include "addToRunTimeSelectionTable.H"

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
    L_("smoothingLength", dimLength, dict),
    psi_
    (
        IOobject
        (
            "smoothing",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensionedScalar("zero", dimless, Zero),
        zeroGradientFvPatchScalarField::typeName
    )
{
    if (L_.value() <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "smoothingLength " << L_.value() << " must be > 0"
            << exit(FatalIOError);
    }

    // The two-point (uncorrected) Laplacian, fixed here rather than taken from
    // fvSchemes: an M-matrix, so the spread field stays >= 0. A non-orthogonal
    // correction would be evaluated on the spiky unspread field (seen on the
    // tetrahedral jet mesh: negative solid volume).
    tmp<fv::laplacianScheme<scalar, scalar>> laplacian
    (
        fv::laplacianScheme<scalar, scalar>::New
        (
            mesh,
            IStringStream("Gauss linear uncorrected")()
        )
    );
    const surfaceScalarField L2
    (
        IOobject("smoothingLength2", mesh.time().timeName(), mesh),
        mesh,
        sqr(L_)/nPasses_
    );
    operator_.reset
    (
        new fvScalarMatrix
        (
            fvm::Sp(dimensionedScalar("one", dimless, 1.0), psi_)
          - laplacian.ref().fvmLaplacian(L2, psi_)
        )
    );

    // The boundary part of the diagonal, added once (fvMatrix::solve adds it
    // for each solve and takes it off again)
    fvScalarMatrix& A = operator_.ref();
    scalarField& diag = A.diag();
    forAll(A.internalCoeffs(), patchi)
    {
        const labelUList& cells = mesh.lduAddr().patchAddr(patchi);
        const scalarField& coeffs = A.internalCoeffs()[patchi];
        forAll(cells, facei)
        {
            diag[cells[facei]] += coeffs[facei];
        }
    }

    interfaces_ = psi_.boundaryField().scalarInterfaces();
    solver_ = lduMatrix::solver::New
    (
        "smoothing",
        A,
        A.boundaryCoeffs(),
        A.internalCoeffs(),
        interfaces_,
        mesh.solverDict("smoothing")
    );
    if (mesh.solverDict("smoothing").getOrDefault<scalar>("relTol", 0) != 0)
    {
        FatalIOErrorInFunction(mesh.solverDict("smoothing"))
            << "relTol must be 0 for the smoothing solves: the initial residual"
            << " measures the change since the last step, not the field"
            << exit(FatalIOError);
    }
}


Foam::label Foam::smoothingModels::diffusionSmoothing::spreadComponent
(
    const word& key,
    scalarField& phi
)
{
    const scalarField& V = mesh_.V();
    const scalar integral = gSum(V*phi);
    if (gSumMag(phi) == 0)
    {
        return 0;   // all zero: so is the spread field
    }

    scalarField& x = psi_.primitiveFieldRef();
    label nIter = 0;
    for (label pass = 0; pass < nPasses_; ++pass)
    {
        const scalarField source(V*phi);
        const word passKey(key + '_' + Foam::name(pass));
        const auto last = lastResult_.cfind(passKey);
        if (last.found() && (*last).size() == x.size())
        {
            x = *last;
        }
        else
        {
            x = 0;
        }
        nIter += solver_->solve(x, source).nIterations();
        lastResult_.set(passKey, x);
        phi = x;
    }

    // The integral an inexact solve misses, put back where the field is
    const scalar missing = integral - gSum(V*phi);
    const scalar weight = gSum(V*mag(phi));
    if (weight > 0)
    {
        phi += (missing/weight)*mag(phi);
    }
    return nIter;
}


template<class Type>
Foam::label Foam::smoothingModels::diffusionSmoothing::spread
(
    GeometricField<Type, fvPatchField, volMesh>& field
)
{
    label nIter = 0;
    for (direction cmpt = 0; cmpt < pTraits<Type>::nComponents; ++cmpt)
    {
        scalarField phi(field.primitiveField().component(cmpt));
        nIter += spreadComponent(field.name() + Foam::name(cmpt), phi);
        field.primitiveFieldRef().replace(cmpt, phi);
    }
    field.correctBoundaryConditions();
    return nIter;
}


Foam::label Foam::smoothingModels::diffusionSmoothing::smooth
(
    volScalarField& field
)
{
    return spread(field);
}


Foam::label Foam::smoothingModels::diffusionSmoothing::smooth
(
    volVectorField& field
)
{
    return spread(field);
}
