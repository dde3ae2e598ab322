/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.
    fix collision/events (see fix_collision_events.h and docs/formats.md).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#include "fix_collision_events.h"

#include <errno.h>
#include <float.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>
#include <sstream>
#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix_contact_history.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "force.h"
#include "input.h"
#include "variable.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair_gran.h"
#include "shotcrete_model_params.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {

// particle state bits (fix property/atom "collisionEventsFlags")
const int TOUCHED_SPRAYED_WALL_BIT = 1 << 0;
const int ARRIVED_BIT = 1 << 1;
const int ARRIVING_BIT = 1 << 2;   // arrived during this step, committed at its end
const int DEPOSITED_BIT = 1 << 3;  // arrived and bonded, as of the end of the last step
const int REBOUNDED_BIT = 1 << 4;
const int LEFT_BIT = 1 << 5;
const int FIRST_PLANE_BIT = 6;     // one bit per rebound plane
const int MAX_PLANES = 8;

const int RECORD_BYTES = 60;
const size_t FLUSH_BYTES = 1 << 18;

const char *const WALL_PROPERTY[FixCollisionEvents::N_WALLS] = {
    "collisionEventsNozzleWall", "collisionEventsSprayedWall"};
const char *const COAT_WALL_PROPERTY[FixCollisionEvents::N_WALLS] = {
    "collisionEventsCoatNozzleWall", "collisionEventsCoatSprayedWall"};

inline int bits(const double *flags, int i) { return int(flags[i]); }

template <typename T>
inline void put(std::vector<unsigned char> &buf, T value)
{
    const unsigned char *p = reinterpret_cast<const unsigned char *>(&value);
    buf.insert(buf.end(), p, p + sizeof(T));
}

bool isKeyword(const char *word)
{
    const char *const keywords[] = {"file", "nozzle_wall", "sprayed_wall", "rebound_planes"};
    for (int k = 0; k < 4; k++)
        if (strcmp(word, keywords[k]) == 0) return true;
    return false;
}

bool makeDirectories(const std::string &path)
{
    for (size_t pos = path.find('/', 1); pos != std::string::npos; pos = path.find('/', pos + 1))
    {
        const std::string dir = path.substr(0, pos);
        if (mkdir(dir.c_str(), 0755) != 0 && errno != EEXIST) return false;
    }
    return true;
}

std::string jsonList(const std::vector<std::string> &words)
{
    std::string out = "[";
    for (size_t k = 0; k < words.size(); k++) out += (k ? ", \"" : "\"") + words[k] + "\"";
    return out + "]";
}

}  // namespace

/* ---------------------------------------------------------------------- */

const char *FixCollisionEvents::contactSlotName(int slot)
{
    static const char *const names[N_CONTACT_SLOTS] = {
        "eventLastStep", "eventOnsetStep", "eventOnsetTime", "eventOnset0", "eventOnset1",
        "eventOnset2", "eventOnset3"};
    return names[slot];
}

const char *FixCollisionEvents::coatSlotName(int slot)
{
    static const char *const names[N_CONTACT_SLOTS] = {
        "coatLastStep", "coatOnsetStep", "coatOnsetTime", "coatOnset0", "coatOnset1",
        "coatOnset2", "coatOnset3"};
    return names[slot];
}

/* ---------------------------------------------------------------------- */

FixCollisionEvents::FixCollisionEvents(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg),
    file_(NULL),
    committed_(0),
    haveSprayedWall_(false),
    pair_(NULL),
    pairOffset_(-1),
    coatPairOffset_(-1),
    flags_(NULL),
    bondCount_(NULL),
    needGhostFlags_(false)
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
    path_ = name.str();
    restart_global = 1;
    // a run read from a restart file continues the file in restart()
    if (!modify->have_restart_data(this)) openFile();
}

/* ---------------------------------------------------------------------- */

