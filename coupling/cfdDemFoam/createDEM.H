// The DEM side: LIGGGHTS in this process, driven by constant/couplingProperties.

IOdictionary couplingProperties
(
    IOobject
    (
        "couplingProperties",
        runTime.constant(),
        mesh,
        IOobject::MUST_READ_IF_MODIFIED,
        IOobject::NO_WRITE
    )
);

const fileName demInput(couplingProperties.get<fileName>("demInput").expand());
if (!isFile(demInput))
{
    FatalIOErrorInFunction(couplingProperties)
        << "demInput " << demInput << " does not exist" << exit(FatalIOError);
}

// OpenFOAM starts MPI only with -parallel; LIGGGHTS always needs it.
if (!Pstream::parRun())
{
    UPstream::initNull();
}

std::vector<std::pair<std::string, std::string>> demVariables;
{
    demVariables.emplace_back("caseDir", runTime.globalPath());
    // a run that starts from a checkpoint reads LIGGGHTS's restart of it
    for (const auto& var : demCheckpoint::demVariables(runTime))
    {
        demVariables.push_back(var);
    }
}

Info<< "Starting LIGGGHTS on " << demInput << nl << endl;
std::unique_ptr<shotcrete::liggghtsEngine> dem
(
    new shotcrete::liggghtsEngine
    (
        demInput,
        demVariables,
        runTime.globalPath()/"log.liggghts"
    )
);

// The CFD step must hold a whole number of DEM steps. With adjustTimeStep the
// solver picks that number each step from the Courant number (setCouplingDeltaT.H).
const scalar demDeltaT = dem->timeStep();
// (a run resumed from a checkpoint goes on with the DEM steps of the step before)
const label resumedDemSteps = demCheckpoint::demSteps(runTime);
label nDemSteps =
    resumedDemSteps > 0
  ? resumedDemSteps
  : label(std::lround(runTime.deltaTValue()/demDeltaT));
if
(
    resumedDemSteps < 0
 && (
        nDemSteps < 1
     || mag(nDemSteps*demDeltaT - runTime.deltaTValue())
      > 1e-9*runTime.deltaTValue()
    )
)
{
    FatalErrorInFunction
        << "CFD time step deltaT = " << runTime.deltaTValue()
        << " s is not a whole multiple of the DEM time step "
        << demDeltaT << " s (ratio "
        << runTime.deltaTValue()/demDeltaT << ")"
        << exit(FatalError);
}
const bool adjustTimeStep =
    runTime.controlDict().getOrDefault<Switch>("adjustTimeStep", false);
if
(
    adjustTimeStep
 && runTime.controlDict().get<word>("writeControl") == "adjustableRunTime"
)
{
    // The coupling interval lands on the write times in whole DEM steps
    // (setCouplingDeltaT.H): each write interval must be a whole number of them.
    const scalar interval = runTime.controlDict().get<scalar>("writeInterval");
    const scalar steps = interval/demDeltaT;
    if (mag(steps - std::round(steps)) > 1e-6*steps)
    {
        FatalIOErrorInFunction(runTime.controlDict())
            << "writeInterval " << interval << " s is not a whole multiple of the"
            << " DEM time step " << demDeltaT << " s (ratio " << steps << "): the"
            << " air would be written between DEM steps" << exit(FatalIOError);
    }
}
const scalar maxCo
(
    adjustTimeStep ? runTime.controlDict().get<scalar>("maxCo") : GREAT
);
const scalar maxDeltaT
(
    adjustTimeStep ? runTime.controlDict().get<scalar>("maxDeltaT") : GREAT
);
Info<< "DEM: " << dem->nGlobal() << " particles, time step "
    << demDeltaT << " s, " << nDemSteps << " DEM steps per CFD step"
    << (adjustTimeStep ? " (adjusted to maxCo)" : "")
    << nl << endl;

// Largest Courant number the fixed coupling interval may reach
const scalar maxCourant(couplingProperties.get<scalar>("maxCourant"));

autoPtr<particleTracks> tracks;
if (couplingProperties.found("particleTracks"))
{
    tracks.reset(new particleTracks(mesh, couplingProperties.subDict("particleTracks")));
    tracks->write(runTime.value(), dem->particles());
}
