/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    Cohesion model "contact_bond": seed 000's contact bond (section 2.1(3),
    the PFC contact bond: "a pair of elastic springs (or a point of glue)
    with constant normal and shear stiffness acting at the contact point",
    with a tensile normal and a shear strength; while it holds there is no
    slip). Here the springs are the contact's own (normal model
    "hooke/series", tangential model "history/series"), which read the
    bond's state: an intact bond lets the normal spring carry tension, also
    after the spheres have separated, stops the Coulomb slip, and stiffens
    with the accelerator.

    Formation: the first step of a contact (the spheres touch) of two types
    whose contactBondFormation entry is 1. Breakage ("these two springs have
    specified shear and tensile normal strengths"): when the tension of the
    normal spring reaches S_n A f_s(age), or the shear spring's force S_t A
    f_s(age); each is checked by the model that computes that spring (the
    dashpots are not part of the bond); A = pi min(R_i, R_j)^2, f_s the
    accelerator law (series_contact_params.h), age the time since formation. A broken bond stays broken while the spheres
    touch; once they have separated the contact is over, and a new contact
    may bond again. Pairs only: mesh walls do not bond (the seed's target
    wall is made of particles).

    Material tables (fix property/global): contactBondFormation,
    contactBondNormalStrength, contactBondShearStrength, ballModulus and
    the accelerator's gains for the contact distance that keeps stretched
    bonds in the neighbour lists. History: contactBondState (0 none, 1 intact,
    2 broken), contactBondFormationTime.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_CONTACT_BOND,contact_bond,50)
#else
#ifndef COHESION_MODEL_CONTACT_BOND_H_
#define COHESION_MODEL_CONTACT_BOND_H_

#include <algorithm>
#include "contact_models.h"
#include "cohesion_model_base.h"
#include "neighbor.h"
#include "series_contact_params.h"
#include "update.h"

namespace LIGGGHTS {
namespace ContactModels
{
  template<>
  class CohesionModel<COHESION_CONTACT_BOND> : public CohesionModelBase
  {
  public:
    CohesionModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
        CohesionModelBase(lmp, hsetup, cmb),
        isWall_(cmb->is_wall()),
        formation_(NULL), strengthN_(NULL), strengthS_(NULL), modulus_(NULL),
        strengthGain_(0.0), stiffnessGain_(0.0)
    {
        offset_ = hsetup->add_history_value(SERIES_CONTACT::Bond::STATE_NAME, "0");
        hsetup->add_history_value("contactBondFormationTime", "0");
        cmb->add_history_offset(SERIES_CONTACT::Bond::STATE_NAME, offset_);
    }

    void registerSettings(Settings &) {}
    void postSettings(IContactHistorySetup *, ContactModelBase *) {}

    void connectToProperties(PropertyRegistry & registry)
    {
        const char *caller = "cohesion_model contact_bond";
        if (isWall_)
            error->all(FLERR, "cohesion contact_bond forms bonds between particles only: use 'cohesion off' "
                              "in fix wall/gran (seed 000's target wall is made of particles)");
        registry.registerProperty("contactBondFormation", &SERIES_CONTACT::createContactBondFormation);
        registry.registerProperty("contactBondNormalStrength", &SERIES_CONTACT::createContactBondNormalStrength);
        registry.registerProperty("contactBondShearStrength", &SERIES_CONTACT::createContactBondShearStrength);
        registry.registerProperty("acceleratorStrengthGain", &SERIES_CONTACT::createAcceleratorStrengthGain);
        registry.registerProperty("acceleratorStiffnessGain", &SERIES_CONTACT::createAcceleratorStiffnessGain);
        registry.registerProperty("ballModulus", &SERIES_CONTACT::createBallModulus);
        registry.connect("contactBondFormation", formation_, caller);
        registry.connect("contactBondNormalStrength", strengthN_, caller);
        registry.connect("contactBondShearStrength", strengthS_, caller);
        registry.connect("acceleratorStrengthGain", strengthGain_, caller);
        registry.connect("acceleratorStiffnessGain", stiffnessGain_, caller);
        registry.connect("ballModulus", modulus_, caller);

        // A bonded pair must stay in the neighbour list, with its history, while it is
        // stretched: up to the elongation at break, S A f_s / (K f_k) <= 4 S R_min / E_min
        // f_s / f_k for K >= (pi/4) E_min R_min (series_contact_params.h), i.e. 2 S / E_min
        // of the radius sum times max(1, (1 + a_s) / (1 + a_k)), the largest ratio of the
        // accelerator's factors; twice that as a margin (contact distance = factor x radsum).
        const int n = registry.max_type();
        double ratio = 0.0;
        for (int a = 1; a <= n; a++)
            for (int b = 1; b <= n; b++)
                if (formation_[a][b] != 0.0)
                    ratio = std::max(ratio, 2.0 * std::max(strengthN_[a][b], strengthS_[a][b]) /
                                                std::min(modulus_[a], modulus_[b]));
        const double growth = std::max(1.0, (1.0 + strengthGain_) / (1.0 + stiffnessGain_));
        neighbor->register_contact_dist_factor(1.0 + 2.0 * ratio * growth);
    }

    void beginPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}
    void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

    void surfacesIntersect(SurfacesIntersectData & sidata, ForceData &, ForceData &)
    {
        using namespace SERIES_CONTACT;
        double * const h = sidata.contact_history ? &sidata.contact_history[offset_] : NULL;
        if (!h) return;
        if (sidata.computeflag && sidata.shearupdate)
        {
            if (h[Bond::STATE] == Bond::NONE && formation_[sidata.itype][sidata.jtype] != 0.0)
            {
                h[Bond::STATE] = Bond::INTACT;
                h[Bond::FORMATION_TIME] = update->get_cur_time();
            }
        }
        markContact(sidata.contact_flags, h[Bond::STATE] != Bond::NONE);
    }

    // after the normal model, which has acted on (or broken) a separated bonded pair
    void surfacesClose(SurfacesCloseData & scdata, ForceData &, ForceData &)
    {
        using namespace SERIES_CONTACT;
        double * const h = scdata.contact_history ? &scdata.contact_history[offset_] : NULL;
        if (!h) return;
        if (h[Bond::STATE] != Bond::INTACT)
        {
            // separated and not bonded: this contact is over
            h[Bond::STATE] = Bond::NONE;
            h[Bond::FORMATION_TIME] = 0.0;
        }
        markContact(scdata.contact_flags, h[Bond::STATE] == Bond::INTACT);
    }

  private:
    const bool isWall_;
    int offset_;
    double **formation_, **strengthN_, **strengthS_;
    double *modulus_;
    double strengthGain_, stiffnessGain_;

    static void markContact(int *flags, bool keep)
    {
        if (!flags) return;
        if (keep) *flags |= CONTACT_COHESION_MODEL;
        else *flags &= ~CONTACT_COHESION_MODEL;
    }
  };
}
}
#endif // COHESION_MODEL_CONTACT_BOND_H_
#endif
