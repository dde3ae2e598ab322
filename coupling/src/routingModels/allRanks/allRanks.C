/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "allRanks.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace routingModels
{
    defineTypeNameAndDebug(allRanks, 0);
    addToRunTimeSelectionTable(routingModel, allRanks, dictionary);
}
}


Foam::routingModels::allRanks::allRanks
(
    const dictionary& dict,
    const fvMesh& mesh,
    const shotcrete::liggghtsEngine&
)
:
    routingModel(dict, mesh)
{}


void Foam::routingModels::allRanks::route
(
    const shotcrete::localParticles& owned,
    hostedParticles& hosted
)
{
    List<DynamicList<label>> dest(Pstream::nProcs());
    for (label i = 0; i < label(owned.size()); ++i)
    {
        const point x(owned.x[3*i], owned.x[3*i + 1], owned.x[3*i + 2]);
        forAll(meshBoxes_, proci)
        {
            if (meshBoxes_[proci].contains(x))
            {
                dest[proci].append(i);
            }
        }
    }
    List<labelList> sendIndex(dest.size());
    forAll(dest, proci)
    {
        sendIndex[proci].transfer(dest[proci]);
    }
    const labelList all(identity(Pstream::nProcs()));
    transfer(owned, std::move(sendIndex), all, all, hosted);
}