FixCollisionEvents::~FixCollisionEvents()
{
    // reached on a clean end of the simulation (error->all aborts without it)
    if (!file_) return;
    flushBuffer();
    fclose(file_);
    if (input->variable->find(const_cast<char *>("runIncomplete")) >= 0) return;
    const std::string part = path_ + ".part";
    if (rename(part.c_str(), path_.c_str()) != 0)
        error->warning(FLERR, ("fix collision/events: could not rename " + part).c_str());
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
    readWallPlane();
    bondCount_ = SHOTCRETE_PARAMS::findBondCount(lmp);
    needGhostFlags_ = comm->nprocs > 1 || domain->xperiodic || domain->yperiodic || domain->zperiodic;
}

void FixCollisionEvents::readWallPlane()
{
    haveSprayedWall_ = !wallMeshIds_[SPRAYED_WALL].empty();
    if (haveSprayedWall_) zone_.read(lmp, "fix collision/events sprayed_wall");
}

/* ---------------------------------------------------------------------- */

void FixCollisionEvents::openFile()
{
    if (!makeDirectories(path_))
        error->one(FLERR, ("fix collision/events: cannot create the directory of " + path_).c_str());
    unlink(path_.c_str());  // a finished file of an earlier run must not look like this run's
    const std::string part = path_ + ".part";
    file_ = fopen(part.c_str(), "wb");
    if (!file_) error->one(FLERR, ("fix collision/events: cannot open " + part).c_str());

    std::ostringstream h;
    h.precision(17);
    h << "{\"format\": \"shotcrete-events\", \"version\": 1, \"rank\": " << comm->me
      << ", \"nRanks\": " << comm->nprocs << ", \"record\": ["
      << "[\"kind\", \"<u2\"], [\"flags\", \"<u2\"], [\"idI\", \"<i4\"], [\"idJ\", \"<i4\"], "
      << "[\"time\", \"<f8\"], [\"x\", \"<f4\"], [\"y\", \"<f4\"], [\"z\", \"<f4\"], "
      << "[\"vx\", \"<f4\"], [\"vy\", \"<f4\"], [\"vz\", \"<f4\"], [\"diameterI\", \"<f4\"], "
      << "[\"value1\", \"<f4\"], [\"value2\", \"<f4\"], [\"value3\", \"<f4\"]], "
      << "\"kinds\": {\"1\": \"particleParticle\", \"2\": \"particleNozzleWall\", "
      << "\"3\": \"particleSprayedWall\", \"4\": \"bondFormed\", \"5\": \"bondBroken\", "
      << "\"6\": \"firstSprayedWallContact\", \"7\": \"arrived\", \"8\": \"rebounded\", "
      << "\"9\": \"leftDomain\", \"10\": \"reboundPlaneCrossing\", "
      << "\"11\": \"coatOnlyParticleParticle\", \"12\": \"coatOnlyNozzleWall\", "
      << "\"13\": \"coatOnlySprayedWall\"}, "
      << "\"nozzleWall\": " << jsonList(wallMeshIds_[NOZZLE_WALL]) << ", "
      << "\"sprayedWall\": " << jsonList(wallMeshIds_[SPRAYED_WALL]) << ", \"reboundPlanes\": [";
    for (size_t k = 0; k < reboundPlanes_.size(); k++) h << (k ? ", " : "") << reboundPlanes_[k];
    h << "]}\n";
    const std::string header = h.str();
    fwrite(header.data(), 1, header.size(), file_);
    fflush(file_);
    committed_ = ftell(file_);
}

// the file of a run read from a restart file: as it was at the checkpoint
void FixCollisionEvents::resumeFile(long offset)
{
    const std::string part = path_ + ".part";
    // a run that ended cleanly renamed its file; it goes on now
    if (access(part.c_str(), F_OK) != 0 && access(path_.c_str(), F_OK) == 0 &&
        rename(path_.c_str(), part.c_str()) != 0)
        error->one(FLERR, ("fix collision/events: cannot rename " + path_ + " to resume it").c_str());
    file_ = fopen(part.c_str(), "r+b");
    if (!file_) error->one(FLERR, ("fix collision/events: cannot open " + part + " to resume it").c_str());
    fseek(file_, 0, SEEK_END);
    if (ftell(file_) < offset)
    {
        std::ostringstream msg;
        msg << "fix collision/events: " << part << " has " << ftell(file_) << " bytes, the restart file"
            << " expects at least " << offset << ": not the event file of this checkpoint";
        error->one(FLERR, msg.str().c_str());
    }
    if (ftruncate(fileno(file_), offset) != 0)
        error->one(FLERR, "fix collision/events: cannot truncate the event file");
    fseek(file_, offset, SEEK_SET);
    committed_ = offset;
}

