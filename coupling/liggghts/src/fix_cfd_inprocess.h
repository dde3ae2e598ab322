/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles
    SPDX-License-Identifier: GPL-3.0-or-later

    fix cfd/inprocess: the particle side of the in-process CFD-DEM coupling.

    Syntax: fix ID group cfd/inprocess [drag semiImplicit|explicit]

    The coupled solver (cfdDemFoam) sets, once per coupling step and for every
    owned particle, the drag coefficient K [kg/s] (drag = K (u_f - v)), the
    fluid velocity at the particle u_f, and an explicit force (pressure
    gradient and buoyancy). Each DEM step, post_force adds

      semiImplicit: K_eff (u_f - v) + F_explicit, K_eff = m/dt (1 - exp(-K dt/m)),
                    so that with velocity Verlet the drag relaxes the particle
                    velocity towards u_f by exactly exp(-K dt/m) per step:
                    stable for any relaxation time m/K;
      explicit:     K (u_f - v_c) + F_explicit with v_c the velocity at the
                    coupling step, frozen over the coupling interval (the
                    classic explicit scheme, unstable for m/K below the
                    coupling interval; kept for comparison and refused by the
                    solver's checks when unsafe).

    Values live in fix property/atom arrays, so they migrate with the atoms.
    The drag impulse actually given to the particles is summed per rank for
    the solver's momentum bookkeeping.
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(cfd/inprocess,FixCfdInprocess)

#else

#ifndef LMP_FIX_CFD_INPROCESS_H
#define LMP_FIX_CFD_INPROCESS_H

#include "fix.h"

namespace LAMMPS_NS {

class FixCfdInprocess : public Fix {
 public:
  enum DragScheme { SEMI_IMPLICIT, EXPLICIT };

  FixCfdInprocess(class LAMMPS *, int, char **);
  ~FixCfdInprocess() {}
  void post_create();
  int setmask();
  void init();
  void setup(int);
  void post_force(int);

  DragScheme dragScheme() const { return scheme_; }

  // Set the coupling data of owned atom i (local index).
  void setParticle(int i, double K, const double *uf, const double *fExplicit);

  // Drag impulse given to this rank's atoms since the last reset [N s]
  // (completed half kicks; see post_force).
  const double *dragImpulse() const { return impulse_; }
  void resetDragImpulse() { impulse_[0] = impulse_[1] = impulse_[2] = 0.0; }

 private:
  DragScheme scheme_;
  class FixPropertyAtom *fixK_;
  class FixPropertyAtom *fixUf_;
  class FixPropertyAtom *fixFExplicit_;
  class FixPropertyAtom *fixDragFrozen_;
  double impulse_[3];
  double pending_[3];

  class FixPropertyAtom *registerProperty(const char *name, bool vector);
  void addForces(bool setup);
};

}

#endif
#endif
