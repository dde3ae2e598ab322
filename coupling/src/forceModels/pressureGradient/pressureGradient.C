/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "pressureGradient.H"
#include "fvcGrad.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace forceModels
{
    defineTypeNameAndDebug(pressureGradient, 0);
    addToRunTimeSelectionTable(forceModel, pressureGradient, dictionary);
}
}


Foam::forceModels::pressureGradient::pressureGradient
(
    const dictionary& couplingDict,
    const fvMesh& mesh,
    const scalar rho
)
:
    forceModel(couplingDict, mesh, rho),
    g_(couplingDict.get<vector>("gravity"))
{}


void Foam::forceModels::pressureGradient::addForce
(
    const hostedParticles& hosted,
    vectorField& force
) const
{
    const tmp<volVectorField> tgradP
    (
        fvc::grad(mesh_.lookupObject<volScalarField>("p"))
    );
    const vectorField& gradP = tgradP().primitiveField();
    forAll(hosted.cell, k)
    {
        const label celli = hosted.cell[k];
        if (celli >= 0)
        {
            const scalar Vp = constant::mathematical::pi*pow3(hosted.d[k])/6;
            force[k] -= rho_*Vp*(gradP[celli] + g_);
        }
    }
}