// restart file: every rank's file position without the tail of open contacts
void FixCollisionEvents::write_restart(FILE *fp)
{
    flushBuffer();  // contacts closed by write_restart's set-up are part of the checkpoint
    const double mine = double(committed_);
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
    resumeFile(long(list[1 + comm->me]));
}

void FixCollisionEvents::append(const Record &rec)
{
    const size_t start = buffer_.size();
    put<uint16_t>(buffer_, uint16_t(rec.kind));
    put<uint16_t>(buffer_, uint16_t(rec.flags));
    put<int32_t>(buffer_, int32_t(rec.idI));
    put<int32_t>(buffer_, int32_t(rec.idJ));
    put<double>(buffer_, rec.time);
    for (int k = 0; k < 3; k++) put<float>(buffer_, float(rec.x[k]));
    for (int k = 0; k < 3; k++) put<float>(buffer_, float(rec.v[k]));
    put<float>(buffer_, float(rec.diameterI));
    put<float>(buffer_, float(rec.value1));
    put<float>(buffer_, float(rec.value2));
    put<float>(buffer_, float(rec.value3));
    if (buffer_.size() - start != size_t(RECORD_BYTES)) error->one(FLERR, "internal error: event record size");
}

void FixCollisionEvents::flushBuffer()
{
    if (!file_) return;
    if (!buffer_.empty()) fwrite(&buffer_[0], 1, buffer_.size(), file_);
    buffer_.clear();
    fflush(file_);
    committed_ = ftell(file_);
}

double FixCollisionEvents::now() const
{
    return update->get_cur_time();
}

// a pair seen by two ranks is written by the owner of the particle with the smaller id
bool FixCollisionEvents::recordsPair(int i, int j) const
{
    return j < atom->nlocal || atom->tag[i] < atom->tag[j];
}

/* ---------------------------------------------------------------------- */

// one record of a contact from its state (see ContactSlot)
void FixCollisionEvents::contactRecord(int kind, int idI, int idJ, double diameterI,
                                       const double *state, int flags, Record &rec) const
{
    rec.kind = kind;
    rec.flags = flags;
    rec.idI = idI;
    rec.idJ = idJ;
    rec.time = state[ONSET_TIME];
    for (int k = 0; k < 3; k++)
    {
        rec.x[k] = packed(state, X + k);
        rec.v[k] = packed(state, VX + k);
    }
    rec.diameterI = diameterI;
    rec.value1 = -packed(state, VN);
    rec.value2 = packed(state, PEAK_FN);
    rec.value3 = (state[LAST_STEP] - state[ONSET_STEP] + 1.0) * update->dt;
}

void FixCollisionEvents::pairRecord(int i, int j, const double *h, int flags, Record &rec) const
{
    const int *tag = atom->tag;
    const int I = tag[i] < tag[j] ? i : j;
    contactRecord(PARTICLE_PARTICLE, tag[I], tag[I == i ? j : i], 2.0 * atom->radius[I], h, flags, rec);
}

void FixCollisionEvents::coatPairRecord(int i, int j, const double *h, int flags, Record &rec) const
{
    const int *tag = atom->tag;
    const int I = tag[i] < tag[j] ? i : j;
    contactRecord(COAT_PARTICLE_PARTICLE, tag[I], tag[I == i ? j : i], 2.0 * atom->radius[I], h, flags, rec);
}

