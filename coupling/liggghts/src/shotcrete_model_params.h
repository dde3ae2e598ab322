/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    Range-checked readers of the fix property/global tables used by the
    project's contact models (cohesion_model_bond.h, cohesion_model_paste.h,
    surface_model_events.h) and by fix collision/events, and the per-particle
    count of intact bonds (or paste links) that those cohesion models keep in
    fix property/atom "bondCount".

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifndef SHOTCRETE_MODEL_PARAMS_H_
#define SHOTCRETE_MODEL_PARAMS_H_

#include <sstream>
#include <string>
#include "error.h"
#include "atom.h"
#include "fix_property_atom.h"
#include "fix_property_global.h"
#include "modify.h"
#include "property_registry.h"
#include "update.h"

namespace SHOTCRETE_PARAMS
{
    // Reject a value outside [lo, hi] (open ends with the *_open flags), naming the
    // table, the entry, the value, the limit and the model that asked for it.
    inline void checkRange(LAMMPS_NS::LAMMPS *lmp, const char *name, const std::string &entry,
                           double value, double lo, bool lo_open, double hi, bool hi_open,
                           const char *caller)
    {
        const bool bad = (lo_open ? value <= lo : value < lo) || (hi_open ? value >= hi : value > hi);
        if (!bad) return;
        std::ostringstream msg;
        msg << name << entry << " = " << value << " is out of range: it must be "
            << (lo_open ? "> " : ">= ") << lo << " and " << (hi_open ? "< " : "<= ") << hi
            << " (needed by " << caller << ")";
        lmp->error->all(FLERR, msg.str().c_str());
    }

    // peratomtypepair table, symmetric, every entry in the range
    inline MatrixProperty *typePairTable(PropertyRegistry &registry, const char *name, const char *caller,
                                         double lo, bool lo_open, double hi, bool hi_open)
    {
        LAMMPS_NS::LAMMPS *lmp = registry.getLAMMPS();
        const int n = registry.max_type();
        MatrixProperty *matrix = new MatrixProperty(n + 1, n + 1);
        FixPropertyGlobal *table = registry.getGlobalProperty(name, "property/global", "peratomtypepair", n, n, caller);
        for (int i = 1; i <= n; i++)
            for (int j = 1; j <= n; j++)
            {
                const double value = table->compute_array(i - 1, j - 1);
                std::ostringstream entry;
                entry << " (types " << i << " " << j << ")";
                checkRange(lmp, name, entry.str(), value, lo, lo_open, hi, hi_open, caller);
                if (value != table->compute_array(j - 1, i - 1))
                {
                    std::ostringstream msg;
                    msg << name << " must be symmetric: types " << i << " " << j << " give " << value
                        << " but types " << j << " " << i << " give " << table->compute_array(j - 1, i - 1)
                        << " (needed by " << caller << ")";
                    lmp->error->all(FLERR, msg.str().c_str());
                }
                matrix->data[i][j] = value;
            }
        return matrix;
    }

    inline VectorProperty *typeTable(PropertyRegistry &registry, const char *name, const char *caller,
                                     double lo, bool lo_open, double hi, bool hi_open)
    {
        LAMMPS_NS::LAMMPS *lmp = registry.getLAMMPS();
        const int n = registry.max_type();
        VectorProperty *vector = new VectorProperty(n + 1);
        FixPropertyGlobal *table = registry.getGlobalProperty(name, "property/global", "peratomtype", n, 0, caller);
        for (int i = 1; i <= n; i++)
        {
            const double value = table->compute_vector(i - 1);
            std::ostringstream entry;
            entry << " (type " << i << ")";
            checkRange(lmp, name, entry.str(), value, lo, lo_open, hi, hi_open, caller);
            vector->data[i] = value;
        }
        return vector;
    }

    inline ScalarProperty *scalar(PropertyRegistry &registry, const char *name, const char *caller,
                                  double lo, bool lo_open, double hi, bool hi_open)
    {
        ScalarProperty *s = new ScalarProperty();
        FixPropertyGlobal *table = registry.getGlobalProperty(name, "property/global", "scalar", 0, 0, caller);
        s->data = table->compute_scalar();
        checkRange(registry.getLAMMPS(), name, "", s->data, lo, lo_open, hi, hi_open, caller);
        return s;
    }

    const double HUGE_VALUE = 1e30;

