/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::rankBoxIndex

Description
    A spatial index of the ranks' sub-mesh boxes: a uniform grid of bins over
    their union, about four bins per box, each listing the boxes that
    overlap it. Finding the boxes that hold a point costs one bin lookup and
    a test of the few boxes in that bin, whatever the number of ranks.

SourceFiles
    rankBoxIndex.C

\*---------------------------------------------------------------------------*/

#ifndef rankBoxIndex_H
#define rankBoxIndex_H

#include "treeBoundBoxList.H"
#include "DynamicList.H"

namespace Foam
{

class rankBoxIndex
{
    treeBoundBoxList boxes_;
    boundBox bounds_;
    FixedList<label, 3> nBins_;
    vector binSize_;
    List<labelList> bins_;

    //- Bin index along each direction of a point inside bounds_
    label bin(const point& x) const;

public:

    explicit rankBoxIndex(const treeBoundBoxList& boxes);

    //- Append the ranks whose box holds x
    void find(const point& x, DynamicList<label>& ranks) const;
};

} // End namespace Foam

#endif