// whether a contact (its slots: contact) opened during the coat encounter (slots: coat)
bool FixCollisionEvents::coatTouched(const double *coat, const double *contact) const
{
    const double onset = contact[ONSET_STEP];
    return onset != 0.0 && onset >= coat[ONSET_STEP] && onset <= coat[LAST_STEP];
}

void FixCollisionEvents::particleEvent(int kind, int i, double value1)
{
    Record rec;
    rec.kind = kind;
    rec.flags = 0;
    rec.idI = atom->tag[i];
    rec.idJ = -1;
    rec.time = now();
    for (int k = 0; k < 3; k++)
    {
        rec.x[k] = atom->x[i][k];
        rec.v[k] = atom->v[i][k];
    }
    rec.diameterI = 2.0 * atom->radius[i];
    rec.value1 = value1;
    rec.value2 = rec.value3 = 0.0;
    append(rec);
}

/* ----------------------------------------------------------------------
   write and close every pair contact whose last touching step is before
   `before`. Before re-neighbouring (pre_exchange) the contact history is in
   the per-particle partner arrays of fix contacthistory (LIGGGHTS runs it
   first among the pre_exchange fixes), once under each owned particle of the
   pair; each copy is closed, the one under the smaller id is written. At
   the end of a run the history is in the neighbour list.
------------------------------------------------------------------------- */

void FixCollisionEvents::closeEndedPairsInPartners(double before, bool leaving)
{
    FixContactHistory *history = pair_ ? pair_->get_fix_history() : NULL;
    if (!history || pairOffset_ < 0) return;
    const int nlocal = atom->nlocal;
    const int *tag = atom->tag;
    const double *flags = flags_->vector_atom;
    Record rec;
    for (int i = 0; i < nlocal; i++)
    {
        const bool iLeaving = leaving && (bits(flags, i) & LEFT_BIT);
        for (int m = 0; m < history->n_partner(i); m++)
        {
            double *h = history->contacthistory(i, m) + pairOffset_;
            if (h[LAST_STEP] == 0.0) continue;
            const int partnerTag = history->partner(i, m);
            bool gone = iLeaving;
            if (leaving && !gone)
            {
                const int j = atom->map(partnerTag);
                gone = j >= 0 && j < nlocal && (bits(flags, j) & LEFT_BIT);
            }
            if (h[LAST_STEP] >= before && !gone) continue;
            if (tag[i] < partnerTag)
            {
                contactRecord(PARTICLE_PARTICLE, tag[i], partnerTag, 2.0 * atom->radius[i], h, 0, rec);
                append(rec);
            }
            h[LAST_STEP] = 0.0;
        }
    }
    if (coatPairOffset_ < 0) return;
    for (int i = 0; i < nlocal; i++)
    {
        const bool iLeaving = leaving && (bits(flags, i) & LEFT_BIT);
        for (int m = 0; m < history->n_partner(i); m++)
        {
            double *base = history->contacthistory(i, m);
            double *h = base + coatPairOffset_;
            if (h[LAST_STEP] == 0.0) continue;
            const int partnerTag = history->partner(i, m);
            bool gone = iLeaving;
            if (leaving && !gone)
            {
                const int j = atom->map(partnerTag);
                gone = j >= 0 && j < nlocal && (bits(flags, j) & LEFT_BIT);
            }
            if (h[LAST_STEP] >= before && !gone) continue;
            if (tag[i] < partnerTag && !coatTouched(h, base + pairOffset_))
            {
                contactRecord(COAT_PARTICLE_PARTICLE, tag[i], partnerTag, 2.0 * atom->radius[i], h, 0, rec);
                append(rec);
            }
            h[LAST_STEP] = 0.0;
        }
    }
}

