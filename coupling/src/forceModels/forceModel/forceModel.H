/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::forceModel

Description
    Run-time selectable explicit force of the air on a particle besides the
    drag (which dragModel gives, semi-implicitly): evaluated at the exchange
    from the air's state and held over the coupling step by LIGGGHTS. The
    reaction of an explicit force on the air is in the air's own equations
    (the pressure-gradient force is alpha grad(p) of model A), so these
    forces are not deposited.

    Dictionary (keyword "forces" of constant/couplingProperties, a list of
    model names, possibly empty):
    \verbatim
    forces      (pressureGradient);
    \endverbatim

SourceFiles
    forceModel.C
    newForceModel.C

\*---------------------------------------------------------------------------*/

#ifndef forceModel_H
#define forceModel_H

#include "fvMesh.H"
#include "runTimeSelectionTables.H"
#include "hostedParticles.H"

namespace Foam
{

class forceModel
{
protected:

        const fvMesh& mesh_;

        //- Air density [kg/m3]
        const scalar rho_;

public:

    TypeName("forceModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        forceModel,
        dictionary,
        (const dictionary& couplingDict, const fvMesh& mesh, const scalar rho),
        (couplingDict, mesh, rho)
    );

    forceModel(const dictionary& couplingDict, const fvMesh& mesh, const scalar rho);

    //- Select by name; couplingDict: constant/couplingProperties
    static autoPtr<forceModel> New
    (
        const word& modelType,
        const dictionary& couplingDict,
        const fvMesh& mesh,
        const scalar rho
    );

    virtual ~forceModel() = default;

    //- Whether this is the pressure-gradient (buoyancy) force, which drag
    //  laws of "model B" contain already
    virtual bool isPressureGradient() const { return false; }

    //- Add the force [N] on every located hosted particle, from the air's
    //  current state
    virtual void addForce
    (
        const hostedParticles& hosted,
        vectorField& force
    ) const = 0;
};

} // End namespace Foam

#endif
