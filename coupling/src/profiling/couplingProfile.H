/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::couplingProfile

Description
    Where the time of a coupling step goes, on this rank: wall-clock and CPU
    (process) seconds per part, and the iterations of every linear solve.

    The solver and the coupling switch the current part (enter(), or a
    scoped section that restores the previous part when it ends); the clock
    always runs for exactly one part, so the parts of a step add up to the
    wall time of the step. Parts:

        UEqn pEqn turbulence cfdOther    the air (cfdOther: Courant number,
                                         interpolated void fraction, checks)
        DEM                              LIGGGHTS steps
        locate voidFraction drag         the exchange: cell search, deposit
                                         and clipping of the solid volume,
                                         interpolation and drag evaluation
        smoothing                        spreading solves of the exchange
        communication                    particle routing between ranks and
                                         the exchange's global reductions
        write                            field and function-object output

    Iterations per step: the sum, over all solves of the step and all vector
    components, of the linear solver's iterations, for U, p, the turbulence
    fields (every other field the mesh's solver performance dictionary holds:
    k and epsilon for k-epsilon) and the smoothing solves (addIterations).

SourceFiles
    couplingProfile.C

\*---------------------------------------------------------------------------*/

#ifndef couplingProfile_H
#define couplingProfile_H

#include "fvMesh.H"
#include "Enum.H"
#include "FixedList.H"

namespace Foam
{

class couplingProfile
{
public:

    enum class part
    {
        UEqn, pEqn, turbulence, cfdOther, DEM,
        locate, voidFraction, drag, smoothing, communication, write
    };

    static constexpr label nParts = 11;

    static const Enum<part> partNames;

    //- What the counted linear-solver iterations solved
    enum class solve { U, p, turbulence, smoothing };

    static const Enum<solve> solveNames;

    //- Switches to a part for the lifetime of the object, then back
    class section
    {
        couplingProfile& profile_;
        const part previous_;

    public:

        section(couplingProfile& profile, const part p)
        :
            profile_(profile),
            previous_(profile.enter(p))
        {}

        section(const section&) = delete;
        void operator=(const section&) = delete;

        ~section() { profile_.enter(previous_); }
    };

private:

    part current_;
    double lastWall_, lastCpu_;

    //- Seconds of the step under way, of the step closed last, of the run
    FixedList<double, nParts> openWall_, openCpu_;
    FixedList<double, nParts> stepWall_, stepCpu_;
    FixedList<double, nParts> totalWall_, totalCpu_;

    FixedList<label, 4> stepIterations_, totalIterations_, openIterations_;

    static double wallClock();
    static double cpuClock();

    void charge();

public:

    couplingProfile();

    //- Make p the current part; returns the part that was current
    part enter(const part p);

    //- Add linear-solver iterations of the current step
    void addIterations(const solve s, const label n);

    //- Add the iterations of the step's solves recorded by the mesh
    //  (fvMatrix::solve: U, p, k, epsilon, ...); call once per step, after
    //  the last solve
    void addMeshIterations(const fvMesh& mesh);

    //- Close the step: charge the running part, keep the step's figures
    //  for the log (step*), add them to the totals, start the next step
    void endStep();

    //- Figures of the step closed last [s]
    double stepWall(const part p) const { return stepWall_[label(p)]; }
    double stepCpu(const part p) const { return stepCpu_[label(p)]; }

    //- Sums over the run [s]
    double totalWall(const part p) const { return totalWall_[label(p)]; }
    double totalCpu(const part p) const { return totalCpu_[label(p)]; }

    //- Iterations of the step closed last, and over the run
    label stepIterations(const solve s) const { return stepIterations_[label(s)]; }
    label totalIterations(const solve s) const { return totalIterations_[label(s)]; }

    //- 1-minute load average of the machine (-1 where unknown)
    static scalar loadAverage();
};

} // End namespace Foam

#endif
