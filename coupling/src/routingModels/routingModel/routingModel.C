/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "routingModel.H"
#include "UIPstream.H"
#include "UOPstream.H"

namespace Foam
{
    defineTypeNameAndDebug(routingModel, 0);
    defineRunTimeSelectionTable(routingModel, dictionary);
}

namespace
{
    // Doubles per particle sent (id, x, v, d, m) and per reply (found, K,
    // u_f, explicit force)
    constexpr Foam::label particleWidth = 9;
    constexpr Foam::label replyWidth = 8;
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::routingModel::routingModel(const dictionary&, const fvMesh& mesh)
:
    mesh_(mesh),
    meshBoxes_(Pstream::nProcs()),
    sentIndex_(Pstream::nProcs())
{
    if (mesh.nPoints())
    {
        treeBoundBox bb(mesh.points());
        bb.inflate(1e-6);
        meshBoxes_[Pstream::myProcNo()] = bb;
    }
    Pstream::gatherList(meshBoxes_);
    Pstream::scatterList(meshBoxes_);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

void Foam::routingModel::exchangeBuffers
(
    const labelUList& sendTo,
    const List<scalarList>& send,
    const labelUList& recvFrom,
    List<scalarList>& recv,
    const bool sizesKnown
)
{
    const label me = Pstream::myProcNo();
    const int tag = UPstream::msgType();
    typedef UPstream::commsTypes commsTypes;

    if (!sizesKnown)
    {
        labelList sendSize(sendTo.size()), recvSize(recvFrom.size(), 0);
        const label start = UPstream::nRequests();
        forAll(recvFrom, k)
        {
            if (recvFrom[k] != me)
            {
                UIPstream::read
                (
                    commsTypes::nonBlocking,
                    recvFrom[k],
                    reinterpret_cast<char*>(&recvSize[k]),
                    sizeof(label),
                    tag
                );
            }
        }
        forAll(sendTo, k)
        {
            sendSize[k] = send[sendTo[k]].size();
            if (sendTo[k] != me)
            {
                UOPstream::write
                (
                    commsTypes::nonBlocking,
                    sendTo[k],
                    reinterpret_cast<const char*>(&sendSize[k]),
                    sizeof(label),
                    tag
                );
            }
        }
        UPstream::waitRequests(start);
        forAll(recvFrom, k)
        {
            if (recvFrom[k] != me)
            {
                recv[recvFrom[k]].setSize(recvSize[k]);
            }
        }
    }

    const label start = UPstream::nRequests();
    forAll(recvFrom, k)
    {
        const label proci = recvFrom[k];
        if (proci != me && recv[proci].size())
        {
            UIPstream::read
            (
                commsTypes::nonBlocking,
                proci,
                reinterpret_cast<char*>(recv[proci].data()),
                recv[proci].byteSize(),
                tag
            );
        }
    }
    forAll(sendTo, k)
    {
        const label proci = sendTo[k];
        if (proci == me)
        {
            recv[me] = send[me];
        }
        else if (send[proci].size())
        {
            UOPstream::write
            (
                commsTypes::nonBlocking,
                proci,
                reinterpret_cast<const char*>(send[proci].cdata()),
                send[proci].byteSize(),
                tag
            );
        }
    }
    UPstream::waitRequests(start);
}


void Foam::routingModel::transfer
(
    const shotcrete::localParticles& owned,
    List<labelList>&& sendIndex,
    const labelUList& sendTo,
    const labelUList& recvFrom,
    hostedParticles& hosted
)
{
    const label nProcs = Pstream::nProcs();

    List<scalarList> send(nProcs), recv(nProcs);
    for (const label proci : sendTo)
    {
        const labelList& idx = sendIndex[proci];
        scalarList& buf = send[proci];
        buf.setSize(particleWidth*idx.size());
        label j = 0;
        for (const label i : idx)
        {
            buf[j++] = owned.id[i];
            for (label c = 0; c < 3; ++c)
            {
                buf[j++] = owned.x[3*i + c];
            }
            for (label c = 0; c < 3; ++c)
            {
                buf[j++] = owned.v[3*i + c];
            }
            buf[j++] = 2*owned.radius[i];
            buf[j++] = owned.mass[i];
        }
    }
    exchangeBuffers(sendTo, send, recvFrom, recv, false);

    label n = 0;
    hostedStart_.setSize(recvFrom.size());
    hostedSize_.setSize(recvFrom.size());
    forAll(recvFrom, k)
    {
        hostedStart_[k] = n;
        hostedSize_[k] = recv[recvFrom[k]].size()/particleWidth;
        n += hostedSize_[k];
    }
    hosted.setSize(n);
    forAll(recvFrom, k)
    {
        const scalarList& buf = recv[recvFrom[k]];
        label j = 0;
        for (label p = hostedStart_[k]; p < hostedStart_[k] + hostedSize_[k]; ++p)
        {
            hosted.id[p] = label(buf[j++]);
            for (direction c = 0; c < 3; ++c)
            {
                hosted.x[p][c] = buf[j++];
            }
            for (direction c = 0; c < 3; ++c)
            {
                hosted.v[p][c] = buf[j++];
            }
            hosted.d[p] = buf[j++];
            hosted.m[p] = buf[j++];
        }
    }

    sentIndex_ = std::move(sendIndex);
    sendTo_ = sendTo;
    recvFrom_ = recvFrom;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::routingModel::reply
(
    const hostedParticles& hosted,
    const particleForces& hostForces,
    particleForces& ownedForces,
    boolList& found
) const
{
    const label nProcs = Pstream::nProcs();

    // Back to the ranks the particles came from, in the order they came
    List<scalarList> send(nProcs), recv(nProcs);
    forAll(recvFrom_, k)
    {
        scalarList& buf = send[recvFrom_[k]];
        buf.setSize(replyWidth*hostedSize_[k]);
        label j = 0;
        for (label p = hostedStart_[k]; p < hostedStart_[k] + hostedSize_[k]; ++p)
        {
            buf[j++] = hosted.cell[p] >= 0 ? 1 : 0;
            buf[j++] = hostForces.K[p];
            for (direction c = 0; c < 3; ++c)
            {
                buf[j++] = hostForces.uf[p][c];
            }
            for (direction c = 0; c < 3; ++c)
            {
                buf[j++] = hostForces.fExplicit[p][c];
            }
        }
    }
    for (const label proci : sendTo_)
    {
        recv[proci].setSize(replyWidth*sentIndex_[proci].size());
    }
    exchangeBuffers(recvFrom_, send, sendTo_, recv, true);

    // A centre on a face shared by two ranks' cells: the first rank wins
    found = false;
    for (const label proci : sendTo_)
    {
        const scalarList& buf = recv[proci];
        const labelList& idx = sentIndex_[proci];
        forAll(idx, k)
        {
            const label i = idx[k];
            const label j = replyWidth*k;
            if (buf[j] == 0 || found[i])
            {
                continue;
            }
            found[i] = true;
            ownedForces.K[i] = buf[j + 1];
            for (direction c = 0; c < 3; ++c)
            {
                ownedForces.uf[i][c] = buf[j + 2 + c];
                ownedForces.fExplicit[i][c] = buf[j + 5 + c];
            }
        }
    }
}
