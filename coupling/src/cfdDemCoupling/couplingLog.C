/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "couplingLog.H"
#include "Pstream.H"
#include "OSspecific.H"

#include <cctype>

namespace
{

// Every part and solve of the profile, in the order of the log's columns
template<class Enumeration, class Action>
void forAllNames(const Foam::Enum<Enumeration>& names, const Action& action)
{
    for (Foam::label i = 0; i < names.size(); ++i)
    {
        action(Enumeration(i), names[Enumeration(i)]);
    }
}

// "voidFraction" -> "VoidFraction", for column names such as wallVoidFraction
Foam::word capitalised(const Foam::word& name)
{
    Foam::word w(name);
    w[0] = char(std::toupper(w[0]));
    return w;
}

} // End anonymous namespace


Foam::couplingLog::couplingLog(const fvMesh& mesh)
:
    mesh_(mesh),
    dir_(mesh.time().globalPath()/"postProcessing"/"cfdDemCoupling"),
    nSteps_(0),
    startLoad_(couplingProfile::loadAverage())
{
    if (Pstream::master())
    {
        mkDir(dir_/mesh.time().timeName());
        file_.reset(new OFstream(dir_/mesh.time().timeName()/"coupling.dat"));
        OFstream& os = file_();
        os  << "# time nParticles particleMass insertedMass nOutsideFluid"
            << " minVoidFraction nAlphaBoundCells minRelaxationTime"
            << " particleDragX particleDragY particleDragZ"
            << " fluidDragX fluidDragY fluidDragZ momentumError"
            << " demDragImpulseX demDragImpulseY demDragImpulseZ"
            << " maxParticleSpeed deltaT nDemSteps CoNum CoX CoY CoZ loadAverage";
        for (const char* kind : {"wall", "cpu"})
        {
            forAllNames
            (
                couplingProfile::partNames,
                [&](couplingProfile::part, const word& name)
                {
                    os << ' ' << kind << capitalised(name);
                }
            );
        }
        forAllNames
        (
            couplingProfile::solveNames,
            [&](couplingProfile::solve, const word& name)
            {
                os << " iter" << capitalised(name);
            }
        );
        os << nl;
    }
}


void Foam::couplingLog::write
(
    const scalar time,
    const cfdDemCoupling& coupling,
    const shotcrete::liggghtsEngine& dem,
    const double demImpulse[3],
    const label nDemSteps,
    const couplingProfile& profile,
    const scalar CoNum,
    const point& CoLocation
)
{
    typedef couplingProfile::part part;

    const cfdDemCoupling::exchangeReport& r = coupling.report();
    const scalar particleMass = returnReduce(scalar(dem.localMass()), sumOp<scalar>());
    const vector impulse
    (
        returnReduce
        (
            vector(demImpulse[0], demImpulse[1], demImpulse[2]),
            sumOp<vector>()
        )
    );
    ++nSteps_;

    const scalar exchange =
        profile.totalWall(part::locate) + profile.totalWall(part::voidFraction)
      + profile.totalWall(part::drag) + profile.totalWall(part::smoothing)
      + profile.totalWall(part::communication);
    const scalar cfd =
        profile.totalWall(part::UEqn) + profile.totalWall(part::pEqn)
      + profile.totalWall(part::turbulence) + profile.totalWall(part::cfdOther);

    Info<< "Coupling: " << r.nParticles << " particles ("
        << r.nOutsideFluid << " outside the air), min voidFraction "
        << r.minVoidFraction << " (" << r.nAlphaBoundCells
        << " cells at the bound), momentum error " << r.momentumError
        << nl << "Timing [s]: CFD " << cfd << ", DEM "
        << profile.totalWall(part::DEM) << ", exchange " << exchange
        << " (smoothing " << profile.totalWall(part::smoothing)
        << "), write " << profile.totalWall(part::write) << nl << endl;

    if (!Pstream::master())
    {
        return;
    }
    OFstream& os = file_();
    os.precision(12);
    os  << time << ' ' << r.nParticles << ' ' << particleMass << ' '
        << dem.insertedMass() << ' ' << r.nOutsideFluid << ' '
        << r.minVoidFraction << ' ' << r.nAlphaBoundCells << ' '
        << (r.minRelaxationTime < GREAT ? r.minRelaxationTime : -1) << ' '
        << r.particleDrag.x() << ' ' << r.particleDrag.y() << ' '
        << r.particleDrag.z() << ' '
        << r.fluidDrag.x() << ' ' << r.fluidDrag.y() << ' '
        << r.fluidDrag.z() << ' ' << r.momentumError << ' '
        << impulse.x() << ' ' << impulse.y() << ' ' << impulse.z() << ' '
        << r.maxParticleSpeed << ' ' << mesh_.time().deltaTValue() << ' ' << nDemSteps << ' ' << CoNum << ' '
        << CoLocation.x() << ' ' << CoLocation.y() << ' ' << CoLocation.z()
        << ' ' << couplingProfile::loadAverage();
    os.precision(6);
    forAllNames
    (
        couplingProfile::partNames,
        [&](part p, const word&) { os << ' ' << profile.stepWall(p); }
    );
    forAllNames
    (
        couplingProfile::partNames,
        [&](part p, const word&) { os << ' ' << profile.stepCpu(p); }
    );
    forAllNames
    (
        couplingProfile::solveNames,
        [&](couplingProfile::solve s, const word&)
        {
            os << ' ' << profile.stepIterations(s);
        }
    );
    os << nl;
    os.flush();
}


