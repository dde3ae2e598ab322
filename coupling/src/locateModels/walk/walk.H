/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::locateModels::walk

Description
    Walks from the particle's last cell to the cell of its centre: while the
    centre lies beyond one of the current cell's face planes, step across
    the face it lies furthest beyond. A particle moves a fraction of a cell
    per coupling step, so the walk is mostly zero or one step: a few face
    tests instead of an octree search. Where the walk meets a boundary or
    processor face (the centre left the mesh, went round the nozzle lip, or
    onto another rank), takes more than maxSteps steps (a cycle on a
    non-convex cell), or the particle has no last cell here (new, or from
    another rank), the octree search decides.

    The face-plane test is exact for convex cells with planar faces
    (tetrahedra, prisms of the nozzle O-grid); on a slightly warped face it
    may give a neighbour of the octree's cell for a centre within round-off
    of that face, which changes nothing the coupling computes beyond
    interpolation round-off.

    \verbatim
    locate { type walk; maxSteps 100; }
    \endverbatim

SourceFiles
    walk.C

\*---------------------------------------------------------------------------*/

#ifndef locateModels_walk_H
#define locateModels_walk_H

#include "locateModel.H"

namespace Foam
{
namespace locateModels
{

class walk
:
    public locateModel
{
        //- Longest walk before the octree search takes over
        const label maxSteps_;

public:

    TypeName("walk");

    walk(const dictionary& dict, const fvMesh& mesh);

    virtual label findCell(const point& x, const label lastCell) const;
};

} // End namespace locateModels
} // End namespace Foam

#endif
