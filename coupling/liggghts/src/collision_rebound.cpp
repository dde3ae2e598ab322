/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.
    fix collision/events, the rebound and bond events: the per-particle
    bookkeeping of kinds 6-10 (SPEC section 6), done by each particle's
    owning rank, and the bond records of cohesion model "bond" (4, 5).
    Where the wall and its near-wall zone are: sprayed_wall_zone.h.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#include "fix_collision_events.h"

#include "atom.h"
#include "domain.h"
#include "shotcrete_model_params.h"

using namespace LAMMPS_NS;
using namespace CollisionEventKinds;

namespace {

// particle state bits (fix property/atom "collisionEventsFlags")
const int TOUCHED_SPRAYED_WALL_BIT = 1 << 0;
const int ARRIVED_BIT = 1 << 1;
const int ARRIVING_BIT = 1 << 2;   // arrived during this step, committed at its end
const int DEPOSITED_BIT = 1 << 3;  // arrived and bonded, as of the end of the last step
const int REBOUNDED_BIT = 1 << 4;
const int LEFT_BIT = 1 << 5;
const int FIRST_PLANE_BIT = 6;     // one bit per rebound plane (up to 8)

inline int bits(const double *flags, int i) { return int(flags[i]); }

}  // namespace

bool FixCollisionEvents::hasLeft(int i) const { return bits(flags_->vector_atom, i) & LEFT_BIT; }
bool FixCollisionEvents::isDeposited(int i) const { return bits(flags_->vector_atom, i) & DEPOSITED_BIT; }

/* ----------------------------------------------------------------------
   arrival: the first contact (or bond) with the sprayed wall or with a
   deposited particle
------------------------------------------------------------------------- */

void FixCollisionEvents::arrive(int i)
{
    double *flags = flags_->vector_atom;
    const int b = bits(flags, i);
    if (!haveSprayedWall_ || (b & (ARRIVED_BIT | ARRIVING_BIT))) return;
    flags[i] = b | ARRIVING_BIT;
    particleEvent(ARRIVED, i);
}

// particles i and j touched or bonded (j may be a ghost: its owner sees the pair too)
void FixCollisionEvents::touchedDeposit(int i, int j)
{
    if (isDeposited(j)) arrive(i);
    if (j < atom->nlocal && isDeposited(i)) arrive(j);
}

void FixCollisionEvents::touchedSprayedWall(int i)
{
    double *flags = flags_->vector_atom;
    if (!(bits(flags, i) & TOUCHED_SPRAYED_WALL_BIT))
    {
        flags[i] = bits(flags, i) | TOUCHED_SPRAYED_WALL_BIT;
        particleEvent(FIRST_SPRAYED_WALL_CONTACT, i);
    }
    arrive(i);
}

/* ----------------------------------------------------------------------
   before re-neighbouring: particles outside a fixed ('f') boundary, which
   the exchange that follows drops, have left (and rebounded, if they had
   arrived and are unbonded); returns whether any did
------------------------------------------------------------------------- */

bool FixCollisionEvents::markLeaving()
{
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
    return anyLeaving;
}

/* ----------------------------------------------------------------------
   end of every step, for the particles this rank owns: an arrived particle
   outside the near-wall zone unbonded has rebounded; a rebounded one
   farther than d from the wall moving away from it crosses plane d
------------------------------------------------------------------------- */

void FixCollisionEvents::updateRebounds()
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
    file_->append(rec);
}

/* ----------------------------------------------------------------------
   bond events of cohesion model "bond"
------------------------------------------------------------------------- */

void FixCollisionEvents::bondFormed(int i, int j, int wall, const double *point)
{
    if (j >= 0)
    {
        touchedDeposit(i, j);
        if (!recordsPair(i, j)) return;
    }
    else if (wall == SPRAYED_WALL)
        arrive(i);
    writeBond(BOND_FORMED, i, j, point, 0.0, 0.0, 0.0);
}

void FixCollisionEvents::bondBroken(int i, int j, const double *point, double sigma, double tau,
                                    double age)
{
    if (j >= 0 && !recordsPair(i, j)) return;
    writeBond(BOND_BROKEN, i, j, point, sigma, tau, age);
}

// a bond record is oriented as a pair record: I is the smaller id (j = -1: a wall)
void FixCollisionEvents::writeBond(int kind, int i, int j, const double *point, double value1,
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
    file_->append(rec);
}
