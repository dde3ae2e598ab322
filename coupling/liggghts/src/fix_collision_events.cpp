/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.
    fix collision/events (see fix_collision_events.h and docs/formats.md):
    the fix itself, its arguments, set-up, LIGGGHTS hooks and restart.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#include "fix_collision_events.h"

#include <stdlib.h>
#include <string.h>
#include <sstream>
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "input.h"
#include "variable.h"
#include "modify.h"
#include "pair_gran.h"
#include "shotcrete_model_params.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

const int MAX_PLANES = 8;  // one particle state bit each (collision_rebound.cpp)

const char *const WALL_PROPERTY[FixCollisionEvents::N_WALLS] = {
    "collisionEventsNozzleWall", "collisionEventsSprayedWall"};
const char *const COAT_WALL_PROPERTY[FixCollisionEvents::N_WALLS] = {
    "collisionEventsCoatNozzleWall", "collisionEventsCoatSprayedWall"};

bool isKeyword(const char *word)
{
    const char *const keywords[] = {"file", "nozzle_wall", "sprayed_wall", "rebound_planes"};
    for (int k = 0; k < 4; k++)
        if (strcmp(word, keywords[k]) == 0) return true;
    return false;
}

std::string jsonList(const std::vector<std::string> &words)
{
    std::string out = "[";
    for (size_t k = 0; k < words.size(); k++) out += (k ? ", \"" : "\"") + words[k] + "\"";
    return out + "]";
}

}  // namespace

/* ---------------------------------------------------------------------- */

FixCollisionEvents::FixCollisionEvents(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg),
    file_(NULL),
    pair_(NULL),
    bondCount_(NULL),
    needGhostFlags_(false),
    pairOffset_(-1),
    coatPairOffset_(-1),
    flags_(NULL),
    haveSprayedWall_(false)
{
    wallState_[NOZZLE_WALL] = wallState_[SPRAYED_WALL] = NULL;
    coatWallState_[NOZZLE_WALL] = coatWallState_[SPRAYED_WALL] = NULL;
    std::string prefix;
    int iarg = 3;
    while (iarg < narg)
    {
        const std::string key = arg[iarg];
        if (key == "file" && iarg + 1 < narg)
        {
            prefix = arg[iarg + 1];
            iarg += 2;
        }
        else if ((key == "nozzle_wall" || key == "sprayed_wall") && iarg + 1 < narg)
        {
            // one or more fix mesh/surface IDs, up to the next keyword
            std::vector<std::string> &ids = wallMeshIds_[key == "nozzle_wall" ? NOZZLE_WALL : SPRAYED_WALL];
            for (iarg++; iarg < narg && !isKeyword(arg[iarg]); iarg++) ids.push_back(arg[iarg]);
        }
        else if (key == "rebound_planes" && iarg + 1 < narg)
        {
            const int n = force->inumeric(FLERR, arg[iarg + 1]);
            if (n < 0 || n > MAX_PLANES || iarg + 2 + n > narg)
                error->fix_error(FLERR, this, "rebound_planes needs a count (0 to 8) and that many distances");
            for (int k = 0; k < n; k++)
            {
                const double d = force->numeric(FLERR, arg[iarg + 2 + k]);
                if (d <= 0.0) error->fix_error(FLERR, this, "rebound_planes distances must be > 0");
                reboundPlanes_.push_back(d);
            }
            iarg += 2 + n;
        }
        else
        {
            const std::string msg = "unknown or incomplete keyword '" + key +
                "' (valid: file <prefix>, nozzle_wall <mesh-id> ..., sprayed_wall <mesh-id> ..., "
                "rebound_planes <n> <d1> ...)";
            error->fix_error(FLERR, this, msg.c_str());
        }
    }
    if (prefix.empty()) error->fix_error(FLERR, this, "keyword 'file <prefix>' is required");
    if (!reboundPlanes_.empty() && wallMeshIds_[SPRAYED_WALL].empty())
        error->fix_error(FLERR, this, "rebound_planes needs sprayed_wall");
    if (!atom->radius_flag || !atom->omega_flag)
        error->fix_error(FLERR, this, "needs atom_style granular (radius, omega)");

    std::ostringstream name;
    name << prefix << "." << comm->me << ".bin";
    file_ = new EventFile(lmp, name.str());
    restart_global = 1;
    // a run read from a restart file continues the file in restart()
    if (!modify->have_restart_data(this)) file_->create(headerFields());
}

