/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    Tangential model "history/bonded": Mindlin tangential spring with shear
    history and tangential damping (as the stock "history" model), with
    Coulomb's law applied to the whole tangential force, |Ft| <= mu max(Fn, 0)
    (the stock model limits the spring alone at mu |Fn|, so that spring plus
    damping exceed the limit, and it keeps friction during the attraction at
    the end of a damped contact; docs/dem_verification.md section 1), and no
    slip at all while the contact's bond (cohesion model "bond") is intact:
    SPEC section 4, "while bonded, the bond carries the load and friction
    slip is off".

    Material table: coefficientFriction (peratomtypepair).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifdef TANGENTIAL_MODEL
TANGENTIAL_MODEL(TANGENTIAL_HISTORY_BONDED,history/bonded,40)
#else
#ifndef TANGENTIAL_MODEL_HISTORY_BONDED_H_
#define TANGENTIAL_MODEL_HISTORY_BONDED_H_

#include <algorithm>
#include <cmath>
#include "contact_models.h"
#include "tangential_model_base.h"
#include "global_properties.h"
#include "math_extra_liggghts.h"
#include "update.h"

namespace LIGGGHTS {
namespace ContactModels
{
  template<>
  class TangentialModel<TANGENTIAL_HISTORY_BONDED> : public TangentialModelBase
  {
  public:
    TangentialModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
        TangentialModelBase(lmp, hsetup, cmb),
        coeffFrict_(NULL),
        bondStateOffset_(-1)
    {
        shearOffset_ = hsetup->add_history_value("shearx", "1");
        hsetup->add_history_value("sheary", "1");
        hsetup->add_history_value("shearz", "1");
    }

    inline void registerSettings(Settings &) {}

    // the cohesion model is constructed first and has registered its bond state
    inline void postSettings(IContactHistorySetup *, ContactModelBase * cmb)
    { bondStateOffset_ = cmb->get_history_offset("bondState"); }

    inline void connectToProperties(PropertyRegistry & registry)
    {
        registry.registerProperty("coeffFrict", &MODEL_PARAMS::createCoeffFrict);
        registry.connect("coeffFrict", coeffFrict_, "tangential_model history/bonded");
    }

    inline void surfacesIntersect(const SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
        if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
        const double * const en = sidata.en;
        double * const shear = &sidata.contact_history[shearOffset_];
        const double vtr[3] = { sidata.vtr1, sidata.vtr2, sidata.vtr3 };

        if (sidata.computeflag && sidata.shearupdate)
        {
            // accumulate, then keep the spring in the tangent plane of the current normal
            vectorAddMultiple3D(shear, update->dt, vtr, shear);
            const double normalPart = vectorDot3D(shear, en);
            vectorAddMultiple3D(shear, -normalPart, en, shear);
        }

        // spring plus damping, limited as a whole by Coulomb's law mu max(Fn, 0) (the stock
        // model limits the spring only and uses |Fn|: docs/dem_verification.md section 1)
        const double kt = sidata.kt;
        double Ft[3];
        vectorScalarMult3D(shear, -kt, Ft);
        vectorAddMultiple3D(Ft, -sidata.gammat, vtr, Ft);

        const bool bonded = bondStateOffset_ >= 0 && sidata.contact_history[bondStateOffset_] == 1.0;
        const double FtLimit = coeffFrict_[sidata.itype][sidata.jtype] * std::max(sidata.Fn, 0.0);
        const double FtMag = vectorMag3D(Ft);
        if (!bonded && FtMag > FtLimit)
        {
            // slip: the force is the limit; the spring alone is set to it (no damping is
            // stored, else the growing stiffness at onset turns it into a forward push)
            vectorScalarMult3D(Ft, FtLimit / FtMag);
            if (sidata.computeflag && sidata.shearupdate)
                vectorScalarMult3D(Ft, -1.0 / kt, shear);
        }

        // torque of the tangential force about each centre, lever arms cri and crj
        double enCrossFt[3];
        vectorCross3D(en, Ft, enCrossFt);
        const double ratio = sidata.is_wall ? sidata.area_ratio : 1.0;
        vectorAddMultiple3D(i_forces.delta_F, ratio, Ft, i_forces.delta_F);
        vectorAddMultiple3D(i_forces.delta_torque, -sidata.cri * ratio, enCrossFt, i_forces.delta_torque);
        if (!sidata.is_wall)
        {
            vectorAddMultiple3D(j_forces.delta_F, -1.0, Ft, j_forces.delta_F);
            vectorAddMultiple3D(j_forces.delta_torque, -sidata.crj, enCrossFt, j_forces.delta_torque);
        }
    }

    inline void surfacesClose(SurfacesCloseData & scdata, ForceData &, ForceData &)
    {
        if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
        if (!scdata.contact_history) return;
        vectorZeroize3D(&scdata.contact_history[shearOffset_]);
    }

    inline void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    inline void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

  private:
    double ** coeffFrict_;
    int shearOffset_;
    int bondStateOffset_;
  };
}
}
#endif // TANGENTIAL_MODEL_HISTORY_BONDED_H_
#endif