void FixCollisionEvents::closeEndedPairsInList(double before)
{
    if (!pair_ || pairOffset_ < 0 || !pair_->list || !pair_->listgranhistory) return;
    NeighList *list = pair_->list;
    const int dnum = pair_->dnum();
    Record rec;
    for (int ii = 0; ii < list->inum; ii++)
    {
        const int i = list->ilist[ii];
        const int *jlist = list->firstneigh[i];
        double *allhist = pair_->listgranhistory->firstdouble[i];
        for (int jj = 0; jj < list->numneigh[i]; jj++)
        {
            const int j = jlist[jj] & NEIGHMASK;
            double *h = &allhist[dnum * jj + pairOffset_];
            if (h[LAST_STEP] != 0.0 && h[LAST_STEP] < before)
            {
                if (recordsPair(i, j))
                {
                    pairRecord(i, j, h, 0, rec);
                    append(rec);
                }
                h[LAST_STEP] = 0.0;
            }
            if (coatPairOffset_ < 0) continue;
            double *c = &allhist[dnum * jj + coatPairOffset_];
            if (c[LAST_STEP] == 0.0 || c[LAST_STEP] >= before) continue;
            if (recordsPair(i, j) && !coatTouched(c, h))
            {
                coatPairRecord(i, j, c, 0, rec);
                append(rec);
            }
            c[LAST_STEP] = 0.0;
        }
    }
}

void FixCollisionEvents::closeEndedWallContacts(double before, bool leaving)
{
    const int nlocal = atom->nlocal;
    const double *flags = flags_->vector_atom;
    Record rec;
    for (int w = 0; w < N_WALLS; w++)
    {
        double **state = wallState_[w]->array_atom;
        double **coat = coatWallState_[w]->array_atom;
        for (int i = 0; i < nlocal; i++)
        {
            const bool gone = leaving && (bits(flags, i) & LEFT_BIT);
            double *c = coat[i];
            if (c[LAST_STEP] != 0.0 && (c[LAST_STEP] < before || gone))
            {
                if (!coatTouched(c, state[i]))
                {
                    contactRecord(w == NOZZLE_WALL ? COAT_NOZZLE_WALL : COAT_SPRAYED_WALL, atom->tag[i], -1,
                                  2.0 * atom->radius[i], c, 0, rec);
                    append(rec);
                }
                c[LAST_STEP] = 0.0;
            }
            double *s = state[i];
            if (s[LAST_STEP] == 0.0) continue;
            if (s[LAST_STEP] >= before && !gone) continue;
            contactRecord(w == NOZZLE_WALL ? PARTICLE_NOZZLE_WALL : PARTICLE_SPRAYED_WALL, atom->tag[i], -1,
                          2.0 * atom->radius[i], s, 0, rec);
            append(rec);
            s[LAST_STEP] = 0.0;
        }
    }
}

/* ---------------------------------------------------------------------- */

void FixCollisionEvents::setup_pre_exchange()
{
    // a new run continues the open contacts written as a tail by the last one
    if (file_ && ftell(file_) != committed_)
    {
        fflush(file_);
        if (ftruncate(fileno(file_), committed_) != 0)
            error->one(FLERR, "fix collision/events: cannot truncate the event file");
        fseek(file_, committed_, SEEK_SET);
    }
    pre_exchange();
}

void FixCollisionEvents::pre_exchange()
{
    // particles outside a fixed ('f') boundary are dropped by the exchange that follows
    const int nlocal = atom->nlocal;
    double *flags = flags_->vector_atom;
    double **x = atom->x;
    bool anyLeaving = false;
    for (int i = 0; i < nlocal; i++)
    {
        bool out = false;
        for (int d = 0; d < 3; d++)
        {
            if (domain->boundary[d][0] == 1 && x[i][d] < domain->boxlo[d]) out = true;
            if (domain->boundary[d][1] == 1 && x[i][d] >= domain->boxhi[d]) out = true;
        }
        int b = bits(flags, i);
        if (!out || (b & LEFT_BIT)) continue;
        if ((b & ARRIVED_BIT) && !(b & REBOUNDED_BIT) && SHOTCRETE_PARAMS::intactBonds(lmp, bondCount_, i) == 0)
        {
            particleEvent(REBOUNDED, i);
            b |= REBOUNDED_BIT;
        }
        particleEvent(LEFT_DOMAIN, i);
        flags[i] = b | LEFT_BIT;
        anyLeaving = true;
    }
    const double before = double(update->ntimestep) - 1.0;
    closeEndedPairsInPartners(before, anyLeaving);
    closeEndedWallContacts(before, anyLeaving);
}

