/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "centre.H"
#include "volMesh.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace voidFractionModels
{
    defineTypeNameAndDebug(centre, 0);
    addToRunTimeSelectionTable(voidFractionModel, centre, dictionary);
}
}


Foam::voidFractionModels::centre::centre(const dictionary& dict, const fvMesh& mesh)
:
    voidFractionModel(dict, mesh)
{}


template<class Type>
void Foam::voidFractionModels::centre::depositAtCentres
(
    const hostedParticles& hosted,
    const UList<Type>& value,
    Field<Type>& density
) const
{
    const scalarField& V = mesh_.V();
    forAll(hosted.cell, k)
    {
        const label celli = hosted.cell[k];
        if (celli >= 0)
        {
            density[celli] += value[k]/V[celli];
        }
    }
}


void Foam::voidFractionModels::centre::deposit
(
    const hostedParticles& hosted,
    const scalarUList& value,
    scalarField& density
) const
{
    depositAtCentres(hosted, value, density);
}


void Foam::voidFractionModels::centre::deposit
(
    const hostedParticles& hosted,
    const UList<vector>& value,
    vectorField& density
) const
{
    depositAtCentres(hosted, value, density);
}
