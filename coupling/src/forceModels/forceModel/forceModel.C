/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "forceModel.H"

namespace Foam
{
    defineTypeNameAndDebug(forceModel, 0);
    defineRunTimeSelectionTable(forceModel, dictionary);
}


Foam::forceModel::forceModel
(
    const dictionary&,
    const fvMesh& mesh,
    const scalar rho
)
:
    mesh_(mesh),
    rho_(rho)
{}
