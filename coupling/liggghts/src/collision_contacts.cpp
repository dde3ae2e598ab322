/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.
    fix collision/events, the contact life-cycle tracker: contacts (kinds
    1-3) and coat-only encounters (11-13) open at their first step, keep
    their onset data and peak force in their state (ContactSlot), and are
    written once found ended (see fix_collision_events.h).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#include "fix_collision_events.h"

#include <float.h>
#include "atom.h"
#include "fix_contact_history.h"
#include "neigh_list.h"
#include "pair_gran.h"

using namespace LAMMPS_NS;
using namespace CollisionEventKinds;

namespace {

const int FLAG_OPEN_AT_END = 1;  // flags bit 0

inline int contactKind(int wall)
{ return wall == FixCollisionEvents::NOZZLE_WALL ? PARTICLE_NOZZLE_WALL : PARTICLE_SPRAYED_WALL; }
inline int coatKind(int wall)
{ return wall == FixCollisionEvents::NOZZLE_WALL ? COAT_NOZZLE_WALL : COAT_SPRAYED_WALL; }

}  // namespace

/* ----------------------------------------------------------------------
   onset: the previous contact (or encounter) in these slots, if not written
   yet, has ended; the new one starts
------------------------------------------------------------------------- */

void FixCollisionEvents::startState(double *s, const double *point, const double *velocity,
                                    double vn) const
{
    s[ONSET_STEP] = double(update->ntimestep);
    s[ONSET_TIME] = now();
    for (int k = 0; k < 3; k++)
    {
        setPacked(s, X + k, point[k]);
        setPacked(s, VX + k, velocity[k]);
    }
    setPacked(s, VN, vn);
    setPacked(s, PEAK_FN, -FLT_MAX);
}

// point: centre of i - cri en (the middle of the overlap or gap); velocity: v_I - v_J
static void pairOnsetPoint(const Atom *atom, int i, int j, const double *en, double cri,
                           double *point, double *velocity)
{
    double **x = atom->x;
    double **v = atom->v;
    const double sign = atom->tag[i] < atom->tag[j] ? 1.0 : -1.0;
    for (int k = 0; k < 3; k++)
    {
        point[k] = x[i][k] - cri * en[k];
        velocity[k] = sign * (v[i][k] - v[j][k]);
    }
}

void FixCollisionEvents::pairOnset(int i, int j, const double *en, double cri, double vn, double *h)
{
    if (h[LAST_STEP] != 0.0 && recordsPair(i, j)) writePair(PARTICLE_PARTICLE, i, j, h, false);
    double point[3], velocity[3];
    pairOnsetPoint(atom, i, j, en, cri, point, velocity);
    startState(h, point, velocity, vn);
    touchedDeposit(i, j);
}

void FixCollisionEvents::coatPairOnset(int i, int j, const double *en, double cri, double vn, double *h,
                                       bool afterContact)
{
    const double *contact = h - coatPairOffset_ + pairOffset_;
    if (h[LAST_STEP] != 0.0 && recordsPair(i, j) && !coatTouched(h, contact))
        writePair(COAT_PARTICLE_PARTICLE, i, j, h, false);
    double point[3], velocity[3];
    pairOnsetPoint(atom, i, j, en, cri, point, velocity);
    startState(h, point, velocity, vn);
    if (afterContact) continueContact(h, contact);
}

// an encounter starting while the contact (slots: contact) is open or in the step after it
// ended holds that contact: its onset is the contact's, so coatTouched() is true
void FixCollisionEvents::continueContact(double *coat, const double *contact) const
{
    if (contact[LAST_STEP] != 0.0 && contact[LAST_STEP] >= double(update->ntimestep) - 1.0)
        coat[ONSET_STEP] = contact[ONSET_STEP];
}

// a contact of particle i with a wall (over any of its triangles); the point is on the wall
void FixCollisionEvents::wallOnset(int wall, int i, const double *en, double r, double vn, double *s)
{
    if (s[LAST_STEP] != 0.0)
        writeContact(contactKind(wall), atom->tag[i], -1, 2.0 * atom->radius[i], s, false);
    double point[3];
    for (int k = 0; k < 3; k++) point[k] = atom->x[i][k] - r * en[k];
    startState(s, point, atom->v[i], vn);
    if (wall == SPRAYED_WALL) touchedSprayedWall(i);
}

void FixCollisionEvents::coatWallOnset(int wall, int i, const double *en, double r, double vn, double *s,
                                       bool afterContact)
{
    const double *contact = wallState_[wall]->array_atom[i];
    if (s[LAST_STEP] != 0.0 && !coatTouched(s, contact))
        writeContact(coatKind(wall), atom->tag[i], -1, 2.0 * atom->radius[i], s, false);
    double point[3];
    for (int k = 0; k < 3; k++) point[k] = atom->x[i][k] - r * en[k];
    startState(s, point, atom->v[i], vn);
    if (afterContact) continueContact(s, contact);
}

/* ----------------------------------------------------------------------
   records
------------------------------------------------------------------------- */

