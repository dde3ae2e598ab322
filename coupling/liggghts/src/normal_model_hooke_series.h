/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    Normal model "hooke/series": seed 000's linear spring in parallel with a
    dashpot (eq. 1), the two balls' stiffnesses in series (eq. 3;
    series_contact_params.h for the ball stiffness pi E r / 2 and the rigid
    mesh walls):
        dFn_spring = K_n dDelta,   Fn = Fn_spring - eta_n v_n,
        eta_n = 2 beta_n sqrt(m_eff K_n),
    Fn > 0 repulsive, Delta the overlap, v_n the normal relative velocity
    (< 0 approaching). The spring is K_n Delta (the secant form of eq. 3)
    and, while the contact bond is intact, incremental (eq. 1), so that the
    stiffening of the bond (the accelerator) acts on new deformation only
    and never pushes the balls apart by itself. No tension (the slip model's "no normal strength
    in tension", seed 000 section 2.1(2)): Fn = max(Fn, 0) unless the
    contact bond of cohesion model "contact_bond" is intact; then the
    contact carries tension also after the spheres have separated, its
    stiffness is K_n f_k(bond age), and the bond breaks when the tension of
    this spring (the bond's normal spring, section 2.1(3); the dashpot is not
    part of it) reaches S_n A f_s(age). Setting no_tension off keeps the
    attraction of the dashpot in unbonded contacts (the textbook linear
    dashpot, for verification).
    Sets kn, kt (K_s = the series shear stiffness, eq. 4), gamman, gammat
    and Fn for the tangential model ("history/series").

    Material tables (fix property/global): ballModulus, ballShearRatio
    (peratomtype), normalDampingRatio, shearDampingRatio (peratomtypepair);
    with contact_bond also contactBondNormalStrength, acceleratorStiffnessGain,
    acceleratorStrengthGain, acceleratorTime.
    History: seriesNormalSpring, seriesPreviousOverlap, seriesNormalForce.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifdef NORMAL_MODEL
NORMAL_MODEL(HOOKE_SERIES,hooke/series,50)
#else
#ifndef NORMAL_MODEL_HOOKE_SERIES_H_
#define NORMAL_MODEL_HOOKE_SERIES_H_

#include <cmath>
#include "contact_models.h"
#include "normal_model_base.h"
#include "series_contact_params.h"
#include "update.h"

namespace LIGGGHTS {
namespace ContactModels
{
  template<>
  class NormalModel<HOOKE_SERIES> : public NormalModelBase
  {
    enum { SPRING = 0, PREVIOUS_OVERLAP, FORCE };

  public:
    NormalModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
        NormalModelBase(lmp, hsetup, cmb),
        isWall_(cmb->is_wall()),
        noTension_(true),
        modulus_(NULL), shearRatio_(NULL), betaN_(NULL), betaT_(NULL), strengthN_(NULL),
        stiffnessGain_(0.0), strengthGain_(0.0), acceleratorTime_(1.0),
        bondStateOffset_(-1),
        freezeBit_(0)
    {
        offset_ = hsetup->add_history_value("seriesNormalSpring", "0");
        hsetup->add_history_value("seriesPreviousOverlap", "0");
        hsetup->add_history_value("seriesNormalForce", "0");
    }

    void registerSettings(Settings & settings)
    { settings.registerOnOff("no_tension", noTension_, true); }

    // the cohesion model (constructed after this one) has registered its bond state
    void postSettings(IContactHistorySetup *, ContactModelBase * cmb)
    { bondStateOffset_ = cmb->get_history_offset(SERIES_CONTACT::Bond::STATE_NAME); }

    void connectToProperties(PropertyRegistry & registry)
    {
        const char *caller = "model hooke/series";
        registry.registerProperty("ballModulus", &SERIES_CONTACT::createBallModulus);
        registry.registerProperty("ballShearRatio", &SERIES_CONTACT::createBallShearRatio);
        registry.registerProperty("normalDampingRatio", &SERIES_CONTACT::createNormalDampingRatio);
        registry.registerProperty("shearDampingRatio", &SERIES_CONTACT::createShearDampingRatio);
        registry.connect("ballModulus", modulus_, caller);
        registry.connect("ballShearRatio", shearRatio_, caller);
        registry.connect("normalDampingRatio", betaN_, caller);
        registry.connect("shearDampingRatio", betaT_, caller);
        if (bondStateOffset_ >= 0)
        {
            registry.registerProperty("contactBondNormalStrength", &SERIES_CONTACT::createContactBondNormalStrength);
            registry.registerProperty("acceleratorStiffnessGain", &SERIES_CONTACT::createAcceleratorStiffnessGain);
            registry.registerProperty("acceleratorStrengthGain", &SERIES_CONTACT::createAcceleratorStrengthGain);
            registry.registerProperty("acceleratorTime", &SERIES_CONTACT::createAcceleratorTime);
            registry.connect("contactBondNormalStrength", strengthN_, caller);
            registry.connect("acceleratorStiffnessGain", stiffnessGain_, caller);
            registry.connect("acceleratorStrengthGain", strengthGain_, caller);
            registry.connect("acceleratorTime", acceleratorTime_, caller);
        }
        if (force->cg_active()) error->cg(FLERR, caller);
        freezeBit_ = SERIES_CONTACT::freezeGroupBit(lmp);
    }

    inline double stressStrainExponent() { return 1.0; }

    void surfacesIntersect(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
        if (sidata.contact_flags) *sidata.contact_flags |= CONTACT_NORMAL_MODEL;
        apply(sidata, i_forces, j_forces, false);
    }

    // a bonded pair stays in contact after its spheres separate; any other ends here
    void surfacesClose(SurfacesCloseData & scdata, ForceData & i_forces, ForceData & j_forces)
    {
        double * const h = scdata.contact_history;
        if (!h) return;
        if (!scdata.is_wall && SERIES_CONTACT::bondIntact(h, bondStateOffset_))
        {
            SurfacesIntersectData & sidata = static_cast<SurfacesIntersectData &>(scdata);
            SERIES_CONTACT::separatedKinematics(lmp, sidata, freezeBit_);
            if (apply(sidata, i_forces, j_forces, true))
            {
                if (scdata.contact_flags) *scdata.contact_flags |= CONTACT_NORMAL_MODEL;
                scdata.has_force_update = true;
                return;
            }
        }
        h[offset_ + SPRING] = h[offset_ + PREVIOUS_OVERLAP] = h[offset_ + FORCE] = 0.0;
        if (scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_NORMAL_MODEL;
    }

    void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

  private:
    const bool isWall_;
    bool noTension_;
    int offset_;
    double *modulus_, *shearRatio_;
    double **betaN_, **betaT_, **strengthN_;
    double stiffnessGain_, strengthGain_, acceleratorTime_;
    int bondStateOffset_;
    int freezeBit_;

    // apply the normal force; false when the bond of a separated pair broke (no force)
    bool apply(SurfacesIntersectData & sd, ForceData & i_forces, ForceData & j_forces, bool separated)
    {
        using namespace SERIES_CONTACT;
        const bool update_history = sd.computeflag && sd.shearupdate;
        const int a = sd.itype, b = sd.jtype;
        const double kiN = ballStiffness(modulus_[a], sd.radi);
        const double kjN = isWall_ ? -1.0 : ballStiffness(modulus_[b], sd.radj);
        double Kn = seriesStiffness(kiN, kjN);
        double Ks = seriesStiffness(shearRatio_[a] * kiN, isWall_ ? -1.0 : shearRatio_[b] * kjN);
        double * const h = &sd.contact_history[offset_];
        bool bonded = bondIntact(sd.contact_history, bondStateOffset_);
        double spring = Kn * sd.deltan;  // secant (eq. 3)
        if (bonded)
        {
            // incremental while bonded: new deformation at the current (stiffened) stiffness
            double * const bond = &sd.contact_history[bondStateOffset_];
            const double age = update->get_cur_time() - bond[Bond::FORMATION_TIME];
            const double f = accelerator(stiffnessGain_, acceleratorTime_, age);
            const double incremental = h[SPRING] + f * Kn * (sd.deltan - h[PREVIOUS_OVERLAP]);
            const double strength = strengthN_[a][b] * bondArea(sd.radi, sd.radj) *
                                    accelerator(strengthGain_, acceleratorTime_, age);
            if (update_history && -incremental >= strength)
            {
                // the bond's normal spring reached its tensile strength
                bond[Bond::STATE] = Bond::BROKEN;
                bonded = false;
                if (separated) return false;
            }
            else
            {
                Kn *= f;
                Ks *= f;
                spring = incremental;
            }
        }
        const double gamman = 2.0 * betaN_[a][b] * sqrt(sd.meff * Kn);
        double Fn = spring - gamman * sd.vn;
        if (!bonded && noTension_ && Fn < 0.0) Fn = 0.0;
        if (update_history)
        {
            h[SPRING] = spring;
            h[PREVIOUS_OVERLAP] = sd.deltan;
            h[FORCE] = Fn;
        }
        sd.Fn = Fn;
        sd.kn = Kn;
        sd.kt = Ks;
        sd.gamman = gamman;
        sd.gammat = 2.0 * betaT_[a][b] * sqrt(sd.meff * Ks);

        const double ratio = isWall_ ? sd.area_ratio : 1.0;
        vectorAddMultiple3D(i_forces.delta_F, Fn * ratio, sd.en, i_forces.delta_F);
        if (!isWall_) vectorAddMultiple3D(j_forces.delta_F, -Fn, sd.en, j_forces.delta_F);
        return true;
    }
  };
}
}
#endif // NORMAL_MODEL_HOOKE_SERIES_H_
#endif