// what the header tells beyond the file's layout and kinds (docs/formats.md)
std::string FixCollisionEvents::headerFields() const
{
    std::ostringstream h;
    h.precision(17);
    h << "\"nozzleWall\": " << jsonList(wallMeshIds_[NOZZLE_WALL]) << ", "
      << "\"sprayedWall\": " << jsonList(wallMeshIds_[SPRAYED_WALL]) << ", \"reboundPlanes\": [";
    for (size_t k = 0; k < reboundPlanes_.size(); k++) h << (k ? ", " : "") << reboundPlanes_[k];
    h << "]";
    return h.str();
}

/* ---------------------------------------------------------------------- */

FixCollisionEvents::~FixCollisionEvents()
{
    // reached on a clean end of the simulation (error->all aborts without it); a run
    // stopped at a checkpoint (its driver defines runIncomplete) keeps its .part name
    file_->finish(input->variable->find(const_cast<char *>("runIncomplete")) < 0);
    delete file_;
}

/* ---------------------------------------------------------------------- */

void FixCollisionEvents::post_create()
{
    // property/atom fixes may not be added from a fix constructor (the fix list is
    // being extended there): add them here
    const char *flagArgs[9] = {"collisionEventsFlags_", "all", "property/atom",
                               "collisionEventsFlags", "scalar", "yes", "yes", "no", "0"};
    if (!modify->find_fix_property("collisionEventsFlags", "property/atom", "scalar", 0, 0, style, false))
        modify->add_fix_property_atom(9, const_cast<char **>(flagArgs), style);
    flags_ = static_cast<FixPropertyAtom *>(
        modify->find_fix_property("collisionEventsFlags", "property/atom", "scalar", 0, 0, style));

    for (int w = 0; w < N_WALLS; w++)
    {
        wallState_[w] = addWallState(WALL_PROPERTY[w]);
        coatWallState_[w] = addWallState(COAT_WALL_PROPERTY[w]);
    }
}

// per particle, one wall: N_CONTACT_SLOTS values, migrating with the particle
FixPropertyAtom *FixCollisionEvents::addWallState(const char *name)
{
    const std::string fixId = std::string(name) + "_";
    std::vector<const char *> args;
    args.push_back(fixId.c_str());
    args.push_back("all");
    args.push_back("property/atom");
    args.push_back(name);
    args.push_back("vector");
    args.push_back("yes");  // restart
    args.push_back("no");
    args.push_back("no");
    for (int s = 0; s < N_CONTACT_SLOTS; s++) args.push_back("0");
    if (!modify->find_fix_property(name, "property/atom", "vector", N_CONTACT_SLOTS, 0, style, false))
        modify->add_fix_property_atom(int(args.size()), const_cast<char **>(&args[0]), style);
    return static_cast<FixPropertyAtom *>(
        modify->find_fix_property(name, "property/atom", "vector", N_CONTACT_SLOTS, 0, style));
}

/* ---------------------------------------------------------------------- */

int FixCollisionEvents::setmask()
{
    int mask = 0;
    mask |= PRE_EXCHANGE;
    mask |= PRE_FORCE;
    mask |= END_OF_STEP;
    return mask;
}

/* ---------------------------------------------------------------------- */

void FixCollisionEvents::init()
{
    pair_ = static_cast<PairGran *>(force->pair_match("gran", 0));
    for (int w = 0; w < N_WALLS; w++)
    {
        wallMeshes_[w].clear();
        for (size_t k = 0; k < wallMeshIds_[w].size(); k++)
        {
            const int ifix = modify->find_fix(wallMeshIds_[w][k].c_str());
            if (ifix < 0 || strncmp(modify->fix[ifix]->style, "mesh/surface", 12) != 0)
            {
                const std::string msg = std::string(w == NOZZLE_WALL ? "nozzle_wall" : "sprayed_wall") +
                    " '" + wallMeshIds_[w][k] + "' is not the ID of a fix mesh/surface";
                error->fix_error(FLERR, this, msg.c_str());
            }
            wallMeshes_[w].push_back(modify->fix[ifix]);
        }
    }
    haveSprayedWall_ = !wallMeshIds_[SPRAYED_WALL].empty();
    if (haveSprayedWall_) zone_.read(lmp, "fix collision/events sprayed_wall");
    bondCount_ = SHOTCRETE_PARAMS::findBondCount(lmp);
    needGhostFlags_ = comm->nprocs > 1 || domain->xperiodic || domain->yperiodic || domain->zperiodic;
}

