/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "locateModel.H"

namespace Foam
{
    defineTypeNameAndDebug(locateModel, 0);
    defineRunTimeSelectionTable(locateModel, dictionary);
}


Foam::locateModel::locateModel(const dictionary&, const fvMesh& mesh)
:
    mesh_(mesh)
{
    // The tetrahedral decomposition that findCell and pointInCell use is
    // built on first use by a collective exchange over the processor patches:
    // built lazily, a rank searching for its first particle waited there for
    // a rank that had none to search (np 2, all particles on one side: the
    // run hung in its first step). Built here, on every rank at once.
    mesh.tetBasePtIs();
    mesh.cellTree();
}


Foam::label Foam::locateModel::octreeSearch(const point& x) const
{
    return mesh_.findCell(x);
}


void Foam::locateModel::locate(hostedParticles& hosted)
{
    Map<label> cells(2*hosted.size());
    forAll(hosted.id, k)
    {
        const auto last = lastCell_.cfind(hosted.id[k]);
        hosted.cell[k] = findCell(hosted.x[k], last.found() ? *last : -1);
        if (hosted.cell[k] >= 0)
        {
            cells.set(hosted.id[k], hosted.cell[k]);
        }
    }
    lastCell_.transfer(cells);
}
