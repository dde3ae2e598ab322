/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles
    SPDX-License-Identifier: GPL-3.0-or-later
    See fix_cfd_inprocess.h for what this fix does.
------------------------------------------------------------------------- */

#include "fix_cfd_inprocess.h"

#include <cmath>
#include <cstring>
#include <string>

#include "atom.h"
#include "error.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "update.h"

using namespace LAMMPS_NS;
using namespace FixConst;

FixCfdInprocess::FixCfdInprocess(LAMMPS *lmp, int narg, char **arg) :
  Fix(lmp, narg, arg),
  scheme_(SEMI_IMPLICIT),
  fixK_(NULL),
  fixUf_(NULL),
  fixFExplicit_(NULL),
  fixDragFrozen_(NULL)
{
  resetDragImpulse();
  pending_[0] = pending_[1] = pending_[2] = 0.0;
  for (int iarg = 3; iarg < narg; iarg += 2) {
    if (strcmp(arg[iarg], "drag") == 0 && iarg + 1 < narg) {
      if (strcmp(arg[iarg + 1], "semiImplicit") == 0) scheme_ = SEMI_IMPLICIT;
      else if (strcmp(arg[iarg + 1], "explicit") == 0) scheme_ = EXPLICIT;
      else error->fix_error(FLERR, this, "drag must be semiImplicit or explicit");
    } else {
      error->fix_error(FLERR, this, (std::string("unknown or incomplete keyword ") + arg[iarg]).c_str());
    }
  }
  if (!atom->rmass_flag) error->fix_error(FLERR, this, "needs per-atom masses (atom_style granular)");
}

FixPropertyAtom *FixCfdInprocess::registerProperty(const char *name, bool vector)
{
  // fix ID all property/atom name scalar|vector restart ghost reverse defaults...
  std::string id = std::string(name);
  const char *args[11] = {id.c_str(), "all", "property/atom", id.c_str(),
                          vector ? "vector" : "scalar", "yes", "no", "no", "0.", "0.", "0."};
  return modify->add_fix_property_atom(vector ? 11 : 9, const_cast<char **>(args), style);
}

void FixCfdInprocess::post_create()
{
  fixK_ = registerProperty("cfdDragCoefficient", false);
  fixUf_ = registerProperty("cfdFluidVelocity", true);
  fixFExplicit_ = registerProperty("cfdExplicitForce", true);
  fixDragFrozen_ = registerProperty("cfdFrozenDrag", true);
}

int FixCfdInprocess::setmask()
{
  return POST_FORCE;
}

void FixCfdInprocess::init()
{
  if (!fixK_ || !fixUf_ || !fixFExplicit_ || !fixDragFrozen_)
    error->fix_error(FLERR, this, "internal error: coupling properties not registered");
}

// Velocity Verlet applies each force in two half kicks: the force of step k
// gives the second half kick of step k and the first of step k+1, unless a
// run's set-up recomputes the forces in between (then the set-up force gives
// that first half kick). So each force counts dt/2 at once and dt/2 more when
// the next step confirms it was used ("pending"); a set-up drops the pending
// half. The sum is then exactly the momentum the drag gave the particles.
void FixCfdInprocess::setup(int)
{
  addForces(true);
}

void FixCfdInprocess::post_force(int)
{
  addForces(false);
}

void FixCfdInprocess::setParticle(int i, double K, const double *uf, const double *fExplicit)
{
  fixK_->vector_atom[i] = K;
  double *u = fixUf_->array_atom[i];
  double *fe = fixFExplicit_->array_atom[i];
  double *fd = fixDragFrozen_->array_atom[i];
  const double *v = atom->v[i];
  for (int c = 0; c < 3; ++c) {
    u[c] = uf[c];
    fe[c] = fExplicit[c];
    fd[c] = K * (uf[c] - v[c]);
  }
}

void FixCfdInprocess::addForces(bool setup)
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const double *rmass = atom->rmass;
  double **v = atom->v;
  double **f = atom->f;
  const double dt = update->dt;
  const double *K = fixK_->vector_atom;
  double **uf = fixUf_->array_atom;
  double **fExplicit = fixFExplicit_->array_atom;
  double **fFrozen = fixDragFrozen_->array_atom;

  for (int c = 0; c < 3; ++c) {
    if (!setup) impulse_[c] += pending_[c];
    pending_[c] = 0.0;
  }

  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    double drag[3] = {0.0, 0.0, 0.0};
    if (K[i] > 0.0) {
      if (scheme_ == SEMI_IMPLICIT) {
        // -expm1(-x) = 1 - exp(-x) without cancellation for small x
        const double Keff = -rmass[i] / dt * std::expm1(-K[i] * dt / rmass[i]);
        for (int c = 0; c < 3; ++c) drag[c] = Keff * (uf[i][c] - v[i][c]);
      } else {
        for (int c = 0; c < 3; ++c) drag[c] = fFrozen[i][c];
      }
    }
    for (int c = 0; c < 3; ++c) {
      f[i][c] += drag[c] + fExplicit[i][c];
      if (!setup) impulse_[c] += 0.5 * drag[c] * dt;
      pending_[c] += 0.5 * drag[c] * dt;
    }
  }
}
