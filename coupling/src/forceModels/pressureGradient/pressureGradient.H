/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::forceModels::pressureGradient

Description
    The pressure-gradient force of model A, -V_p grad(p_total), on each
    particle: with the air's kinematic p_rgh-form pressure p (the air's own
    weight dropped out of its equations),

        F = -V_p rho grad(p) - rho V_p g,

    the second term being the buoyancy. grad(p) is the cell gradient of the
    cell holding the centre (fvSchemes grad(p); cache it in fvSolution, the
    pressure correction computed the same gradient last).

    \verbatim
    forces      (pressureGradient);
    gravity     (0 -9.81 0);      // of constant/couplingProperties
    \endverbatim

SourceFiles
    pressureGradient.C

\*---------------------------------------------------------------------------*/

#ifndef forceModels_pressureGradient_H
#define forceModels_pressureGradient_H

#include "forceModel.H"
#include "volFields.H"

namespace Foam
{
namespace forceModels
{

class pressureGradient
:
    public forceModel
{
        //- Gravity [m/s2]
        const vector g_;

public:

    TypeName("pressureGradient");

    pressureGradient
    (
        const dictionary& couplingDict,
        const fvMesh& mesh,
        const scalar rho
    );

    virtual bool isPressureGradient() const { return true; }

    virtual void addForce
    (
        const hostedParticles& hosted,
        vectorField& force
    ) const;
};

} // End namespace forceModels
} // End namespace Foam

#endif
