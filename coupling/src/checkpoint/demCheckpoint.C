/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demCheckpoint.H"
#include "IOdictionary.H"
#include "IOList.H"
#include "OSspecific.H"
#include "Pstream.H"
#include "Tuple2.H"

#include <mpi.h>
#include <signal.h>

#include <cstdlib>

namespace Foam
{
    defineTemplateTypeNameAndDebugWithName
    (
        IOList<scalarField>, "scalarFieldList", 0
    );
}

namespace
{

// The last of SIGTERM / SIGUSR1 received (0: none); only set by the handler.
volatile sig_atomic_t stopSignal = 0;

extern "C" void requestStop(int signum)
{
    stopSignal = signum;
}

const Foam::word stateName("couplingState");
const Foam::word smoothingStateName("smoothingState");

// OpenFOAM counts write times from the start time of each run (Time.C,
// operator++ and adjustDeltaT). A pointer to the protected members, formed
// in a derived class, is an ordinary pointer to member of Time.
struct timeAccess : public Foam::Time
{
    static Foam::scalar Foam::Time::* startTimeMember() { return &timeAccess::startTime_; }
    static Foam::label Foam::TimeState::* writeTimeIndexMember()
    {
        return &timeAccess::writeTimeIndex_;
    }
};

Foam::IOobject stateObject
(
    const Foam::Time& runTime,
    Foam::IOobject::readOption r,
    const Foam::word& name = stateName
)
{
    return Foam::IOobject
    (
        name, runTime.timeName(), "uniform", runTime, r, Foam::IOobject::NO_WRITE, false
    );
}

} // End anonymous namespace


std::vector<std::pair<std::string, std::string>> Foam::demCheckpoint::demVariables
(
    const Time& runTime
)
{
    if (runTime.value() <= 0)
    {
        return {{"restart", "0"}, {"restartFile", "none"}};
    }
    IOobject io(stateObject(runTime, IOobject::MUST_READ));
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        FatalErrorInFunction
            << "The run starts at t = " << runTime.timeName() << " s, which is not a"
            << " complete checkpoint (no " << runTime.timeName()
            << "/uniform/couplingState: the run that wrote it was stopped while"
            << " writing). ./Allrun resumes from the latest complete checkpoint;"
            << " ./Allrun -fresh starts over." << exit(FatalError);
    }
    IOdictionary state(io);
    const label nProcs = state.get<label>("nProcs");
    if (nProcs != Pstream::nProcs())
    {
        FatalIOErrorInFunction(state)
            << "The checkpoint at t = " << runTime.timeName() << " s was written by "
            << nProcs << " ranks, this run has " << Pstream::nProcs()
            << ": resume with the same number of ranks (./Allrun -np " << nProcs
            << "), or start over with ./Allrun -fresh." << exit(FatalIOError);
    }
    const fileName file
    (
        runTime.globalPath()/"DEM"/"restart"/state.get<fileName>("demRestart")
    );
    if (!isFile(file))
    {
        FatalIOErrorInFunction(state)
            << "The DEM restart " << file << " of the checkpoint at t = "
            << runTime.timeName() << " s is missing (only the newest "
            << "checkpoints are kept)." << exit(FatalIOError);
    }
    return {{"restart", "1"}, {"restartFile", file}};
}


Foam::label Foam::demCheckpoint::demSteps(const Time& runTime)
{
    if (runTime.value() <= 0)
    {
        return -1;
    }
    IOdictionary state(stateObject(runTime, IOobject::MUST_READ));
    return state.get<label>("demSteps");
}


void Foam::demCheckpoint::exitStopped()
{
    int initialised = 0;
    int finalised = 0;
    MPI_Initialized(&initialised);
    MPI_Finalized(&finalised);
    if (initialised && !finalised)
    {
        MPI_Finalize();
    }
    std::exit(stoppedStatus);
}


