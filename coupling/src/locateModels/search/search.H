/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::locateModels::search

Description
    The particle's last cell if it still holds the centre (tetrahedral
    decomposition test), otherwise an octree search of the sub-mesh
    (polyMesh::findCell): the reference, about 10 us per particle on the
    shotcrete scene.

    \verbatim
    locate { type search; }
    \endverbatim

SourceFiles
    search.C

\*---------------------------------------------------------------------------*/

#ifndef locateModels_search_H
#define locateModels_search_H

#include "locateModel.H"

namespace Foam
{
namespace locateModels
{

class search
:
    public locateModel
{
public:

    TypeName("search");

    search(const dictionary& dict, const fvMesh& mesh);

    virtual label findCell(const point& x, const label lastCell) const;
};

} // End namespace locateModels
} // End namespace Foam

#endif