void FixCollisionEvents::setup_pre_force(int)
{
    if (needGhostFlags_) flags_->do_forward_comm();
}

void FixCollisionEvents::pre_force(int)
{
    if (needGhostFlags_) flags_->do_forward_comm();
}

/* ----------------------------------------------------------------------
   rebound bookkeeping of the particles this rank owns
------------------------------------------------------------------------- */

void FixCollisionEvents::end_of_step()
{
    const int nlocal = atom->nlocal;
    double *flags = flags_->vector_atom;
    double **x = atom->x;
    double **v = atom->v;
    for (int i = 0; i < nlocal; i++)
    {
        int b = bits(flags, i);
        if (!(b & (ARRIVED_BIT | ARRIVING_BIT))) continue;
        if (b & ARRIVING_BIT) b = (b & ~ARRIVING_BIT) | ARRIVED_BIT;
        const bool bonded = SHOTCRETE_PARAMS::intactBonds(lmp, bondCount_, i) > 0;
        b = bonded ? (b | DEPOSITED_BIT) : (b & ~DEPOSITED_BIT);
        if (haveSprayedWall_)
        {
            if (!(b & REBOUNDED_BIT) && !bonded && !zone_.contains(x[i]))
            {
                particleEvent(REBOUNDED, i);
                b |= REBOUNDED_BIT;
            }
            if (b & REBOUNDED_BIT)
                for (size_t k = 0; k < reboundPlanes_.size(); k++)
                {
                    const int bit = 1 << (FIRST_PLANE_BIT + int(k));
                    if (!(b & bit) && zone_.distance(x[i]) > reboundPlanes_[k] && zone_.awaySpeed(v[i]) > 0.0)
                    {
                        particleEvent(REBOUND_PLANE_CROSSING, i, reboundPlanes_[k]);
                        b |= bit;
                    }
                }
        }
        flags[i] = b;
    }
    if (buffer_.size() > FLUSH_BYTES) flushBuffer();
}

/* ----------------------------------------------------------------------
   end of a run: write ended contacts for good, open ones as a tail (flags
   bit 0) that the next run, if any, removes again
------------------------------------------------------------------------- */

void FixCollisionEvents::post_run()
{
    closeEndedPairsInList(double(update->ntimestep));
    closeEndedWallContacts(double(update->ntimestep), false);
    flushBuffer();
    writeTail();
}

void FixCollisionEvents::writeTail()
{
    Record rec;
    const int nlocal = atom->nlocal;
    if (pair_ && pairOffset_ >= 0 && pair_->list && pair_->listgranhistory)
    {
        NeighList *list = pair_->list;
        const int dnum = pair_->dnum();
        for (int ii = 0; ii < list->inum; ii++)
        {
            const int i = list->ilist[ii];
            const int *jlist = list->firstneigh[i];
            const double *allhist = pair_->listgranhistory->firstdouble[i];
            for (int jj = 0; jj < list->numneigh[i]; jj++)
            {
                const double *h = &allhist[dnum * jj + pairOffset_];
                const int j = jlist[jj] & NEIGHMASK;
                if (!recordsPair(i, j)) continue;
                if (h[LAST_STEP] != 0.0)
                {
                    pairRecord(i, j, h, 1, rec);
                    append(rec);
                }
                if (coatPairOffset_ < 0) continue;
                const double *c = &allhist[dnum * jj + coatPairOffset_];
                if (c[LAST_STEP] != 0.0 && !coatTouched(c, h))
                {
                    coatPairRecord(i, j, c, 1, rec);
                    append(rec);
                }
            }
        }
    }
    for (int w = 0; w < N_WALLS; w++)
    {
        double **state = wallState_[w]->array_atom;
        double **coat = coatWallState_[w]->array_atom;
        for (int i = 0; i < nlocal; i++)
        {
            if (state[i][LAST_STEP] != 0.0)
            {
                contactRecord(w == NOZZLE_WALL ? PARTICLE_NOZZLE_WALL : PARTICLE_SPRAYED_WALL,
                              atom->tag[i], -1, 2.0 * atom->radius[i], state[i], 1, rec);
                append(rec);
            }
            if (coat[i][LAST_STEP] != 0.0 && !coatTouched(coat[i], state[i]))
            {
                contactRecord(w == NOZZLE_WALL ? COAT_NOZZLE_WALL : COAT_SPRAYED_WALL,
                              atom->tag[i], -1, 2.0 * atom->radius[i], coat[i], 1, rec);
                append(rec);
            }
        }
    }
    const long committed = committed_;
    flushBuffer();
    committed_ = committed;
}

