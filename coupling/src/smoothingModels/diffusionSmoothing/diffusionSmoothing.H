/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::smoothingModels::diffusionSmoothing

Description
    Spreads a field phi0 by one implicit diffusion step of "time" L^2:

        phi* - L^2 laplacian(phi*) = phi0,   zero gradient on every boundary,

    whose free-space kernel in 1D is exp(-|x|/L)/(2L) (standard deviation
    sqrt(2) L). Diffusion cannot cross walls or leave the domain: it follows
    the fluid mesh around the nozzle body, and nothing is spread into solid.

    The result is written in flux form, phi = phi0 + L^2 laplacian(phi*), so
    its volume integral equals that of phi0 to round-off whether or not the
    linear solver converged fully (the face fluxes cancel pairwise and
    vanish on the boundary). The Laplacian is the two-point one (no
    non-orthogonal correction), whatever fvSchemes says: positive and
    consistent between the solve and the flux form.

    Dictionary:
    \verbatim
    smoothing
    {
        type            diffusion;
        smoothingLength 0.024;  // L [m], a few particle diameters
    }
    \endverbatim
    Solver settings: the "smoothing" entry of system/fvSolution solvers.

SourceFiles
    diffusionSmoothing.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingModels_diffusionSmoothing_H
#define smoothingModels_diffusionSmoothing_H

#include "smoothingModel.H"
#include "dimensionedScalar.H"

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

        template<class Type>
        label spread(GeometricField<Type, fvPatchField, volMesh>& field) const;

public:

    TypeName("diffusion");

    diffusionSmoothing(const dictionary& dict, const fvMesh& mesh);

    virtual scalar length() const { return L_.value(); }
    virtual label smooth(volScalarField& field) const;
    virtual label smooth(volVectorField& field) const;
};

} // End namespace smoothingModels
} // End namespace Foam

#endif
