/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::routingModels::rankBoxes

Description
    Routing for many ranks, O(N/P) per rank: the destinations of a particle
    come from a spatial index of the ranks' sub-mesh boxes (rankBoxIndex:
    one bin lookup per particle, whatever the number of ranks), and each
    rank talks only to its neighbours: the ranks whose sub-mesh box overlaps
    its LIGGGHTS sub-domain (inflated by the neighbour skin, since owned
    particles may stray that far before LIGGGHTS migrates them), and those
    whose LIGGGHTS sub-domain overlaps its sub-mesh box. Message counts and
    data go pair by pair between neighbours; no collective grows with the
    number of ranks.

    The neighbour sets are set up at the start and again whenever a
    LIGGGHTS sub-domain changes (load balancing); a particle whose box lies
    outside them (a sub-domain left further than the skin) makes that one
    step route between all pairs of ranks. Either costs one global logical
    reduction per step.

    \verbatim
    routing { type rankBoxes; }
    \endverbatim

SourceFiles
    rankBoxes.C

\*---------------------------------------------------------------------------*/

#ifndef routingModels_rankBoxes_H
#define routingModels_rankBoxes_H

#include "routingModel.H"
#include "rankBoxIndex.H"

namespace Foam
{
namespace routingModels
{

class rankBoxes
:
    public routingModel
{
        const shotcrete::liggghtsEngine& dem_;

        //- The sub-mesh boxes of all ranks, indexed
        const rankBoxIndex index_;

        //- This rank's LIGGGHTS sub-domain as of the neighbour sets
        treeBoundBox demBox_;

        //- Neighbours: ranks to send to, ranks to receive from
        labelList sendNeighbours_, recvNeighbours_;

        //- Whether each rank is in sendNeighbours_
        boolList isSendNeighbour_;

        //- The LIGGGHTS sub-domain, inflated by the neighbour skin
        treeBoundBox demSubdomain() const;

        //- Set the neighbour sets from every rank's boxes (collective)
        void setNeighbours();

public:

    TypeName("rankBoxes");

    rankBoxes
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const shotcrete::liggghtsEngine& dem
    );

    virtual void route
    (
        const shotcrete::localParticles& owned,
        hostedParticles& hosted
    );
};

} // End namespace routingModels
} // End namespace Foam

#endif