/* ----------------------------------------------------------------------
   contact model hooks
------------------------------------------------------------------------- */

void FixCollisionEvents::registerPairHistory(int offset)
{
    pairOffset_ = offset;
}

int FixCollisionEvents::wallIndex(const Fix *mesh) const
{
    for (int w = 0; w < N_WALLS; w++)
        for (size_t k = 0; k < wallMeshes_[w].size(); k++)
            if (wallMeshes_[w][k] == mesh) return w;
    return -1;
}

void FixCollisionEvents::arrive(int i)
{
    double *flags = flags_->vector_atom;
    const int b = bits(flags, i);
    if (!haveSprayedWall_ || (b & (ARRIVED_BIT | ARRIVING_BIT))) return;
    flags[i] = b | ARRIVING_BIT;
    particleEvent(ARRIVED, i);
}

// first step of a pair contact (the previous one, if not written yet, has ended)
void FixCollisionEvents::pairOnset(int i, int j, const double *en, double cri, double vn, double *h)
{
    if (h[LAST_STEP] != 0.0 && recordsPair(i, j))
    {
        Record rec;
        pairRecord(i, j, h, 0, rec);
        append(rec);
    }
    double **x = atom->x;
    double **v = atom->v;
    const double sign = atom->tag[i] < atom->tag[j] ? 1.0 : -1.0;  // v_I - v_J
    h[ONSET_STEP] = double(update->ntimestep);
    h[ONSET_TIME] = now();
    for (int k = 0; k < 3; k++)
    {
        setPacked(h, X + k, x[i][k] - cri * en[k]);  // middle of the overlap
        setPacked(h, VX + k, sign * (v[i][k] - v[j][k]));
    }
    setPacked(h, VN, vn);
    setPacked(h, PEAK_FN, -FLT_MAX);

    // touching the deposit is arriving
    const double *flags = flags_->vector_atom;
    if (bits(flags, j) & DEPOSITED_BIT) arrive(i);
    if (j < atom->nlocal && (bits(flags, i) & DEPOSITED_BIT)) arrive(j);
}

// first step of a contact of particle i with a wall (over any of its triangles)
void FixCollisionEvents::wallOnset(int wall, int i, const double *en, double r, double vn, double *s)
{
    const int kind = wall == NOZZLE_WALL ? PARTICLE_NOZZLE_WALL : PARTICLE_SPRAYED_WALL;
    if (s[LAST_STEP] != 0.0)
    {
        Record rec;
        contactRecord(kind, atom->tag[i], -1, 2.0 * atom->radius[i], s, 0, rec);
        append(rec);
    }
    double **x = atom->x;
    double **v = atom->v;
    s[ONSET_STEP] = double(update->ntimestep);
    s[ONSET_TIME] = now();
    for (int k = 0; k < 3; k++)
    {
        setPacked(s, X + k, x[i][k] - r * en[k]);  // on the wall
        setPacked(s, VX + k, v[i][k]);
    }
    setPacked(s, VN, vn);
    setPacked(s, PEAK_FN, -FLT_MAX);
    if (wall == SPRAYED_WALL)
    {
        double *flags = flags_->vector_atom;
        if (!(bits(flags, i) & TOUCHED_SPRAYED_WALL_BIT))
        {
            flags[i] = bits(flags, i) | TOUCHED_SPRAYED_WALL_BIT;
            particleEvent(FIRST_SPRAYED_WALL_CONTACT, i);
        }
        arrive(i);
    }
}

