/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "rankBoxes.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace routingModels
{
    defineTypeNameAndDebug(rankBoxes, 0);
    addToRunTimeSelectionTable(routingModel, rankBoxes, dictionary);
}
}


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

Foam::treeBoundBox Foam::routingModels::rankBoxes::demSubdomain() const
{
    double lo[3], hi[3];
    dem_.subdomain(lo, hi);
    treeBoundBox bb(point(lo[0], lo[1], lo[2]), point(hi[0], hi[1], hi[2]));
    const scalar skin = dem_.skin();
    bb.min() -= vector::uniform(skin);
    bb.max() += vector::uniform(skin);
    return bb;
}


void Foam::routingModels::rankBoxes::setNeighbours()
{
    demBox_ = demSubdomain();
    treeBoundBoxList demBoxes(Pstream::nProcs());
    demBoxes[Pstream::myProcNo()] = demBox_;
    Pstream::gatherList(demBoxes);
    Pstream::scatterList(demBoxes);

    const treeBoundBox& myMesh = meshBoxes_[Pstream::myProcNo()];
    DynamicList<label> sendTo, recvFrom;
    isSendNeighbour_.setSize(Pstream::nProcs());
    isSendNeighbour_ = false;
    forAll(meshBoxes_, proci)
    {
        if (meshBoxes_[proci].valid() && meshBoxes_[proci].overlaps(demBox_))
        {
            sendTo.append(proci);
            isSendNeighbour_[proci] = true;
        }
        if (myMesh.valid() && demBoxes[proci].overlaps(myMesh))
        {
            recvFrom.append(proci);
        }
    }
    sendNeighbours_.transfer(sendTo);
    recvNeighbours_.transfer(recvFrom);

    Info<< "Routing: rank boxes; neighbours of rank 0: send to "
        << sendNeighbours_ << ", receive from " << recvNeighbours_ << endl;
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::routingModels::rankBoxes::rankBoxes
(
    const dictionary& dict,
    const fvMesh& mesh,
    const shotcrete::liggghtsEngine& dem
)
:
    routingModel(dict, mesh),
    dem_(dem),
    index_(meshBoxes_)
{
    setNeighbours();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::routingModels::rankBoxes::route
(
    const shotcrete::localParticles& owned,
    hostedParticles& hosted
)
{
    const label nProcs = Pstream::nProcs();

    List<DynamicList<label>> dest(nProcs);
    DynamicList<label> ranks;
    bool outside = false;
    for (label i = 0; i < label(owned.size()); ++i)
    {
        const point x(owned.x[3*i], owned.x[3*i + 1], owned.x[3*i + 2]);
        ranks.clear();
        index_.find(x, ranks);
        for (const label proci : ranks)
        {
            dest[proci].append(i);
            outside = outside || !isSendNeighbour_[proci];
        }
    }
    List<labelList> sendIndex(nProcs);
    forAll(dest, proci)
    {
        sendIndex[proci].transfer(dest[proci]);
    }

    const bool moved = demSubdomain() != demBox_;
    if (returnReduce(moved || outside, orOp<bool>()))
    {
        if (returnReduce(moved, orOp<bool>()))
        {
            setNeighbours();
        }
        const labelList all(identity(nProcs));
        transfer(owned, std::move(sendIndex), all, all, hosted);
        return;
    }
    transfer(owned, std::move(sendIndex), sendNeighbours_, recvNeighbours_, hosted);
}
