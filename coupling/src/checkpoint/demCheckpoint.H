/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    Foam::demCheckpoint

Description
    Checkpoints of the whole coupled state, and the resume from one.

    A checkpoint is written at every write time of the air (the time
    directory OpenFOAM writes), at a wall-clock interval, and when the run is
    asked to stop by SIGTERM or SIGUSR1 (on any rank: the request is reduced
    over all ranks at the start of each step). A stopping run goes on to its
    next write time if it gets there within stopGrace seconds of wall time,
    else it stops at the end of the step it is in: a checkpoint at a write
    time continues exactly as the run would have gone on (every write time is
    a checkpoint of the run that was not stopped too), one between write
    times continues equally well but not bit for bit (LIGGGHTS rebuilds its
    neighbour lists there, which changes the order of the force sums).
    Each checkpoint of time T is, in this order:
      1. <T>/ (OpenFOAM's time directory, fields and uniform/time);
      2. DEM/restart/<T>.restart, LIGGGHTS's restart file with the state of
         the project's styles (bond and event histories in the contact
         history, the events fix's file positions, insertion state and random
         streams, the cfd/inprocess coupling data), written as .part and
         renamed;
      3. <T>/uniform/smoothingState (on every rank, binary): the smoothing
         model's state (the initial guesses of its solves, on which the
         spread fields depend to the solver tolerance), its keys in 4.;
      4. <T>/uniform/couplingState (on every rank), written last: it names the
         DEM restart and holds what the air equations need from the step
         before T (its Courant number) and the origin of the write times.
    Only a time with all four is a checkpoint; a run killed in between
    resumes from the one before. The newest "kept" DEM restarts and
    smoothing states are kept (older time directories stay as results).

    A run resumes when it starts at a time T > 0 (controlDict startFrom
    latestTime): LIGGGHTS reads DEM/restart/<T>.restart (variables restart 1
    and restartFile for the DEM input), the void fraction of T is the old
    time level of the first step, the Courant number of the step before T
    sets the first coupling interval, the times of the air and of LIGGGHTS
    are the exact ones of the checkpoint (the directory name is rounded, and
    LIGGGHTS 3.8.0 keeps no time in its restart file), and the write times
    stay on the grid of the first run (OpenFOAM would count them from T).

    A run stopped by a signal exits with status 75 (EX_TEMPFAIL) after its
    checkpoint, without the DEM's closing commands, so nothing is renamed as
    complete.

    couplingProperties, all optional:
        checkpoint
        {
            wallClockInterval 3600;   // [s] between checkpoints, 0: off
            stopGrace         120;    // [s] to reach the next write time
            kept              2;      // newest DEM restarts kept
        }

SourceFiles
    demCheckpoint.C

\*---------------------------------------------------------------------------*/

#ifndef demCheckpoint_H
#define demCheckpoint_H

#include "Time.H"
#include "dictionary.H"
#include "liggghtsEngine.H"
#include "smoothingModel.H"

#include <string>
#include <utility>
#include <vector>

namespace Foam
{

class demCheckpoint
{
    Time& runTime_;
    shotcrete::liggghtsEngine& dem_;
    smoothingModel& smoothing_;
    const fileName restartDir_;
    const scalar endTime_;
    const scalar wallClockInterval_;
    const scalar stopGrace_;
    const label kept_;

    bool resumed_;
    scalar writeOrigin_;
    scalar resumedCourantNumber_;
    scalar resumedTime_;
    bool firstStep_;
    bool stopRequested_;
    bool stopNow_;
    scalar stopRequestClock_;
    scalar lastCheckpointClock_;

    //- A resumed run: the exact time of the checkpoint (its directory name
    //  is rounded), and OpenFOAM's write times on the grid of the first run
    void keepWriteGrid();

    //- Remove all but the newest kept_ DEM restart files and smoothing
    //  states (master)
    void pruneRestarts() const;

public:

    //- Exit status of a run stopped at a checkpoint (sysexits EX_TEMPFAIL)
    static const int stoppedStatus = 75;

    //- The LIGGGHTS variables for the run's start time ("restart" 0 or 1,
    //  "restartFile"); call before LIGGGHTS starts. A start time > 0 must be
    //  a complete checkpoint.
    static std::vector<std::pair<std::string, std::string>> demVariables
    (
        const Time& runTime
    );

    //- The DEM steps of the step before the run's start time when it resumes
    //  from a checkpoint (the coupling interval goes on from there), else -1
    static label demSteps(const Time& runTime);

    //- End a run stopped at a checkpoint: finalise MPI, exit with
    //  stoppedStatus (OpenFOAM's own exit always reports 0, and with another
    //  status it aborts MPI). LIGGGHTS must be gone already.
    [[noreturn]] static void exitStopped();

    //- Install the SIGTERM/SIGUSR1 handlers; a resumed run reads the
    //  smoothing model's state of the checkpoint
    demCheckpoint
    (
        Time& runTime,
        shotcrete::liggghtsEngine& dem,
        smoothingModel& smoothing,
        const dictionary& couplingProperties
    );

    //- Whether this run resumed from a checkpoint
    bool resumed() const { return resumed_; }

    //- The Courant number for the first coupling interval: the one of the
    //  step before the checkpoint when resumed, else the given one
    scalar courantNumber(const scalar fresh) const
    {
        return resumed_ ? resumedCourantNumber_ : fresh;
    }

    //- At the start of each step (before ++runTime): make this step the last
    //  one, written, if a stop was requested on any rank
    void beginStep();

    //- After runTime.write(): write the DEM restart and the coupling state
    //  if the air was written now (or the wall-clock interval is over)
    void write(const scalar courantNumber, const label demSteps);

    //- Whether the run stopped before its end time (on a signal)
    bool stoppedEarly() const;
};

} // End namespace Foam

#endif
