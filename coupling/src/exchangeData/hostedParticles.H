/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::hostedParticles

Description
    The particles one rank hosts in an exchange: those the routing sent it
    because its sub-mesh may hold their centres, from every rank that owns
    particles (LIGGGHTS decomposes space on its own grid, not along
    OpenFOAM's sub-meshes). The locate model sets the cell of each centre
    (-1: not in this rank's mesh); the host of a particle is the rank whose
    cell holds it.

\*---------------------------------------------------------------------------*/

#ifndef hostedParticles_H
#define hostedParticles_H

#include "labelList.H"
#include "pointField.H"
#include "scalarField.H"

namespace Foam
{

struct hostedParticles
{
    labelList id;           // LIGGGHTS atom tag (global, stable)
    pointField x;           // centre [m]
    vectorField v;          // velocity [m/s]
    scalarField d;          // physical diameter [m]
    scalarField m;          // mass [kg]
    labelList cell;         // cell holding the centre, -1 if none here

    label size() const { return id.size(); }

    //- n particles, none located
    void setSize(const label n)
    {
        id.setSize(n);
        x.setSize(n);
        v.setSize(n);
        d.setSize(n);
        m.setSize(n);
        cell.setSize(n);
        cell = -1;
    }
};

} // End namespace Foam

#endif