void Foam::couplingLog::writeSummary
(
    const cfdDemCoupling& coupling,
    const couplingProfile& profile,
    const label nParticles
) const
{
    typedef couplingProfile::part part;

    // Seconds per part of every rank (ranks wait for each other inside the
    // collective parts: the slowest rank sets the wall time)
    List<scalarList> wall(Pstream::nProcs()), cpu(Pstream::nProcs());
    wall[Pstream::myProcNo()].setSize(couplingProfile::nParts);
    cpu[Pstream::myProcNo()].setSize(couplingProfile::nParts);
    for (label i = 0; i < couplingProfile::nParts; ++i)
    {
        wall[Pstream::myProcNo()][i] = profile.totalWall(part(i));
        cpu[Pstream::myProcNo()][i] = profile.totalCpu(part(i));
    }
    Pstream::gatherList(wall);
    Pstream::gatherList(cpu);

    if (!Pstream::master())
    {
        return;
    }

    const auto writeParts = [&](Ostream& os, const scalarList& values)
    {
        os << '{';
        forAllNames
        (
            couplingProfile::partNames,
            [&](part p, const word& name)
            {
                os  << (label(p) ? ", " : "") << '"' << name << "\": "
                    << values[label(p)];
            }
        );
        os << '}';
    };

    const fileName tmp(dir_/"summary.json.part");
    {
        OFstream os(tmp);
        os.precision(12);
        os  << "{\n"
            << "  \"nSteps\": " << nSteps_ << ",\n"
            << "  \"nRanks\": " << Pstream::nProcs() << ",\n"
            << "  \"couplingMode\": \""
            << cfdDemCoupling::couplingModeNames[coupling.mode()] << "\",\n"
            << "  \"nParticlesEnd\": " << nParticles << ",\n"
            << "  \"maxMomentumError\": " << coupling.maxMomentumError() << ",\n"
            << "  \"alphaBoundHits\": " << coupling.nAlphaBoundHits() << ",\n"
            << "  \"loadAverage\": {\"start\": " << startLoad_ << ", \"end\": "
            << couplingProfile::loadAverage() << "},\n"
            << "  \"elapsedWallTime\": " << mesh_.time().elapsedClockTime()
            << ",\n  \"wallTime\": ";
        writeParts(os, wall[0]);
        os  << ",\n  \"cpuTime\": ";
        writeParts(os, cpu[0]);
        os  << ",\n  \"iterations\": {";
        forAllNames
        (
            couplingProfile::solveNames,
            [&](couplingProfile::solve s, const word& name)
            {
                os  << (label(s) ? ", " : "") << '"' << name << "\": "
                    << profile.totalIterations(s);
            }
        );
        os  << "},\n  \"wallTimePerRank\": [";
        forAll(wall, proci)
        {
            os << (proci ? ", " : "");
            writeParts(os, wall[proci]);
        }
        os  << "],\n  \"cpuTimePerRank\": [";
        forAll(cpu, proci)
        {
            os << (proci ? ", " : "");
            writeParts(os, cpu[proci]);
        }
        os  << "]\n}\n";
    }
    Foam::mv(tmp, dir_/"summary.json");
}
