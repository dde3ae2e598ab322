/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cfdDemCoupling

Description
    The data exchange between the air (this OpenFOAM run) and the particles
    (LIGGGHTS in the same process), once per coupling (CFD) step, as a
    sequence of run-time selectable models (constant/couplingProperties):

    1. routing: the owned particles of every rank go to the rank(s) whose
       sub-mesh may hold them (routingModel: rankBoxes | allRanks);
    2. locate: each host finds the cell of each centre (locateModel: walk |
       search); the rank whose cell holds it hosts the particle;
    3. void fraction: the hosts deposit the particle volumes
       (voidFractionModel: centre), the smoothingModel spreads them,
       voidFraction = max(1 - solid fraction, minVoidFraction) (bound hits
       counted and reported);
    4. forces: the host interpolates the air velocity to the particle and
       evaluates the dragModel, F_i = K_i (u_f - v_i), and the explicit
       forceModels (pressureGradient); routing returns K_i, u_f and the
       explicit force to the owner, for LIGGGHTS "fix cfd/inprocess";
    5. momentum source: the hosts deposit K_i and F_i like the volume, spread
       them, and linearise the air's source for a semi-implicit solve:
          S_f = F_s + Ksl (U - U*),  U* the air velocity at the exchange,
       so the air takes exactly the momentum the particles get (the
       linearisation term vanishes as U -> U*);
    6. bookkeeping: sum_i F_i against the volume integral of F_s (must agree
       to round-off), particle relaxation times, particles outside the air
       mesh, alpha bound hits.

    Dictionary: constant/couplingProperties (see docs/coupling.md).

SourceFiles
    cfdDemCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef cfdDemCoupling_H
#define cfdDemCoupling_H

#include "volFields.H"
#include "PtrList.H"
#include "dragModel.H"
#include "smoothingModel.H"
#include "locateModel.H"
#include "voidFractionModel.H"
#include "forceModel.H"
#include "routingModel.H"
#include "liggghtsEngine.H"
#include "couplingProfile.H"

namespace Foam
{

class cfdDemCoupling
{
public:

    enum class couplingMode { twoWay, oneWay, frozenAir };

    static const Enum<couplingMode> couplingModeNames;

    //- Global diagnostics of the last exchange
    struct exchangeReport
    {
        label nParticles = 0;           // owned by LIGGGHTS, all ranks
        label nOutsideFluid = 0;        // centres in no fluid cell
        label nAlphaBoundCells = 0;     // cells clipped at minVoidFraction
        scalar minVoidFraction = 1;     // after clipping
        scalar minRelaxationTime = GREAT; // min m_i/K_i [s]
        scalar maxParticleSpeed = 0;    // [m/s]
        vector particleDrag = Zero;     // sum_i F_i [N]
        vector fluidDrag = Zero;        // integral of F_s [N]
        scalar momentumError = 0;       // |particleDrag - fluidDrag| / scale
    };

private:

    const fvMesh& mesh_;
    const dictionary& dict_;
    shotcrete::liggghtsEngine& dem_;

    couplingMode mode_;
    scalar rho_;
    scalar minVoidFraction_;

    // The models of the exchange

        autoPtr<routingModel> routingModel_;
        autoPtr<locateModel> locateModel_;
        autoPtr<voidFractionModel> voidFractionModel_;
        autoPtr<smoothingModel> smoothingModel_;
        autoPtr<dragModel> dragModel_;
        PtrList<forceModel> forceModels_;

    //- Fluid volume fraction (written as "voidFraction")
    volScalarField& voidFraction_;

    //- Implicit drag coefficient of the fluid equation, sum K/(rho V) [1/s]
    volScalarField Ksl_;

    //- Drag force density on the particles, smoothed [N/m3]
    volVectorField dragForceDensity_;

    //- Explicit part of the fluid momentum source, (Ksl U* - F_s/rho) [m/s2]
    volVectorField dragSource_;

    //- The particles this rank hosts in the current exchange
    hostedParticles hosted_;

    exchangeReport report_;
    scalar maxMomentumError_;
    label nAlphaBoundHits_;

    //- Where the time of the exchange goes
    couplingProfile& profile_;

    //- Largest particle diameter checked against the cells so far
    scalar checkedDiameter_;


    // Private Member Functions

        //- This rank's particles; refuses non-finite states
        shotcrete::localParticles ownedParticles() const;

        //- Refuse particles larger than the cells without enough smoothing
        //  (when a larger particle than before appears)
        void checkParticleSizes(const shotcrete::localParticles& owned);

        //- Void fraction from the hosted particles' volumes
        void updateVoidFraction();

        //- Drag and explicit forces of every hosted particle
        particleForces hostForces(const volVectorField& U);

        //- The air's momentum source from the hosted particles' drag
        void updateMomentumSource
        (
            const volVectorField& U,
            const particleForces& forces
        );

        //- No particle is in the air: no coupling forces, alpha = 1
        void setParticleFree(const label nLocal);

public:

    cfdDemCoupling
    (
        const fvMesh& mesh,
        const dictionary& couplingProperties,
        shotcrete::liggghtsEngine& dem,
        volScalarField& voidFraction,
        const scalar rho,
        const scalar mu,
        couplingProfile& profile
    );

    //- Exchange with the particles at the current state of both phases
    void exchange(const volVectorField& U);

    couplingMode mode() const { return mode_; }

    //- The smoothing model (its state goes into checkpoints)
    smoothingModel& smoothing() { return smoothingModel_.ref(); }

    //- Whether the air feels the particles
    bool twoWay() const { return mode_ == couplingMode::twoWay; }

    //- Implicit coefficient and explicit source of the fluid momentum
    //  equation (kinematic, per unit volume): + Ksl U == dragSource
    const volScalarField& Ksl() const { return Ksl_; }
    const volVectorField& dragSource() const { return dragSource_; }

    const exchangeReport& report() const { return report_; }
    scalar maxMomentumError() const { return maxMomentumError_; }
    label nAlphaBoundHits() const { return nAlphaBoundHits_; }
};

} // End namespace Foam

#endif
