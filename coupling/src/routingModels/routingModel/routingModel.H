/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::routingModel

Description
    Run-time selectable routing of the exchange between the ranks: which
    rank's sub-mesh may hold each particle, and the communication that takes
    the particles from the ranks that own them (LIGGGHTS's decomposition) to
    those ranks (OpenFOAM's), and the hosts' forces back.

    route() sends every owned particle to each rank whose sub-mesh bounding
    box holds its centre (boxes may overlap: the locate model decides which
    rank really hosts it); reply() returns, for every particle sent, what
    its host computed, in the order of the owned particles. The messages are
    flat buffers of doubles between pairs of ranks (no global arrays, no
    particle count that grows with the number of ranks); which pairs talk
    is what the models differ in.

    Dictionary (sub-dictionary "routing" of constant/couplingProperties):
    \verbatim
    routing
    {
        type        rankBoxes;      // rankBoxes | allRanks
    }
    \endverbatim

SourceFiles
    routingModel.C
    newRoutingModel.C

\*---------------------------------------------------------------------------*/

#ifndef routingModel_H
#define routingModel_H

#include "fvMesh.H"
#include "treeBoundBoxList.H"
#include "runTimeSelectionTables.H"
#include "hostedParticles.H"
#include "particleForces.H"
#include "liggghtsEngine.H"

namespace Foam
{

class routingModel
{
protected:

        const fvMesh& mesh_;

        //- Bounding box of every rank's sub-mesh (slightly inflated)
        treeBoundBoxList meshBoxes_;

        //- Owner side of the last route: indices of the owned particles
        //  sent to each rank, in the order sent
        List<labelList> sentIndex_;

        //- The ranks sent to and received from in the last route
        labelList sendTo_, recvFrom_;

        //- Host side: hosted particles [start, start + size) came from
        //  recvFrom_[k]
        labelList hostedStart_, hostedSize_;


    // Protected Member Functions

        //- Send send[proci] to each rank of sendTo, receive from each rank of
        //  recvFrom into recv[proci] (this rank to itself in memory). Sizes
        //  known on both sides (sizesKnown) or sent first, pair by pair.
        static void exchangeBuffers
        (
            const labelUList& sendTo,
            const List<scalarList>& send,
            const labelUList& recvFrom,
            List<scalarList>& recv,
            const bool sizesKnown
        );

        //- Send the owned particles sendIndex[proci] to rank proci (for each
        //  rank of sendTo), receive the hosted ones from recvFrom
        void transfer
        (
            const shotcrete::localParticles& owned,
            List<labelList>&& sendIndex,
            const labelUList& sendTo,
            const labelUList& recvFrom,
            hostedParticles& hosted
        );

public:

    TypeName("routingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        routingModel,
        dictionary,
        (
            const dictionary& dict,
            const fvMesh& mesh,
            const shotcrete::liggghtsEngine& dem
        ),
        (dict, mesh, dem)
    );

    routingModel(const dictionary& dict, const fvMesh& mesh);

    static autoPtr<routingModel> New
    (
        const dictionary& dict,
        const fvMesh& mesh,
        const shotcrete::liggghtsEngine& dem
    );

    virtual ~routingModel() = default;

    //- Send the owned particles to the ranks whose sub-mesh may hold them;
    //  hosted: the particles this rank received, none located yet
    virtual void route
    (
        const shotcrete::localParticles& owned,
        hostedParticles& hosted
    ) = 0;

    //- Return the hosts' forces of the last route to the owners: forces of
    //  each hosted particle in, forces of each owned particle out (from the
    //  first rank that located it; zero and found false where none did)
    void reply
    (
        const hostedParticles& hosted,
        const particleForces& hostForces,
        particleForces& ownedForces,
        boolList& found
    ) const;

    //- The ranks this rank sent particles to in the last route (itself
    //  included when it was one of them)
    const labelList& partners() const { return sendTo_; }
};

} // End namespace Foam

#endif
