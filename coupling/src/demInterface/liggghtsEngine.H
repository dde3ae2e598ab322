/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later

Class
    shotcrete::liggghtsEngine

Description
    The project's LIGGGHTS, running in this process on the job's MPI world.

    Plain C++ on purpose: LIGGGHTS headers (MIN/MAX/FLERR macros, its own
    Vector types) must not meet OpenFOAM headers in one translation unit, so
    only liggghtsEngine.C includes them and this header includes neither.

SourceFiles
    liggghtsEngine.C

\*---------------------------------------------------------------------------*/

#ifndef shotcrete_liggghtsEngine_H
#define shotcrete_liggghtsEngine_H

#include <string>
#include <utility>
#include <vector>

namespace LAMMPS_NS { class LAMMPS; class FixCfdInprocess; }

namespace shotcrete
{

//- Particles owned by this rank (ghosts excluded), copied out of LIGGGHTS.
struct localParticles
{
    std::vector<int> id;            // LIGGGHTS atom tag (global, stable)
    std::vector<int> type;          // LIGGGHTS atom type
    std::vector<double> radius;     // physical radius [m]
    std::vector<double> mass;       // [kg]
    std::vector<double> x;          // positions, 3 per particle [m]
    std::vector<double> v;          // velocities, 3 per particle [m/s]
    std::size_t size() const { return id.size(); }
};

class liggghtsEngine
{
    LAMMPS_NS::LAMMPS* lmp_;

public:

    //- Start LIGGGHTS on MPI_COMM_WORLD and run the input script.
    //  variables: (name, value) pairs passed as "-var name value".
    //  MPI must already be initialised (serial OpenFOAM runs: UPstream::initNull).
    liggghtsEngine
    (
        const std::string& inputFile,
        const std::vector<std::pair<std::string, std::string>>& variables,
        const std::string& logFile
    );

    liggghtsEngine(const liggghtsEngine&) = delete;
    liggghtsEngine& operator=(const liggghtsEngine&) = delete;

    //- Must run before MPI is finalised (OpenFOAM's argList finalises it).
    ~liggghtsEngine();

    //- Execute one input-script command.
    void command(const std::string& line);

    //- Execute an input script (e.g. the closing commands of a run).
    void file(const std::string& inputFile);

    //- Advance nSteps DEM steps, without LIGGGHTS's set-up and timing output
    //  after the first call (and after a restart file was written).
    void run(long nSteps);

    //- Write a LIGGGHTS restart file (all ranks call it). It migrates atoms
    //  between ranks, so the next run() sets the system up again.
    void writeRestart(const std::string& file);

    //- DEM time step [s]
    double timeStep() const;

    //- Current DEM step number and time [s]
    long step() const;
    double time() const;

    //- Set the simulated time of the current step (a run read from a restart
    //  file: LIGGGHTS 3.8.0 does not keep its time in the file and counts it
    //  from the restart step)
    void setTime(double t);

    //- Number of particles in the whole run
    long nGlobal() const;

    //- This rank's sub-domain of the DEM box [m]
    void subdomain(double lo[3], double hi[3]) const;

    //- Neighbour-list skin [m]: owned particles may lie up to about this
    //  far outside the sub-domain before LIGGGHTS migrates them
    double skin() const;

    //- Copy this rank's owned particles
    localParticles particles() const;

    //- Mass inserted so far by all LIGGGHTS insertion fixes [kg] (global)
    double insertedMass() const;

    //- Mass of this rank's owned particles [kg]
    double localMass() const;

    //- Whether the input defines the project's "fix cfd/inprocess"
    bool hasCouplingFix() const { return couplingFix_ != nullptr; }

    //- Whether that fix freezes the drag over the coupling interval
    //  (explicit) instead of relaxing it semi-implicitly
    bool explicitDrag() const;

    //- Set the coupling data of the owned particles, in the order of the
    //  last particles() call (no DEM step may run in between):
    //  K [kg/s], fluid velocity at the particle (3 per particle), explicit
    //  force (3 per particle)
    void setCouplingData
    (
        const std::vector<double>& K,
        const std::vector<double>& uf,
        const std::vector<double>& fExplicit
    );

    //- Drag impulse given to this rank's particles since the last call
    //  [N s]; resets the sum
    void takeDragImpulse(double impulse[3]);

private:

    bool firstRun_;
    LAMMPS_NS::FixCfdInprocess* couplingFix_;
};

} // End namespace shotcrete

#endif
