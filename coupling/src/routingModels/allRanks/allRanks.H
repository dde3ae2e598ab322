/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::routingModels::allRanks

Description
    The plain routing: each owned particle is tested against the sub-mesh
    box of every rank, and every pair of ranks exchanges a message count
    each step. Per rank the cost grows as N/P particles times P boxes and P
    messages: fine on a few ranks, the reference for rankBoxes.

    \verbatim
    routing { type allRanks; }
    \endverbatim

SourceFiles
    allRanks.C

\*---------------------------------------------------------------------------*/

#ifndef routingModels_allRanks_H
#define routingModels_allRanks_H

#include "routingModel.H"

namespace Foam
{
namespace routingModels
{

class allRanks
:
    public routingModel
{
public:

    TypeName("allRanks");

    allRanks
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
