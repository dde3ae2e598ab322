/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    Tangential model "history/series": seed 000's shear spring and dashpot
    (eq. 2) with the series tangent stiffness K_s of the normal model
    "hooke/series" (eq. 4) and the slip model (eq. 5):
        dFs_spring = -K_s vt dt   (incremental, rotated with the contact plane),
        Fs = Fs_spring - eta_s vt,  eta_s = 2 beta_s sqrt(m_eff K_s),
    vt the relative tangential velocity at the contact point. Slip: when
    |Fs_spring| > mu |Fn| the spring is set to mu |Fn| along itself and the
    dashpot is off while it slides (as LIGGGHTS's "history" and PFC's
    viscous damping do). While the contact bond of cohesion model
    "contact_bond" is intact there is no slip (section 2.1(3)); the bond
    breaks in shear when the shear spring's force reaches S_t A f_s(age)
    (this model computes it, so it checks that strength; the dashpot is not
    part of the bond), and slip applies from that step on.
    A bonded pair keeps its shear spring after its spheres have separated.

    Material tables (fix property/global): coefficientFriction
    (peratomtypepair); with contact_bond also contactBondShearStrength,
    acceleratorStrengthGain, acceleratorTime. History: seriesShearForce_xyz.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifdef TANGENTIAL_MODEL
TANGENTIAL_MODEL(TANGENTIAL_HISTORY_SERIES,history/series,50)
#else
#ifndef TANGENTIAL_MODEL_HISTORY_SERIES_H_
#define TANGENTIAL_MODEL_HISTORY_SERIES_H_

#include <cmath>
#include "contact_models.h"
#include "global_properties.h"
#include "series_contact_params.h"
#include "tangential_model_base.h"
#include "update.h"

namespace LIGGGHTS {
namespace ContactModels
{
  template<>
  class TangentialModel<TANGENTIAL_HISTORY_SERIES> : public TangentialModelBase
  {
  public:
    TangentialModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
        TangentialModelBase(lmp, hsetup, cmb),
        coeffFrict_(NULL), strengthS_(NULL),
        strengthGain_(0.0), acceleratorTime_(1.0),
        bondStateOffset_(-1)
    {
        offset_ = hsetup->add_history_value("seriesShearForce_x", "1");
        hsetup->add_history_value("seriesShearForce_y", "1");
        hsetup->add_history_value("seriesShearForce_z", "1");
    }

    void registerSettings(Settings &) {}

    void postSettings(IContactHistorySetup *, ContactModelBase * cmb)
    { bondStateOffset_ = cmb->get_history_offset(SERIES_CONTACT::Bond::STATE_NAME); }

    void connectToProperties(PropertyRegistry & registry)
    {
        const char *caller = "tangential_model history/series";
        registry.registerProperty("coeffFrict", &MODEL_PARAMS::createCoeffFrict);
        registry.connect("coeffFrict", coeffFrict_, caller);
        if (bondStateOffset_ >= 0)
        {
            registry.registerProperty("contactBondShearStrength", &SERIES_CONTACT::createContactBondShearStrength);
            registry.registerProperty("acceleratorStrengthGain", &SERIES_CONTACT::createAcceleratorStrengthGain);
            registry.registerProperty("acceleratorTime", &SERIES_CONTACT::createAcceleratorTime);
            registry.connect("contactBondShearStrength", strengthS_, caller);
            registry.connect("acceleratorStrengthGain", strengthGain_, caller);
            registry.connect("acceleratorTime", acceleratorTime_, caller);
        }
    }

    void surfacesIntersect(const SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
        if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
        apply(sidata, i_forces, j_forces);
    }

    // the normal model has filled sidata for a separated bonded pair
    void surfacesClose(SurfacesCloseData & scdata, ForceData & i_forces, ForceData & j_forces)
    {
        double * const h = scdata.contact_history;
        if (!h) return;
        if (scdata.is_wall || !SERIES_CONTACT::bondIntact(h, bondStateOffset_))
        {
            vectorZeroize3D(&h[offset_]);
            if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_TANGENTIAL_MODEL;
            return;
        }
        if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_TANGENTIAL_MODEL;
        apply(static_cast<const SurfacesIntersectData &>(scdata), i_forces, j_forces);
    }

    void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

  private:
    double **coeffFrict_, **strengthS_;
    double strengthGain_, acceleratorTime_;
    int offset_;
    int bondStateOffset_;

    void apply(const SurfacesIntersectData & sd, ForceData & i_forces, ForceData & j_forces)
    {
        using namespace SERIES_CONTACT;
        const bool update_history = sd.computeflag && sd.shearupdate;
        const double * const en = sd.en;
        double * const stored = &sd.contact_history[offset_];
        const double vt[3] = {sd.vtr1, sd.vtr2, sd.vtr3};

        // the stored spring force, turned into the current contact plane (length kept)
        double spring[3];
        vectorCopy3D(stored, spring);
        const double before = vectorMag3DSquared(spring);
        vectorAddMultiple3D(spring, -vectorDot3D(spring, en), en, spring);
        const double after = vectorMag3DSquared(spring);
        if (after > 0.0) vectorScalarMult3D(spring, sqrt(before / after));
        vectorAddMultiple3D(spring, -sd.kt * update->dt, vt, spring);

        double Ft[3];
        vectorAddMultiple3D(spring, -sd.gammat, vt, Ft);
        bool bonded = bondIntact(sd.contact_history, bondStateOffset_);
        if (bonded && update_history)
        {
            double * const bond = &sd.contact_history[bondStateOffset_];
            const double age = update->get_cur_time() - bond[Bond::FORMATION_TIME];
            const double limit = strengthS_[sd.itype][sd.jtype] * bondArea(sd.radi, sd.radj) *
                                 accelerator(strengthGain_, acceleratorTime_, age);
            if (vectorMag3D(spring) >= limit)
            {
                bond[Bond::STATE] = Bond::BROKEN;
                bonded = false;
            }
        }
        if (!bonded)
        {
            const double limit = coeffFrict_[sd.itype][sd.jtype] * fabs(sd.Fn);
            const double springMag = vectorMag3D(spring);
            if (springMag > limit)
            {
                // sliding: the spring at the Coulomb limit, no dashpot
                vectorScalarMult3D(spring, springMag > 0.0 ? limit / springMag : 0.0);
                vectorCopy3D(spring, Ft);
            }
        }
        if (update_history) vectorCopy3D(spring, stored);

        // force and torque about each centre (lever arms cri, crj)
        double enCrossFt[3];
        vectorCross3D(en, Ft, enCrossFt);
        const double ratio = sd.is_wall ? sd.area_ratio : 1.0;
        vectorAddMultiple3D(i_forces.delta_F, ratio, Ft, i_forces.delta_F);
        vectorAddMultiple3D(i_forces.delta_torque, -sd.cri * ratio, enCrossFt, i_forces.delta_torque);
        if (!sd.is_wall)
        {
            vectorAddMultiple3D(j_forces.delta_F, -1.0, Ft, j_forces.delta_F);
            vectorAddMultiple3D(j_forces.delta_torque, -sd.crj, enCrossFt, j_forces.delta_torque);
        }
    }
  };
}
}
#endif // TANGENTIAL_MODEL_HISTORY_SERIES_H_
#endif
