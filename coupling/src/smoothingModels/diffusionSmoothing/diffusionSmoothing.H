/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::smoothingModels::diffusionSmoothing

Description
    Spreads a field phi0 by one implicit diffusion step of "time" L^2:

        phi - L^2 laplacian(phi) = phi0,   zero gradient on every boundary,

    whose free-space kernel in 1D is exp(-|x|/L)/(2L) (standard deviation
    sqrt(2) L). Diffusion cannot cross walls or leave the domain: it follows
    the fluid mesh around the nozzle body, and nothing is spread into solid.

    The solve is for the spread field phi itself, so what an inexact solve
    leaves is the solver's error, which is smooth (an elliptic solve removes
    the rough part of the error first), not its residual, which sits in
    single cells: the former flux form phi0 + L^2 laplacian(phi) put that
    residual into small cells as spurious solid. The exact solution
    conserves the volume integral (the face fluxes cancel pairwise and
    vanish on the boundary); the missing integral of an inexact solve,
    delta = int(phi0) - int(phi), is put back in proportion to |phi| (for a
    field of one sign: a rescaling), so the integral is that of phi0 to
    round-off, and nothing appears where the spread field is zero.

    Cost: the operator V - L^2 laplacian (two-point Laplacian, no
    non-orthogonal correction: an M-matrix, so a non-negative phi0 spreads to
    a non-negative phi) and its linear solver (e.g. GAMG, with its coarse
    levels) are built once per mesh and reused by every solve; each field
    and component starts from its own last result, which differs little
    from the new one when the particles moved a fraction of L.

    Tolerance: the solver's tolerance is relative to the field: OpenFOAM
    normalises the residual by sum |A x - A xmean| + |b - A xmean|, which for
    a smooth initial guess (the last result, or zero) is about twice the
    field's volume integral sum |phi0| V; relTol must be 0 (the residual of
    the initial guess measures the change since the last step, not the
    field). Solver settings: the "smoothing" entry of system/fvSolution.

    Dictionary:
    \verbatim
    smoothing
    {
        type            diffusion;
        smoothingLength 0.024;  // L [m], a few particle diameters
    }
    \endverbatim

SourceFiles
    diffusionSmoothing.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingModels_diffusionSmoothing_H
#define smoothingModels_diffusionSmoothing_H

#include "smoothingModel.H"
#include "dimensionedScalar.H"
#include "fvMatrices.H"
#include "HashTable.H"

namespace Foam
{
namespace smoothingModels
{

class diffusionSmoothing
:
    public smoothingModel
{
        //- Smoothing length L [m]
        const dimensionedScalar L_;

        //- Implicit steps of L^2/nPasses each
        static constexpr label nPasses_ = 2;

        //- The field the solver works on: its patches give the operator's
        //  boundary conditions (zero gradient; processor patches couple
        //  the ranks)
        volScalarField psi_;

        //- V - L^2 laplacian, the boundary diagonal included
        autoPtr<fvScalarMatrix> operator_;

        //- Processor interfaces of psi_, held for the solver
        lduInterfaceFieldPtrsList interfaces_;

        //- The linear solver, set up once for operator_
        autoPtr<lduMatrix::solver> solver_;

        //- Last result of each field component: the next initial guess
        HashTable<scalarField> lastResult_;

        //- Spread one component in place; returns the solver iterations
        label spreadComponent(const word& key, scalarField& phi);

        template<class Type>
        label spread(GeometricField<Type, fvPatchField, volMesh>& field);

public:

    TypeName("diffusion");

    diffusionSmoothing(const dictionary& dict, const fvMesh& mesh);

    virtual scalar length() const { return L_.value(); }
    virtual label smooth(volScalarField& field);
    virtual label smooth(volVectorField& field);

    //- The last results (initial guesses of the next solves): the
    //  converged fields depend on them to the solver tolerance
    virtual HashTable<scalarField> state() const { return lastResult_; }
    virtual void setState(const HashTable<scalarField>& state)
    {
        lastResult_ = state;
    }
};

} // End namespace smoothingModels
} // End namespace Foam

#endif
