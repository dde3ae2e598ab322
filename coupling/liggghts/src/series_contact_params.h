/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    What the three models of seed 000's linear contact family share
    (normal "hooke/series", tangential "history/series", cohesion
    "contact_bond"; docs/seed000.md): the range-checked readers of their
    fix property/global tables, the ball and contact stiffnesses, the
    accelerator law, the layout of the contact bond's history, and the
    kinematics of a bonded pair whose spheres have separated.

    Ball stiffness (seed 000 section 2.2(1): aggregate parameters from 1-D
    wave propagation): a ball of radius r is a 1-D elastic bar of length 2r
    and cross-section pi r^2, k_n = E pi r^2 / (2 r) = pi E r / 2, with E
    the type's ballModulus; k_s = ballShearRatio k_n. Contact stiffness: the
    two balls in series (eqs. 3, 4), K = k_A k_B / (k_A + k_B); a mesh wall
    is rigid, K = k_A. Dashpots: critical-damping ratios beta per type pair,
    eta = 2 beta sqrt(m_eff K) (PFC's viscous damping, seed 000 Fig. 2).
    Accelerator (SPEC section 4, assumed form after Puri 1999): an intact
    contact bond of age t has stiffness K f_k(t) and strength S f_s(t) with
    f(t) = 1 + a t / (t + t_c), gains a_k, a_s and time t_c (scalars).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifndef SERIES_CONTACT_PARAMS_H_
#define SERIES_CONTACT_PARAMS_H_

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>
#include "atom.h"
#include "contact_interface.h"
#include "error.h"
#include "fix.h"
#include "fix_property_global.h"
#include "math_extra_liggghts.h"
#include "modify.h"
#include "property_registry.h"

namespace SERIES_CONTACT
{
    // History of cohesion model contact_bond (names for get_history_offset).
    namespace Bond
    {
        enum { STATE = 0, FORMATION_TIME, SIZE };
        const double NONE = 0.0, INTACT = 1.0, BROKEN = 2.0;
        const char *const STATE_NAME = "contactBondState";
    }

    const double HUGE_VALUE = 1e30;

    inline void refuse(LAMMPS_NS::LAMMPS *lmp, const char *name, const std::string &entry, double value,
                       const char *limit, const char *caller)
    {
        std::ostringstream msg;
        msg << name << entry << " = " << value << " is out of range: it must be " << limit
            << " (needed by " << caller << ")";
        lmp->error->all(FLERR, msg.str().c_str());
    }

    // value in [lo, hi], or (lo, hi] when loOpen
    inline bool inRange(double v, double lo, bool loOpen, double hi)
    { return (loOpen ? v > lo : v >= lo) && v <= hi; }

    inline std::string limitText(double lo, bool loOpen, double hi)
    {
        std::ostringstream s;
        s << (loOpen ? "> " : ">= ") << lo << " and <= " << hi;
        return s.str();
    }

    inline MatrixProperty *pairTable(PropertyRegistry &registry, const char *name, const char *caller,
                                     double lo, bool loOpen, double hi)
    {
        LAMMPS_NS::LAMMPS *lmp = registry.getLAMMPS();
        const int n = registry.max_type();
        FixPropertyGlobal *table = registry.getGlobalProperty(name, "property/global", "peratomtypepair", n, n, caller);
        MatrixProperty *m = new MatrixProperty(n + 1, n + 1);
        for (int i = 1; i <= n; i++)
            for (int j = 1; j <= n; j++)
            {
                const double v = table->compute_array(i - 1, j - 1);
                std::ostringstream entry;
                entry << " (types " << i << " " << j << ")";
                if (!inRange(v, lo, loOpen, hi))
                    refuse(lmp, name, entry.str(), v, limitText(lo, loOpen, hi).c_str(), caller);
                if (v != table->compute_array(j - 1, i - 1))
                    refuse(lmp, name, entry.str(), v, "symmetric (types j i give another value)", caller);
                m->data[i][j] = v;
            }
        return m;
    }

    inline VectorProperty *typeTable(PropertyRegistry &registry, const char *name, const char *caller,
                                     double lo, bool loOpen, double hi)
    {
        LAMMPS_NS::LAMMPS *lmp = registry.getLAMMPS();
        const int n = registry.max_type();
        FixPropertyGlobal *table = registry.getGlobalProperty(name, "property/global", "peratomtype", n, 0, caller);
        VectorProperty *v = new VectorProperty(n + 1);
        for (int i = 1; i <= n; i++)
        {
            const double value = table->compute_vector(i - 1);
            std::ostringstream entry;
            entry << " (type " << i << ")";
            if (!inRange(value, lo, loOpen, hi))
                refuse(lmp, name, entry.str(), value, limitText(lo, loOpen, hi).c_str(), caller);
            v->data[i] = value;
        }
        return v;
    }

    inline ScalarProperty *scalar(PropertyRegistry &registry, const char *name, const char *caller,
                                  double lo, bool loOpen, double hi)
    {
        ScalarProperty *s = new ScalarProperty();
        s->data = registry.getGlobalProperty(name, "property/global", "scalar", 0, 0, caller)->compute_scalar();
        if (!inRange(s->data, lo, loOpen, hi))
            refuse(registry.getLAMMPS(), name, "", s->data, limitText(lo, loOpen, hi).c_str(), caller);
        return s;
    }

    // [Pa]; the ratio k_s / k_n [-]; critical-damping ratios [-]
    inline VectorProperty *createBallModulus(PropertyRegistry &r, const char *c, bool)
    { return typeTable(r, "ballModulus", c, 0.0, true, HUGE_VALUE); }
    inline VectorProperty *createBallShearRatio(PropertyRegistry &r, const char *c, bool)
    { return typeTable(r, "ballShearRatio", c, 0.0, true, 10.0); }
    inline MatrixProperty *createNormalDampingRatio(PropertyRegistry &r, const char *c, bool)
    { return pairTable(r, "normalDampingRatio", c, 0.0, false, 100.0); }
    inline MatrixProperty *createShearDampingRatio(PropertyRegistry &r, const char *c, bool)
    { return pairTable(r, "shearDampingRatio", c, 0.0, false, 100.0); }
    // 1: the two types bond on contact, 0: never
    inline MatrixProperty *createContactBondFormation(PropertyRegistry &r, const char *c, bool)
    {
        MatrixProperty *m = pairTable(r, "contactBondFormation", c, 0.0, false, 1.0);
        for (int i = 1; i < m->rows; i++)
            for (int j = 1; j < m->cols; j++)
                if (m->data[i][j] != 0.0 && m->data[i][j] != 1.0)
                    refuse(r.getLAMMPS(), "contactBondFormation", "", m->data[i][j], "0 or 1", c);
        return m;
    }
    // strengths per unit area of the smaller ball's cross-section [Pa]
    inline MatrixProperty *createContactBondNormalStrength(PropertyRegistry &r, const char *c, bool)
    { return pairTable(r, "contactBondNormalStrength", c, 0.0, false, HUGE_VALUE); }
    inline MatrixProperty *createContactBondShearStrength(PropertyRegistry &r, const char *c, bool)
    { return pairTable(r, "contactBondShearStrength", c, 0.0, false, HUGE_VALUE); }
    // accelerator gains a_k, a_s [-] and time t_c [s]
    inline ScalarProperty *createAcceleratorStiffnessGain(PropertyRegistry &r, const char *c, bool)
    { return scalar(r, "acceleratorStiffnessGain", c, 0.0, false, HUGE_VALUE); }
    inline ScalarProperty *createAcceleratorStrengthGain(PropertyRegistry &r, const char *c, bool)
    { return scalar(r, "acceleratorStrengthGain", c, 0.0, false, HUGE_VALUE); }
    inline ScalarProperty *createAcceleratorTime(PropertyRegistry &r, const char *c, bool)
    { return scalar(r, "acceleratorTime", c, 0.0, true, HUGE_VALUE); }

    inline double ballStiffness(double modulus, double radius) { return 0.5 * M_PI * modulus * radius; }

    // two balls in series; a rigid wall (kb < 0) leaves ka
    inline double seriesStiffness(double ka, double kb) { return kb < 0.0 ? ka : ka * kb / (ka + kb); }

    inline double accelerator(double gain, double time, double age)
    { return age > 0.0 ? 1.0 + gain * age / (age + time) : 1.0; }

    // contact area of the strengths: the smaller ball's cross-section
    inline double bondArea(double radi, double radj)
    {
        const double r = radj > 0.0 ? std::min(radi, radj) : radi;
        return M_PI * r * r;
    }

    inline bool bondIntact(const double *history, int stateOffset)
    { return stateOffset >= 0 && history && history[stateOffset] == Bond::INTACT; }

    /* The pair style and fix wall/gran call surfacesClose with their
       SurfacesIntersectData object; for a bonded pair whose spheres have
       separated, fill its kinematics as the default surface model does for
       touching ones (r, en, deltan < 0, vn, contact radii, relative
       tangential velocity at the contact point, masses), so that the normal
       and tangential models apply one law on both sides of touching. */
    inline void separatedKinematics(LAMMPS_NS::LAMMPS *lmp, LIGGGHTS::ContactModels::SurfacesIntersectData &sd,
                                    int freezeBit)
    {
        LAMMPS_NS::Atom *atom = lmp->atom;
        const int i = sd.i, j = sd.j;
        sd.r = sqrt(sd.rsq);
        sd.rinv = 1.0 / sd.r;
        vectorScalarMult3D(sd.delta, sd.rinv, sd.en);
        sd.deltan = sd.radsum - sd.r;
        sd.omega_i = atom->omega[i];
        sd.omega_j = atom->omega[j];
        double vr[3];
        vectorSubtract3D(sd.v_i, sd.v_j, vr);
        sd.vn = vectorDot3D(vr, sd.en);
        sd.cri = sd.radi - 0.5 * sd.deltan;
        sd.crj = sd.radj - 0.5 * sd.deltan;
        const double wr[3] = {(sd.cri * sd.omega_i[0] + sd.crj * sd.omega_j[0]) * sd.rinv,
                              (sd.cri * sd.omega_i[1] + sd.crj * sd.omega_j[1]) * sd.rinv,
                              (sd.cri * sd.omega_i[2] + sd.crj * sd.omega_j[2]) * sd.rinv};
        double wxd[3];
        vectorCross3D(wr, sd.delta, wxd);
        sd.wr1 = wr[0];
        sd.wr2 = wr[1];
        sd.wr3 = wr[2];
        sd.vtr1 = vr[0] - sd.vn * sd.en[0] - wxd[0];
        sd.vtr2 = vr[1] - sd.vn * sd.en[1] - wxd[1];
        sd.vtr3 = vr[2] - sd.vn * sd.en[2] - wxd[2];
        sd.mi = atom->rmass[i];
        sd.mj = atom->rmass[j];
        sd.meff = sd.mi * sd.mj / (sd.mi + sd.mj);
        if (atom->mask[i] & freezeBit) sd.meff = sd.mj;
        if (atom->mask[j] & freezeBit) sd.meff = sd.mi;
    }

    // group bit of the fix freeze that the pair style uses for m_eff (0 if none)
    inline int freezeGroupBit(LAMMPS_NS::LAMMPS *lmp)
    {
        LAMMPS_NS::Modify *modify = lmp->modify;
        for (int f = 0; f < modify->nfix; f++)
            if (strcmp(modify->fix[f]->style, "freeze") == 0) return modify->fix[f]->groupbit;
        return 0;
    }
}

#endif
