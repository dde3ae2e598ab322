/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::particleForces

Description
    What the host of a particle returns to its owner, per particle: the drag
    coefficient K [kg/s] (drag = K (u_f - v)), the air velocity at the
    particle u_f [m/s] and the explicit force [N] of the force models
    (e.g. the pressure-gradient force). LIGGGHTS "fix cfd/inprocess" applies
    them over the coupling step.

\*---------------------------------------------------------------------------*/

#ifndef particleForces_H
#define particleForces_H

#include "scalarField.H"
#include "vectorField.H"

namespace Foam
{

struct particleForces
{
    scalarField K;
    vectorField uf;
    vectorField fExplicit;

    label size() const { return K.size(); }

    //- n particles, all zero
    void setSize(const label n)
    {
        K.setSize(n);
        uf.setSize(n);
        fExplicit.setSize(n);
        K = 0;
        uf = Zero;
        fExplicit = Zero;
    }
};

} // End namespace Foam

#endif
