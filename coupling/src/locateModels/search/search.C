/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "search.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace locateModels
{
    defineTypeNameAndDebug(search, 0);
    addToRunTimeSelectionTable(locateModel, search, dictionary);
}
}


Foam::locateModels::search::search(const dictionary& dict, const fvMesh& mesh)
:
    locateModel(dict, mesh)
{}


Foam::label Foam::locateModels::search::findCell
(
    const point& x,
    const label lastCell
) const
{
    if (lastCell >= 0 && mesh_.pointInCell(x, lastCell))
    {
        return lastCell;
    }
    return octreeSearch(x);
}
