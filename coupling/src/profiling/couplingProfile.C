/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "couplingProfile.H"
#include "solverPerformance.H"
#include "volFields.H"
#include "IFstream.H"

#include <chrono>
#include <ctime>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::couplingProfile::part>
Foam::couplingProfile::partNames
({
    { part::UEqn, "UEqn" },
    { part::pEqn, "pEqn" },
    { part::turbulence, "turbulence" },
    { part::cfdOther, "cfdOther" },
    { part::DEM, "DEM" },
    { part::locate, "locate" },
    { part::voidFraction, "voidFraction" },
    { part::drag, "drag" },
    { part::smoothing, "smoothing" },
    { part::communication, "communication" },
    { part::write, "write" },
});

const Foam::Enum<Foam::couplingProfile::solve>
Foam::couplingProfile::solveNames
({
    { solve::U, "U" },
    { solve::p, "p" },
    { solve::turbulence, "turbulence" },
    { solve::smoothing, "smoothing" },
});


// * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * * //

double Foam::couplingProfile::wallClock()
{
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}


double Foam::couplingProfile::cpuClock()
{
    timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9*double(t.tv_nsec);
}


void Foam::couplingProfile::charge()
{
    const double wall = wallClock();
    const double cpu = cpuClock();
    openWall_[label(current_)] += wall - lastWall_;
    openCpu_[label(current_)] += cpu - lastCpu_;
    lastWall_ = wall;
    lastCpu_ = cpu;
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::couplingProfile::couplingProfile()
:
    current_(part::cfdOther),
    lastWall_(wallClock()),
    lastCpu_(cpuClock()),
    openWall_(0.0),
    openCpu_(0.0),
    stepWall_(0.0),
    stepCpu_(0.0),
    totalWall_(0.0),
    totalCpu_(0.0),
    stepIterations_(0),
    totalIterations_(0),
    openIterations_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::couplingProfile::part Foam::couplingProfile::enter(const part p)
{
    charge();
    const part previous = current_;
    current_ = p;
    return previous;
}


void Foam::couplingProfile::addIterations(const solve s, const label n)
{
    openIterations_[label(s)] += n;
}


void Foam::couplingProfile::addMeshIterations(const fvMesh& mesh)
{
    const dictionary& perf = mesh.solverPerformanceDict();
    for (const entry& e : perf)
    {
        const word& name = e.keyword();
        label n = 0;
        if (mesh.foundObject<volVectorField>(name))
        {
            for (const SolverPerformance<vector>& sp : List<SolverPerformance<vector>>(e.stream()))
            {
                n += cmptSum(sp.nIterations());
            }
        }
        else if (mesh.foundObject<volScalarField>(name))
        {
            for (const solverPerformance& sp : List<solverPerformance>(e.stream()))
            {
                n += sp.nIterations();
            }
        }
        else
        {
            continue;   // a temporary solved within the step (counted by its owner)
        }
        const solve s =
            name == "U" ? solve::U : name == "p" ? solve::p : solve::turbulence;
        openIterations_[label(s)] += n;
    }
}


void Foam::couplingProfile::endStep()
{
    charge();
    stepWall_ = openWall_;
    stepCpu_ = openCpu_;
    stepIterations_ = openIterations_;
    for (label i = 0; i < nParts; ++i)
    {
        totalWall_[i] += openWall_[i];
        totalCpu_[i] += openCpu_[i];
    }
    forAll(openIterations_, i)
    {
        totalIterations_[i] += openIterations_[i];
    }
    openWall_ = 0.0;
    openCpu_ = 0.0;
    openIterations_ = 0;
}


Foam::scalar Foam::couplingProfile::loadAverage()
{
    IFstream is("/proc/loadavg");
    scalar load = -1;
    if (is.good())
    {
        is >> load;
    }
    return load;
}


// ************************************************************************* //
