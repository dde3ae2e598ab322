/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::couplingLog

Description
    Per-step coupling diagnostics and the run summary (master rank only):

    postProcessing/cfdDemCoupling/<startTime>/coupling.dat, one line per CFD
    step, whitespace-separated, header line starting with '#':
        time nParticles particleMass insertedMass nOutsideFluid
        minVoidFraction nAlphaBoundCells minRelaxationTime
        particleDragX Y Z fluidDragX Y Z momentumError
        demDragImpulseX Y Z maxParticleSpeed
        deltaT nDemSteps CoNum CoX CoY CoZ loadAverage
        wall<Part> ... cpu<Part> ... iter<Solve> ...
    (forces [N], impulse [N s] over the step; maxParticleSpeed [m/s] the
    fastest particle at the exchange; CoX Y Z the centre of the cell
    that sets CoNum; loadAverage the machine's 1-minute load; wall and cpu
    the seconds of this step in each part of couplingProfile (UEqn pEqn
    turbulence cfdOther DEM locate voidFraction drag smoothing communication
    write), on the master rank; iter the linear-solver iterations of the step
    (U p turbulence smoothing)).

    postProcessing/cfdDemCoupling/summary.json at the end of the run (written
    to a temporary name and renamed): totals of the same quantities, the
    wall and cpu seconds per part of every rank.

SourceFiles
    couplingLog.C

\*---------------------------------------------------------------------------*/

#ifndef couplingLog_H
#define couplingLog_H

#include "fvMesh.H"
#include "OFstream.H"
#include "cfdDemCoupling.H"
#include "couplingProfile.H"

namespace Foam
{

class couplingLog
{
    const fvMesh& mesh_;
    fileName dir_;
    autoPtr<OFstream> file_;
    label nSteps_;
    scalar startLoad_;

public:

    explicit couplingLog(const fvMesh& mesh);

    //- Append the line of the step just done (profile: its endStep() ran)
    void write
    (
        const scalar time,
        const cfdDemCoupling& coupling,
        const shotcrete::liggghtsEngine& dem,
        const double demImpulse[3],
        const label nDemSteps,
        const couplingProfile& profile,
        const scalar CoNum,
        const point& CoLocation
    );

    //- Write summary.json (collective: every rank must call it)
    void writeSummary
    (
        const cfdDemCoupling& coupling,
        const couplingProfile& profile,
        const label nParticles
    ) const;
};

} // End namespace Foam

#endif