int FixCollisionEvents::wallIndex(const Fix *mesh) const
{
    for (int w = 0; w < N_WALLS; w++)
        for (size_t k = 0; k < wallMeshes_[w].size(); k++)
            if (wallMeshes_[w][k] == mesh) return w;
    return -1;
}

// a pair seen by two ranks is written by the owner of the particle with the smaller id
bool FixCollisionEvents::recordsPair(int i, int j) const
{
    return j < atom->nlocal || atom->tag[i] < atom->tag[j];
}

/* ----------------------------------------------------------------------
   LIGGGHTS hooks: before re-neighbouring, particles leaving the domain and
   the contacts that have ended; every step, the rebound bookkeeping
------------------------------------------------------------------------- */

void FixCollisionEvents::setup_pre_exchange()
{
    // a new run continues the open contacts written as a tail by the last one
    file_->dropTail();
    pre_exchange();
}

void FixCollisionEvents::pre_exchange()
{
    const bool anyLeaving = markLeaving();
    const double before = double(update->ntimestep) - 1.0;
    closeEndedPairsInPartners(before, anyLeaving);
    closeEndedWallContacts(before, anyLeaving, false);
}

void FixCollisionEvents::setup_pre_force(int)
{
    if (needGhostFlags_) flags_->do_forward_comm();
}

void FixCollisionEvents::pre_force(int)
{
    if (needGhostFlags_) flags_->do_forward_comm();
}

void FixCollisionEvents::end_of_step()
{
    updateRebounds();
    file_->flushIfFull();
}

/* ----------------------------------------------------------------------
   end of a run: write ended contacts for good, open ones as a tail (flags
   bit 0) that the next flush removes again
------------------------------------------------------------------------- */

void FixCollisionEvents::post_run()
{
    const double now = double(update->ntimestep);
    closeEndedPairsInList(now, false);
    closeEndedWallContacts(now, false, false);
    file_->flush();
    writeOpenTail();
}

// the contacts open now, as the file's tail (they stay tracked)
void FixCollisionEvents::writeOpenTail()
{
    const double next = double(update->ntimestep) + 1.0;
    closeEndedPairsInList(next, true);
    closeEndedWallContacts(next, false, true);
    file_->flushTail();
}

/* ----------------------------------------------------------------------
   restart file: every rank's file position without the tail of open contacts
------------------------------------------------------------------------- */

void FixCollisionEvents::write_restart(FILE *fp)
{
    // contacts closed by write_restart's set-up are part of the checkpoint; the flush
    // removes the tail, which is written again after the committed size is taken (a
    // run that ends at this checkpoint keeps its open contacts)
    file_->flush();
    const double mine = double(file_->committed());
    writeOpenTail();
    std::vector<double> list(1 + comm->nprocs);
    list[0] = comm->nprocs;
    MPI_Gather(const_cast<double *>(&mine), 1, MPI_DOUBLE, &list[1], 1, MPI_DOUBLE, 0, world);
    if (comm->me == 0)
    {
        const int size = int(list.size() * sizeof(double));
        fwrite(&size, sizeof(int), 1, fp);
        fwrite(&list[0], sizeof(double), list.size(), fp);
    }
}

void FixCollisionEvents::restart(char *buf)
{
    const double *list = reinterpret_cast<const double *>(buf);
    const int nprocs = int(list[0]);
    if (nprocs != comm->nprocs)
    {
        std::ostringstream msg;
        msg << "fix collision/events: the restart file was written by " << nprocs
            << " ranks, this run has " << comm->nprocs << ": resume on " << nprocs << " ranks";
        error->all(FLERR, msg.str().c_str());
    }
    file_->resume(long(list[1 + comm->me]));
}