    // SPEC section 4, all per material pair [N/m3, N/m3, Pa, Pa, -]
    inline MatrixProperty *createBondNormalStiffness(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "bondNormalStiffness", caller, 0.0, true, HUGE_VALUE, false); }
    inline MatrixProperty *createBondTangentialStiffness(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "bondTangentialStiffness", caller, 0.0, true, HUGE_VALUE, false); }
    inline MatrixProperty *createBondNormalStrength(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "bondNormalStrength", caller, 0.0, true, HUGE_VALUE, false); }
    inline MatrixProperty *createBondShearStrength(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "bondShearStrength", caller, 0.0, true, HUGE_VALUE, false); }
    inline MatrixProperty *createBondRadiusMultiplier(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "bondRadiusMultiplier", caller, 0.0, true, 1.0, false); }
    // 1: contacts of these two types may bond, 0: never (e.g. particle-nozzle)
    inline MatrixProperty *createBondFormation(PropertyRegistry &r, const char *caller, bool)
    {
        MatrixProperty *m = typePairTable(r, "bondFormation", caller, 0.0, false, 1.0, false);
        for (int i = 1; i < m->rows; i++)
            for (int j = 1; j < m->cols; j++)
                if (m->data[i][j] != 0.0 && m->data[i][j] != 1.0)
                    r.getLAMMPS()->error->all(FLERR, "bondFormation entries must be 0 or 1 (needed by cohesion_model bond)");
        return m;
    }
    // cement-paste coat: contact sphere = physical sphere + offset [m]
    inline VectorProperty *createContactRadiusOffset(PropertyRegistry &r, const char *caller, bool)
    { return typeTable(r, "contactRadiusOffset", caller, 0.0, false, 1.0, true); }

    // bond spring damping: fraction of the critical damping of each bond mode [-]
    inline MatrixProperty *createBondDampingRatio(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "bondDampingRatio", caller, 0.0, false, HUGE_VALUE, false); }

    // Paste film (cohesion_model_paste.h), per material pair
    // 1: the two types have paste between them (e.g. aggregate-aggregate, aggregate-sprayed wall)
    inline MatrixProperty *createPasteContact(PropertyRegistry &r, const char *caller, bool)
    {
        MatrixProperty *m = typePairTable(r, "pasteContact", caller, 0.0, false, 1.0, false);
        for (int i = 1; i < m->rows; i++)
            for (int j = 1; j < m->cols; j++)
                if (m->data[i][j] != 0.0 && m->data[i][j] != 1.0)
                    r.getLAMMPS()->error->all(FLERR, "pasteContact entries must be 0 or 1 (needed by cohesion_model paste)");
        return m;
    }
    // plastic viscosity of the paste [Pa s]
    inline MatrixProperty *createPasteViscosity(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "pasteViscosity", caller, 0.0, false, HUGE_VALUE, false); }
    // yield stress of the paste bridge [Pa]
    inline MatrixProperty *createPasteYieldStress(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "pasteYieldStress", caller, 0.0, false, HUGE_VALUE, false); }
    // smallest film thickness of the squeeze film (asperities, fine sand) [m]
    inline MatrixProperty *createPasteRoughness(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "pasteRoughness", caller, 0.0, true, 1.0, true); }
    // gap over which the film forces act [m]
    inline MatrixProperty *createPasteFilmRange(PropertyRegistry &r, const char *caller, bool)
    { return typePairTable(r, "pasteFilmRange", caller, 0.0, true, 1.0, true); }

    /* ------------------------------------------------------------------
       Intact bonds per particle, fix property/atom "bondCount" (3 columns):
       [0] bonds to particles, recounted in every force pass of the pair style;
       [1] bonds to walls, recounted by the wall models; valid only while
       [2] (the pass stamp of column 1) is from the current step.
    ------------------------------------------------------------------ */

    inline double passStamp(LAMMPS_NS::LAMMPS *lmp)
    { return 2.0 * double(lmp->update->ntimestep) + (lmp->update->setupflag ? 1.0 : 0.0); }

    inline LAMMPS_NS::FixPropertyAtom *findBondCount(LAMMPS_NS::LAMMPS *lmp)
    {
        return static_cast<LAMMPS_NS::FixPropertyAtom *>(
            lmp->modify->find_fix_property("bondCount", "property/atom", "vector", 3, 0, "bond model", false));
    }

    // one intact bond (or paste link) of particle i with j (j < 0: a wall) in this
    // force pass; ghosts are counted by their owner
    inline void countLink(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixPropertyAtom *bondCount, int i, int j)
    {
        double **n = bondCount->array_atom;
        if (j >= 0)
        {
            n[i][0] += 1.0;
            if (j < lmp->atom->nlocal) n[j][0] += 1.0;
            return;
        }
        const double stamp = passStamp(lmp);
        if (n[i][2] != stamp)
        {
            n[i][1] = 0.0;
            n[i][2] = stamp;
        }
        n[i][1] += 1.0;
    }

    // the pair pass recounts the particle-particle links of all owned particles
    inline void resetPairLinks(LAMMPS_NS::LAMMPS *lmp, LAMMPS_NS::FixPropertyAtom *bondCount)
    {
        double **count = bondCount->array_atom;
        const int nlocal = lmp->atom->nlocal;
        for (int i = 0; i < nlocal; i++) count[i][0] = 0.0;
    }

    // the bondCount fix, created by the pair style's bond or paste model
    inline void addBondCount(LAMMPS_NS::LAMMPS *lmp, const char *caller)
    {
        if (findBondCount(lmp)) return;
        const char *args[11] = {"bondCount_", "all", "property/atom", "bondCount", "vector",
                                "no", "no", "no", "0", "0", "-1"};
        lmp->modify->add_fix_property_atom(11, const_cast<char **>(args), caller);
    }

    inline int intactBonds(LAMMPS_NS::LAMMPS *lmp, const LAMMPS_NS::FixPropertyAtom *bondCount, int i)
    {
        if (!bondCount) return 0;
        const double *c = bondCount->array_atom[i];
        const double wall = (c[2] >= 2.0 * double(lmp->update->ntimestep)) ? c[1] : 0.0;
        return int(c[0] + wall + 0.5);
    }
}

#endif
