/*---------------------------------------------------------------------------*\
    shotcrete-cfd-dem: coupled CFD-DEM for wet-shotcrete spraying
    SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "liggghtsEngine.H"

#include <mpi.h>

#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

// LIGGGHTS headers only in this translation unit (see liggghtsEngine.H)
#include "lammps.h"
#include "atom.h"
#include "input.h"
#include "update.h"
#include "domain.h"
#include "neighbor.h"
#include "modify.h"
#include "fix.h"
#include "fix_cfd_inprocess.h"

namespace shotcrete
{

liggghtsEngine::liggghtsEngine
(
    const std::string& inputFile,
    const std::vector<std::pair<std::string, std::string>>& variables,
    const std::string& logFile
)
:
    lmp_(nullptr),
    firstRun_(true),
    couplingFix_(nullptr)
{
    int initialised = 0;
    MPI_Initialized(&initialised);
    if (!initialised)
    {
        throw std::runtime_error("liggghtsEngine: MPI is not initialised");
    }

    // Errors of a single rank (error->one) go to the screen only: send the
    // screen to a file beside the log rather than to "none".
    std::vector<std::string> args
    {
        "liggghts", "-log", logFile, "-screen", logFile + ".screen"
    };
    for (const auto& var : variables)
    {
        args.insert(args.end(), {"-var", var.first, var.second});
    }
    std::vector<char*> argv;
    for (auto& a : args)
    {
        argv.push_back(&a[0]);
    }

    lmp_ = new LAMMPS_NS::LAMMPS(static_cast<int>(argv.size()), argv.data(), MPI_COMM_WORLD);
    // LIGGGHTS aborts on errors without flushing: line buffering keeps the
    // error message.
    for (FILE* f : {lmp_->logfile, lmp_->screen})
    {
        if (f)
        {
            std::setvbuf(f, nullptr, _IOLBF, 0);
        }
    }
    lmp_->input->file(inputFile.c_str());

    LAMMPS_NS::Fix* fix = lmp_->modify->find_fix_style("cfd/inprocess", 0);
    couplingFix_ = static_cast<LAMMPS_NS::FixCfdInprocess*>(fix);

    // The set-up of the first run after a fix property/atom is created resets
    // that property of every particle (Modify::setup), unless it was read from
    // a restart, so the coupling data of the first exchange were wiped: the
    // particles felt no drag in the first CFD step while the air took its
    // reaction (2.9e-3 of the momentum of tests/test_coupling_momentum.py).
    // Then one set-up here, before any exchange.
    const int k = lmp_->modify->find_fix("cfdDragCoefficient");
    const LAMMPS_NS::Fix* K = k >= 0 ? lmp_->modify->fix[k] : nullptr;
    if (K && K->just_created && K->create_attribute && !K->recent_restart)
    {
        command("run 0 post no");
    }
}


liggghtsEngine::~liggghtsEngine()
{
    delete lmp_;
}


void liggghtsEngine::command(const std::string& line)
{
    lmp_->input->one(line.c_str());
}


void liggghtsEngine::file(const std::string& inputFile)
{
    lmp_->input->file(inputFile.c_str());
}


void liggghtsEngine::run(long nSteps)
{
    std::ostringstream cmd;
    // "pre no" skips the neighbour-list and set-up work that is only needed when
    // the system changed outside a run; the first run must do it.
    cmd << "run " << nSteps << (firstRun_ ? " pre yes" : " pre no") << " post no";
    command(cmd.str());
    firstRun_ = false;
}


void liggghtsEngine::writeRestart(const std::string& file)
{
    command("write_restart " + file);
    firstRun_ = true;
}


double liggghtsEngine::timeStep() const
{
    return lmp_->update->dt;
}


long liggghtsEngine::step() const
{
    return static_cast<long>(lmp_->update->ntimestep);
}


double liggghtsEngine::time() const
{
    return lmp_->update->get_cur_time();
}


void liggghtsEngine::setTime(double t)
{
    lmp_->update->atime = t;
    lmp_->update->atimestep = lmp_->update->ntimestep;
}


long liggghtsEngine::nGlobal() const
{
    return static_cast<long>(lmp_->atom->natoms);
}


void liggghtsEngine::subdomain(double lo[3], double hi[3]) const
{
    for (int c = 0; c < 3; ++c)
    {
        lo[c] = lmp_->domain->sublo[c];
        hi[c] = lmp_->domain->subhi[c];
    }
}


double liggghtsEngine::skin() const
{
    return lmp_->neighbor->skin;
}


localParticles liggghtsEngine::particles() const
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    const int n = atom.nlocal;

    localParticles p;
    p.id.assign(atom.tag, atom.tag + n);
    p.type.assign(atom.type, atom.type + n);
    p.radius.assign(atom.radius, atom.radius + n);
    p.mass.assign(atom.rmass, atom.rmass + n);
    p.x.reserve(3*n);
    p.v.reserve(3*n);
    // LIGGGHTS wraps a particle across a periodic boundary only when it
    // rebuilds its neighbour lists; in between, the centre may lie up to half
    // the skin outside the box, where the air mesh has no cell. The periodic
    // image inside the box is the one the mesh holds.
    const LAMMPS_NS::Domain& domain = *lmp_->domain;
    for (int i = 0; i < n; ++i)
    {
        for (int c = 0; c < 3; ++c)
        {
            double x = atom.x[i][c];
            if (domain.periodicity[c])
            {
                if (x < domain.boxlo[c])
                {
                    x += domain.prd[c];
                }
                else if (x >= domain.boxhi[c])
                {
                    x -= domain.prd[c];
                }
            }
            p.x.push_back(x);
        }
        p.v.insert(p.v.end(), atom.v[i], atom.v[i] + 3);
    }
    return p;
}

double liggghtsEngine::insertedMass() const
{
    double mass = 0;
    const LAMMPS_NS::Modify& modify = *lmp_->modify;
    for (int i = 0; i < modify.nfix; ++i)
    {
        // fix insert/* report (number, mass) inserted as their global vector
        if (std::strncmp(modify.fix[i]->style, "insert/", 7) == 0)
        {
            mass += modify.fix[i]->compute_vector(1);
        }
    }
    return mass;
}


double liggghtsEngine::localMass() const
{
    const LAMMPS_NS::Atom& atom = *lmp_->atom;
    double mass = 0;
    for (int i = 0; i < atom.nlocal; ++i)
    {
        mass += atom.rmass[i];
    }
    return mass;
}


bool liggghtsEngine::explicitDrag() const
{
    return
        couplingFix_
     && couplingFix_->dragScheme() == LAMMPS_NS::FixCfdInprocess::EXPLICIT;
}


void liggghtsEngine::setCouplingData
(
    const std::vector<double>& K,
    const std::vector<double>& uf,
    const std::vector<double>& fExplicit
)
{
    if (!couplingFix_)
    {
        throw std::runtime_error
        (
            "liggghtsEngine: the DEM input has no 'fix ... cfd/inprocess'"
        );
    }
    const std::size_t n = static_cast<std::size_t>(lmp_->atom->nlocal);
    if (K.size() != n || uf.size() != 3*n || fExplicit.size() != 3*n)
    {
        throw std::runtime_error
        (
            "liggghtsEngine::setCouplingData: sizes do not match the "
            "owned particles (a DEM step ran since particles()?)"
        );
    }
    for (std::size_t i = 0; i < n; ++i)
    {
        couplingFix_->setParticle(static_cast<int>(i), K[i], &uf[3*i], &fExplicit[3*i]);
    }
}


void liggghtsEngine::takeDragImpulse(double impulse[3])
{
    const double* sum = couplingFix_ ? couplingFix_->dragImpulse() : nullptr;
    for (int c = 0; c < 3; ++c)
    {
        impulse[c] = sum ? sum[c] : 0.0;
    }
    if (couplingFix_)
    {
        couplingFix_->resetDragImpulse();
    }
}

} // End namespace shotcrete