Foam::demCheckpoint::demCheckpoint
(
    Time& runTime,
    shotcrete::liggghtsEngine& dem,
    smoothingModel& smoothing,
    const dictionary& couplingProperties
)
:
    runTime_(runTime),
    dem_(dem),
    smoothing_(smoothing),
    restartDir_(runTime.globalPath()/"DEM"/"restart"),
    endTime_(runTime.endTime().value()),
    wallClockInterval_
    (
        couplingProperties.subOrEmptyDict("checkpoint")
            .getOrDefault<scalar>("wallClockInterval", 3600)
    ),
    stopGrace_
    (
        couplingProperties.subOrEmptyDict("checkpoint").getOrDefault<scalar>("stopGrace", 120)
    ),
    kept_
    (
        couplingProperties.subOrEmptyDict("checkpoint").getOrDefault<label>("kept", 2)
    ),
    resumed_(runTime.value() > 0),
    writeOrigin_(runTime.value()),
    resumedCourantNumber_(0),
    resumedTime_(0),
    firstStep_(true),
    stopRequested_(false),
    stopNow_(false),
    stopRequestClock_(0),
    lastCheckpointClock_(0)
{
    if (wallClockInterval_ < 0 || stopGrace_ < 0 || kept_ < 1)
    {
        FatalIOErrorInFunction(couplingProperties)
            << "checkpoint { wallClockInterval " << wallClockInterval_ << "; stopGrace "
            << stopGrace_ << "; kept " << kept_ << "; } must have wallClockInterval >= 0"
            << " (0: off), stopGrace >= 0 and kept >= 1" << exit(FatalIOError);
    }
    if (resumed_)
    {
        IOdictionary state(stateObject(runTime, IOobject::MUST_READ));
        writeOrigin_ = state.get<scalar>("writeOrigin");
        resumedCourantNumber_ = state.get<scalar>("courantNumber");
        resumedTime_ = state.get<scalar>("time");
        if (scalar(dem.step()) != state.get<scalar>("demStep"))
        {
            FatalIOErrorInFunction(state)
                << "The DEM restart is at step " << dem.step() << ", the checkpoint"
                << " at step " << state.get<scalar>("demStep") << exit(FatalIOError);
        }
        dem.setTime(state.get<scalar>("demTime"));
        const wordList keys(state.get<wordList>("smoothingKeys"));
        const IOList<scalarField> values
        (
            stateObject(runTime, IOobject::MUST_READ, smoothingStateName)
        );
        HashTable<scalarField> smoothingState;
        forAll(keys, i)
        {
            smoothingState.set(keys[i], values[i]);
        }
        smoothing_.setState(smoothingState);
        Info<< "Resuming from the checkpoint at t = " << runTime.timeName()
            << " s (DEM step " << dem.step() << ", " << dem.nGlobal()
            << " particles)" << nl << endl;
    }

    struct sigaction action;
    action.sa_handler = requestStop;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGUSR1, &action, nullptr);
}


void Foam::demCheckpoint::keepWriteGrid()
{
    if (!resumed_)
    {
        return;
    }
    // the time exactly (the directory name has timePrecision digits)
    runTime_.setTime(resumedTime_, runTime_.timeIndex());
    // As after the step that ended at the checkpoint in the first run.
    const scalar interval = runTime_.controlDict().get<scalar>("writeInterval");
    runTime_.*timeAccess::startTimeMember() = writeOrigin_;
    runTime_.*timeAccess::writeTimeIndexMember() = label
    (
        (runTime_.value() - writeOrigin_ + 0.5*runTime_.deltaTValue())/interval
    );
}


void Foam::demCheckpoint::beginStep()
{
    if (firstStep_)
    {
        keepWriteGrid();
        firstStep_ = false;
    }
    if (stopNow_)
    {
        return;
    }
    if (!stopRequested_)
    {
        label signum = stopSignal;
        reduce(signum, maxOp<label>());
        if (!signum)
        {
            return;
        }
        stopRequested_ = true;
        stopRequestClock_ = runTime_.elapsedClockTime();
        Info<< "Stop requested (signal " << signum << "): a checkpoint at the next"
            << " write time if reached within " << stopGrace_ << " s, else at the"
            << " end of the step then" << nl << endl;
        runTime_.stopAt(Time::saNextWrite);
    }
    bool late = runTime_.elapsedClockTime() - stopRequestClock_ >= stopGrace_;
    reduce(late, orOp<bool>());
    if (late)
    {
        stopNow_ = true;
        Info<< "Stopping now: this step is the last, then a checkpoint" << nl << endl;
        runTime_.stopAt(Time::saWriteNow);
    }
}