// one record of a contact or encounter from its state (see ContactSlot)
void FixCollisionEvents::writeContact(int kind, int idI, int idJ, double diameterI,
                                      const double *state, bool open)
{
    Record rec;
    rec.kind = kind;
    rec.flags = open ? FLAG_OPEN_AT_END : 0;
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
    file_->append(rec);
}

// a pair's record is oriented from the smaller id
void FixCollisionEvents::writePair(int kind, int i, int j, const double *h, bool open)
{
    const int *tag = atom->tag;
    const int I = tag[i] < tag[j] ? i : j;
    writeContact(kind, tag[I], tag[I == i ? j : i], 2.0 * atom->radius[I], h, open);
}

// whether a contact (its slots: contact) opened during the coat encounter (slots: coat)
bool FixCollisionEvents::coatTouched(const double *coat, const double *contact) const
{
    const double onset = contact[ONSET_STEP];
    return onset != 0.0 && onset >= coat[ONSET_STEP] && onset <= coat[LAST_STEP];
}

/* ----------------------------------------------------------------------
   the end of contacts. Before re-neighbouring (pre_exchange) the contact
   history is in the per-particle partner arrays of fix contacthistory
   (LIGGGHTS runs it first among the pre_exchange fixes), once under each
   owned particle of the pair; each copy is closed, the one under the
   smaller id is written. At the end of a run the history is in the
   neighbour list.
------------------------------------------------------------------------- */

void FixCollisionEvents::closeEndedPairsInPartners(double before, bool leaving)
{
    FixContactHistory *history = pair_ ? pair_->get_fix_history() : NULL;
    if (!history || pairOffset_ < 0) return;
    const int nlocal = atom->nlocal;
    const int *tag = atom->tag;
    for (int i = 0; i < nlocal; i++)
    {
        const bool iLeaving = leaving && hasLeft(i);
        for (int m = 0; m < history->n_partner(i); m++)
        {
            double *base = history->contacthistory(i, m);
            double *h = base + pairOffset_;
            double *c = coatPairOffset_ >= 0 ? base + coatPairOffset_ : NULL;
            if (h[LAST_STEP] == 0.0 && (!c || c[LAST_STEP] == 0.0)) continue;
            const int partnerTag = history->partner(i, m);
            bool gone = iLeaving;
            if (leaving && !gone)
            {
                const int j = atom->map(partnerTag);
                gone = j >= 0 && j < nlocal && hasLeft(j);
            }
            const bool writes = tag[i] < partnerTag;
            if (h[LAST_STEP] != 0.0 && (h[LAST_STEP] < before || gone))
            {
                if (writes) writeContact(PARTICLE_PARTICLE, tag[i], partnerTag, 2.0 * atom->radius[i], h, false);
                h[LAST_STEP] = 0.0;
            }
            if (c && c[LAST_STEP] != 0.0 && (c[LAST_STEP] < before || gone))
            {
                if (writes && !coatTouched(c, h))
                    writeContact(COAT_PARTICLE_PARTICLE, tag[i], partnerTag, 2.0 * atom->radius[i], c, false);
                c[LAST_STEP] = 0.0;
            }
        }
    }
}

void FixCollisionEvents::closeEndedPairsInList(double before, bool tail)
{
    if (!pair_ || pairOffset_ < 0 || !pair_->list || !pair_->listgranhistory) return;
    NeighList *list = pair_->list;
    const int dnum = pair_->dnum();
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
                if (recordsPair(i, j)) writePair(PARTICLE_PARTICLE, i, j, h, tail);
                if (!tail) h[LAST_STEP] = 0.0;
            }
            if (coatPairOffset_ < 0) continue;
            double *c = &allhist[dnum * jj + coatPairOffset_];
            if (c[LAST_STEP] == 0.0 || c[LAST_STEP] >= before) continue;
            if (recordsPair(i, j) && !coatTouched(c, h)) writePair(COAT_PARTICLE_PARTICLE, i, j, c, tail);
            if (!tail) c[LAST_STEP] = 0.0;
        }
    }
}

void FixCollisionEvents::closeEndedWallContacts(double before, bool leaving, bool tail)
{
    const int nlocal = atom->nlocal;
    for (int w = 0; w < N_WALLS; w++)
    {
        double **state = wallState_[w]->array_atom;
        double **coat = coatWallState_[w]->array_atom;
        for (int i = 0; i < nlocal; i++)
        {
            const bool gone = leaving && hasLeft(i);
            const double diameter = 2.0 * atom->radius[i];
            double *c = coat[i];
            if (c[LAST_STEP] != 0.0 && (c[LAST_STEP] < before || gone))
            {
                if (!coatTouched(c, state[i])) writeContact(coatKind(w), atom->tag[i], -1, diameter, c, tail);
                if (!tail) c[LAST_STEP] = 0.0;
            }
            double *s = state[i];
            if (s[LAST_STEP] != 0.0 && (s[LAST_STEP] < before || gone))
            {
                writeContact(contactKind(w), atom->tag[i], -1, diameter, s, tail);
                if (!tail) s[LAST_STEP] = 0.0;
            }
        }
    }
}
