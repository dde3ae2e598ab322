/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::smoothingModel

Description
    Run-time selectable spreading of particle quantities (solid volume,
    drag coefficients, drag forces) deposited in the cells that hold the
    particle centres over a length of a few particle diameters, so that the
    void fraction and the momentum source do not depend on cells being
    smaller than the particles.

    Every model must conserve the integral of what it spreads exactly (to
    round-off): the momentum given to the particles must equal the momentum
    taken from the air.

    Dictionary (sub-dictionary "smoothing" of constant/couplingProperties):
    \verbatim
    smoothing
    {
        type            diffusion;      // none | diffusion
        smoothingLength 0.024;          // [m] (diffusion)
    }
    \endverbatim

SourceFiles
    smoothingModel.C
    newSmoothingModel.C

\*---------------------------------------------------------------------------*/

#ifndef smoothingModel_H
#define smoothingModel_H

#include "volFields.H"
#include "autoPtr.H"
#include "HashTable.H"
#include "runTimeSelectionTables.H"

namespace Foam
{

class smoothingModel
{
protected:

        const fvMesh& mesh_;

public:

    TypeName("smoothingModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        smoothingModel,
        dictionary,
        (const dictionary& dict, const fvMesh& mesh),
        (dict, mesh)
    );

    smoothingModel(const dictionary& dict, const fvMesh& mesh);

    static autoPtr<smoothingModel> New
    (
        const dictionary& dict,
        const fvMesh& mesh
    );

    virtual ~smoothingModel() = default;

    //- Spreading length [m] (0 for none)
    virtual scalar length() const = 0;

    //- Spread a per-unit-volume cell field in place, conserving its
    //  integral; returns the linear-solver iterations it took
    //  (models may keep state between calls, e.g. initial guesses)
    virtual label smooth(volScalarField& field) = 0;
    virtual label smooth(volVectorField& field) = 0;

    //- The state kept between calls (e.g. the initial guesses of iterative
    //  solves), for a run resumed from a checkpoint to continue exactly;
    //  none by default
    virtual HashTable<scalarField> state() const { return {}; }
    virtual void setState(const HashTable<scalarField>& state) {}
};

} // End namespace Foam

#endif
