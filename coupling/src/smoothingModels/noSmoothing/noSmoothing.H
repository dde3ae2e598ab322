/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::smoothingModels::noSmoothing

Description
    Leaves particle quantities in the cell holding the particle centre.
    Only sensible when cells are several particle diameters wide.

SourceFiles
    noSmoothing.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingModels_noSmoothing_H
#define smoothingModels_noSmoothing_H

#include "smoothingModel.H"

namespace Foam
{
namespace smoothingModels
{

class noSmoothing
:
    public smoothingModel
{
public:

    TypeName("none");

    noSmoothing(const dictionary& dict, const fvMesh& mesh);

    virtual scalar length() const { return 0; }
    virtual label smooth(volScalarField&) { return 0; }
    virtual label smooth(volVectorField&) { return 0; }
};

} // End namespace smoothingModels
} // End namespace Foam

#endif
