/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::voidFractionModels::centre

Description
    Everything a particle carries goes to the cell of its centre. With cells
    smaller than the particles the smoothing model must spread it (the
    coupling refuses such runs without smoothing); the deposit is first
    order in the cell size (a particle is moved to its cell centre).

    \verbatim
    voidFraction { type centre; }
    \endverbatim

SourceFiles
    centre.C

\*---------------------------------------------------------------------------*/

#ifndef voidFractionModels_centre_H
#define voidFractionModels_centre_H

#include "voidFractionModel.H"

namespace Foam
{
namespace voidFractionModels
{

class centre
:
    public voidFractionModel
{
        template<class Type>
        void depositAtCentres
        (
            const hostedParticles& hosted,
            const UList<Type>& value,
            Field<Type>& density
        ) const;

public:

    TypeName("centre");

    centre(const dictionary& dict, const fvMesh& mesh);

    virtual void deposit
    (
        const hostedParticles& hosted,
        const scalarUList& value,
        scalarField& density
    ) const;

    virtual void deposit
    (
        const hostedParticles& hosted,
        const UList<vector>& value,
        vectorField& density
    ) const;
};

} // End namespace voidFractionModels
} // End namespace Foam

#endif