// first step of a coat encounter of a pair (the previous one, if not written yet, has
// ended): the onset state as for a contact, in the encounter's own slots
void FixCollisionEvents::coatPairOnset(int i, int j, const double *en, double cri, double vn, double *h)
{
    if (h[LAST_STEP] != 0.0 && recordsPair(i, j) && !coatTouched(h, h - coatPairOffset_ + pairOffset_))
    {
        Record rec;
        coatPairRecord(i, j, h, 0, rec);
        append(rec);
    }
    double **x = atom->x;
    double **v = atom->v;
    const double sign = atom->tag[i] < atom->tag[j] ? 1.0 : -1.0;  // v_I - v_J
    h[ONSET_STEP] = double(update->ntimestep);
    h[ONSET_TIME] = now();
    for (int k = 0; k < 3; k++)
    {
        setPacked(h, X + k, x[i][k] - cri * en[k]);  // middle of the gap or overlap
        setPacked(h, VX + k, sign * (v[i][k] - v[j][k]));
    }
    setPacked(h, VN, vn);
    setPacked(h, PEAK_FN, -FLT_MAX);
}

void FixCollisionEvents::coatWallOnset(int wall, int i, const double *en, double r, double vn, double *s)
{
    if (s[LAST_STEP] != 0.0 && !coatTouched(s, wallState_[wall]->array_atom[i]))
    {
        Record rec;
        contactRecord(wall == NOZZLE_WALL ? COAT_NOZZLE_WALL : COAT_SPRAYED_WALL, atom->tag[i], -1,
                      2.0 * atom->radius[i], s, 0, rec);
        append(rec);
    }
    double **x = atom->x;
    double **v = atom->v;
    s[ONSET_STEP] = double(update->ntimestep);
    s[ONSET_TIME] = now();
    for (int k = 0; k < 3; k++)
    {
        setPacked(s, X + k, x[i][k] - r * en[k]);  // on the wall
        setPacked(s, VX + k, v[i][k]);
    }
    setPacked(s, VN, vn);
    setPacked(s, PEAK_FN, -FLT_MAX);
}

/* ---------------------------------------------------------------------- */

void FixCollisionEvents::bondFormed(int i, int j, int wall, const double *point)
{
    const double *flags = flags_->vector_atom;
    if (j >= 0)
    {
        if (bits(flags, j) & DEPOSITED_BIT) arrive(i);
        if (j < atom->nlocal && (bits(flags, i) & DEPOSITED_BIT)) arrive(j);
        if (!recordsPair(i, j)) return;
    }
    else if (wall == SPRAYED_WALL)
        arrive(i);

    appendBondRecord(BOND_FORMED, i, j, point, 0.0, 0.0, 0.0);
}

void FixCollisionEvents::bondBroken(int i, int j, const double *point, double sigma, double tau,
                                    double age)
{
    if (j >= 0 && !recordsPair(i, j)) return;
    appendBondRecord(BOND_BROKEN, i, j, point, sigma, tau, age);
}

// a bond record is oriented as a pair record: I is the smaller id (j = -1: a wall)
void FixCollisionEvents::appendBondRecord(int kind, int i, int j, const double *point, double value1,
                                          double value2, double value3)
{
    const int *tag = atom->tag;
    const int I = (j >= 0 && tag[j] < tag[i]) ? j : i;
    Record rec;
    rec.kind = kind;
    rec.flags = 0;
    rec.idI = tag[I];
    rec.idJ = j < 0 ? -1 : tag[I == i ? j : i];
    rec.time = now();
    for (int k = 0; k < 3; k++)
    {
        rec.x[k] = point[k];
        rec.v[k] = atom->v[I][k];
    }
    rec.diameterI = 2.0 * atom->radius[I];
    rec.value1 = value1;
    rec.value2 = value2;
    rec.value3 = value3;
    append(rec);
}
