/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::voidFractionModel

Description
    Run-time selectable deposit of particle quantities onto the cells: how a
    particle's volume (for the void fraction) and its drag coefficient and
    force (for the air's momentum source) are put on the mesh before the
    smoothing model spreads them. The same deposit serves all three, so the
    air takes the momentum where the solid volume sits.

    A model adds, for each located hosted particle i, value_i / V_cell to
    the cells it chooses, with weights that sum to one (the integral over
    the mesh is sum_i value_i exactly). centre puts everything in the cell
    of the centre; a divided model (CFDEM-style: the sphere's volume split
    among the cells it overlaps) or a kernel model fits the same interface.

    Dictionary (sub-dictionary "voidFraction" of constant/couplingProperties):
    \verbatim
    voidFraction
    {
        type        centre;
    }
    \endverbatim

SourceFiles
    voidFractionModel.C
    newVoidFractionModel.C

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModel_H
#define voidFractionModel_H

#include "fvMesh.H"
#include "runTimeSelectionTables.H"
#include "hostedParticles.H"

namespace Foam
{

class voidFractionModel
{
protected:

        const fvMesh& mesh_;

public:

    TypeName("voidFractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        voidFractionModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    voidFractionModel(const dictionary& dict, const fvMesh& mesh);

    static autoPtr<voidFractionModel> New
    (
        const dictionary& dict,
        const fvMesh& mesh
    );

    virtual ~voidFractionModel() = default;

    //- Add value[i]/V of every located hosted particle to density
    virtual void deposit
    (
        const hostedParticles& hosted,
        const scalarUList& value,
        scalarField& density
    ) const = 0;

    virtual void deposit
    (
        const hostedParticles& hosted,
        const UList<vector>& value,
        vectorField& density
    ) const = 0;
};

} // End namespace Foam

#endif
