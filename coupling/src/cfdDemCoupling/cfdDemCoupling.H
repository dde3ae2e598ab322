/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::cfdDemCoupling

Description
    The data exchange between the air (this OpenFOAM run) and the particles
    (LIGGGHTS in the same process), once per coupling (CFD) step:

    1. the owned particles of every rank are routed to the fluid rank(s)
       whose sub-mesh bounding box holds them; the rank whose cell holds a
       particle centre hosts it (point-to-point exchange, no global arrays);
    2. the host deposits the particle volume in that cell; the selected
       smoothingModel spreads it; voidFraction = max(1 - solid fraction,
       minVoidFraction) (bound hits are counted and reported);
    3. the host interpolates the air velocity to the particle and evaluates
       the selected dragModel: F_i = K_i (u_f - v_i); the particle receives
       K_i, u_f and the explicit force (-V_p grad(p) - rho V_p g when the
       pressure-gradient force is on) through LIGGGHTS "fix cfd/inprocess";
    4. the host deposits K_i and F_i; after smoothing they give the fluid
       momentum source, linearised for a semi-implicit solve:
          S_f = F_s + Ksl (U - U*),  U* the air velocity at the exchange,
       so the fluid takes exactly the momentum the particles get (the
       linearisation term vanishes as U -> U*);
    5. bookkeeping: sum_i F_i against the volume integral of F_s (must agree
       to round-off), particle relaxation times, particles outside the
       fluid mesh, alpha bound hits.

    Dictionary: constant/couplingProperties (see docs/coupling.md).

SourceFiles
    cfdDemCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef cfdDemCoupling_H
#define cfdDemCoupling_H

#include "volFields.H"
#include "dragModel.H"
#include "smoothingModel.H"
#include "liggghtsEngine.H"
#include "treeBoundBox.H"
#include "Map.H"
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
    vector g_;
    bool pressureGradientForce_;
    scalar minVoidFraction_;

    autoPtr<dragModel> drag_;
    autoPtr<smoothingModel> smoothing_;

    //- Fluid volume fraction (written as "voidFraction")
    volScalarField& voidFraction_;

    //- Implicit drag coefficient of the fluid equation, sum K/(rho V) [1/s]
    volScalarField Ksl_;

    //- Drag force density on the particles, smoothed [N/m3]
    volVectorField dragForceDensity_;

    //- Explicit part of the fluid momentum source, (Ksl U* - F_s/rho) [m/s2]
    volVectorField dragSource_;

    //- Bounding boxes of all ranks' sub-meshes
    List<treeBoundBox> procBoxes_;

    //- Last cell of each hosted particle id (cheap check before searching)
    Map<label> cellHint_;

    exchangeReport report_;
    scalar maxMomentumError_;
    label nAlphaBoundHits_;

    //- Where the time of the exchange goes
    couplingProfile& profile_;

    //- Largest particle diameter checked against the cells so far
    scalar checkedDiameter_;

    label locate(const label id, const point& x);

    //- No particle is in the air: no coupling forces, alpha = 1
    void setParticleFree(const label nLocal);

    //- Refuse particles larger than the cells without enough smoothing
    void checkParticleSizes(const scalar maxDiameter) const;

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
    void exchange(const volVectorField& U, const volScalarField& p);

    couplingMode mode() const { return mode_; }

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
