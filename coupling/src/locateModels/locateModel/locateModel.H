/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::locateModel

Description
    Run-time selectable search for the cell of this rank's mesh that holds
    each hosted particle's centre (-1 where none does). Models may remember
    each particle's last cell (by its LIGGGHTS id) to start from.

    Dictionary (sub-dictionary "locate" of constant/couplingProperties):
    \verbatim
    locate
    {
        type        walk;       // walk | search
    }
    \endverbatim

SourceFiles
    locateModel.C
    newLocateModel.C

\*---------------------------------------------------------------------------*/

#ifndef locateModel_H
#define locateModel_H

#include "fvMesh.H"
#include "Map.H"
#include "runTimeSelectionTables.H"
#include "hostedParticles.H"

namespace Foam
{

class locateModel
{
protected:

        const fvMesh& mesh_;

        //- Cell of each particle id at the last call
        Map<label> lastCell_;

        //- The cell of x by an octree search of the whole sub-mesh (-1: none)
        label octreeSearch(const point& x) const;

public:

    TypeName("locateModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        locateModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    locateModel(const dictionary& dict, const fvMesh& mesh);

    static autoPtr<locateModel> New
    (
        const dictionary& dict,
        const fvMesh& mesh
    );

    virtual ~locateModel() = default;

    //- The cell of x, starting from the particle's last cell (or -1)
    virtual label findCell(const point& x, const label lastCell) const = 0;

    //- Set hosted.cell for every hosted particle; remember the cells
    void locate(hostedParticles& hosted);
};

} // End namespace Foam

#endif
