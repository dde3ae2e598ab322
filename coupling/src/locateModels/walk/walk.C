/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "walk.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace locateModels
{
    defineTypeNameAndDebug(walk, 0);
    addToRunTimeSelectionTable(locateModel, walk, dictionary);
}
}


Foam::locateModels::walk::walk(const dictionary& dict, const fvMesh& mesh)
:
    locateModel(dict, mesh),
    maxSteps_(dict.get<label>("maxSteps"))
{
    if (maxSteps_ < 1)
    {
        FatalIOErrorInFunction(dict)
            << "maxSteps " << maxSteps_ << " must be >= 1" << exit(FatalIOError);
    }
}


Foam::label Foam::locateModels::walk::findCell
(
    const point& x,
    const label lastCell
) const
{
    if (lastCell < 0)
    {
        return octreeSearch(x);
    }

    const pointField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const labelUList& owner = mesh_.faceOwner();
    const labelUList& neighbour = mesh_.faceNeighbour();
    const cellList& cells = mesh_.cells();

    label celli = lastCell;
    for (label step = 0; step < maxSteps_; ++step)
    {
        // The face whose plane x lies furthest beyond (outward normal), by
        // distance; a margin of round-off keeps a centre on a face from
        // stepping back and forth
        label exitFace = -1;
        scalar furthest = 0;
        for (const label facei : cells[celli])
        {
            const scalar magS = mag(Sf[facei]);
            const scalar sign = owner[facei] == celli ? 1 : -1;
            const scalar distance = sign*((x - Cf[facei]) & Sf[facei])/magS;
            if (distance > furthest && distance > 1e-9*sqrt(magS))
            {
                furthest = distance;
                exitFace = facei;
            }
        }
        if (exitFace < 0)
        {
            return celli;
        }
        if (!mesh_.isInternalFace(exitFace))
        {
            return octreeSearch(x);
        }
        celli = owner[exitFace] == celli ? neighbour[exitFace] : owner[exitFace];
    }
    return octreeSearch(x);
}