void Foam::demCheckpoint::write(const scalar courantNumber, const label demSteps)
{
    if (!runTime_.writeTime() && wallClockInterval_ > 0)
    {
        bool due =
            runTime_.elapsedClockTime() - lastCheckpointClock_ >= wallClockInterval_;
        reduce(due, orOp<bool>());
        if (due)
        {
            runTime_.writeNow();
        }
    }
    if (!runTime_.writeTime())
    {
        return;
    }
    const word name(runTime_.timeName() + ".restart");
    if (Pstream::master())
    {
        mkDir(restartDir_);
    }
    dem_.writeRestart(restartDir_/name + ".part");
    if (Pstream::master())
    {
        Foam::mv(restartDir_/name + ".part", restartDir_/name);
        pruneRestarts();
    }
    // every rank's state only after the restart is in place
    label synchronise = 0;
    reduce(synchronise, sumOp<label>());

    // The smoothing model's state, exact (binary; its keys in the state)
    const HashTable<scalarField> smoothingState(smoothing_.state());
    const wordList smoothingKeys(smoothingState.sortedToc());
    IOList<scalarField> smoothingValues
    (
        stateObject(runTime_, IOobject::NO_READ, smoothingStateName),
        smoothingKeys.size()
    );
    forAll(smoothingKeys, i)
    {
        smoothingValues[i] = smoothingState[smoothingKeys[i]];
    }
    smoothingValues.writeObject
    (
        IOstream::BINARY, IOstream::currentVersion, IOstream::UNCOMPRESSED, true
    );

    // Exact doubles: the resumed run continues with these values, not their
    // writePrecision-digit prints (uniform/time again, with its deltaT).
    const unsigned int precision = IOstream::defaultPrecision(17);
    runTime_.writeTimeDict();
    IOdictionary state(stateObject(runTime_, IOobject::NO_READ));
    state.add("time", runTime_.value());
    state.add("demRestart", string(name));  // quoted: 0.01.restart is no number
    state.add("demStep", scalar(dem_.step()));
    state.add("demTime", dem_.time());
    state.add("nParticles", label(dem_.nGlobal()));
    state.add("courantNumber", courantNumber);
    state.add("demSteps", demSteps);
    state.add("writeOrigin", writeOrigin_);
    state.add("nProcs", Pstream::nProcs());
    state.add("smoothingKeys", smoothingKeys);
    state.add("complete", word("yes"));
    state.regIOobject::writeObject
    (
        IOstream::ASCII, IOstream::currentVersion, IOstream::UNCOMPRESSED, true
    );
    IOstream::defaultPrecision(precision);
    lastCheckpointClock_ = runTime_.elapsedClockTime();
    Info<< "Checkpoint at t = " << runTime_.timeName() << " s: DEM restart "
        << name << nl << endl;
}


void Foam::demCheckpoint::pruneRestarts() const
{
    fileNameList files(readDir(restartDir_, fileName::FILE));
    List<Tuple2<scalar, fileName>> restarts;
    for (const fileName& f : files)
    {
        scalar t;
        if (f.hasExt("restart") && readScalar(f.lessExt(), t))
        {
            restarts.append(Tuple2<scalar, fileName>(t, f));
        }
    }
    Foam::sort(restarts);
    for (label i = 0; i < restarts.size() - kept_; ++i)
    {
        Foam::rm(restartDir_/restarts[i].second());
        // and its smoothing state (the time directory stays as a result)
        const fileName stateFile
        (
            restarts[i].second().lessExt()/"uniform"/smoothingStateName
        );
        Foam::rm(runTime_.globalPath()/stateFile);
        for (label proc = 0; proc < Pstream::nProcs(); ++proc)
        {
            Foam::rm
            (
                runTime_.globalPath()/("processor" + Foam::name(proc))/stateFile
            );
        }
    }
}


bool Foam::demCheckpoint::stoppedEarly() const
{
    return runTime_.value() < endTime_ - 0.5*runTime_.deltaTValue();
}


// ************************************************************************* //
