/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    The scene's sprayed wall and its near-wall zone, as every style of ours
    sees them (SPEC sections 4 and 6): the wall is the plane x = sprayedWallX
    with its normal -x into the domain (the jet runs along +x), and the zone
    is the slab within bondingZone of it,

        distance(p) = sprayedWallX - p_x,   p in the zone iff distance(p) <= bondingZone.

    Bonds form and the paste acts in the zone (cohesion models "bond" and
    "paste", at the middle of the two centres, or the particle's centre for a
    wall); a particle that has arrived and leaves it unbonded has rebounded,
    and rebound planes lie at distances d from the wall (fix collision/events).

    The two numbers come from the fix property/global scalars sprayedWallX
    and bondingZone, which the walls.lmp of each scene sets from the generated
    variables ${geometry_wallDistance} and ${bonds_bondingZone}. Contact
    models connect through their property registry, fixes read them at init.
    A scene with another wall orientation changes this header only.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifndef SPRAYED_WALL_ZONE_H_
#define SPRAYED_WALL_ZONE_H_

#include "fix_property_global.h"
#include "lammps.h"
#include "modify.h"
#include "property_registry.h"
#include "shotcrete_model_params.h"

namespace SHOTCRETE_PARAMS
{
    inline ScalarProperty *createSprayedWallX(PropertyRegistry &r, const char *caller, bool)
    { return scalar(r, "sprayedWallX", caller, -HUGE_VALUE, false, HUGE_VALUE, false); }
    inline ScalarProperty *createBondingZone(PropertyRegistry &r, const char *caller, bool)
    { return scalar(r, "bondingZone", caller, 0.0, true, HUGE_VALUE, false); }

    class SprayedWallZone
    {
    public:
        SprayedWallZone() : wallX_(0.0), depth_(0.0) {}

        // contact models (connectToProperties)
        void connect(PropertyRegistry &registry, const char *caller)
        {
            registry.registerProperty("sprayedWallX", &createSprayedWallX);
            registry.registerProperty("bondingZone", &createBondingZone);
            registry.connect("sprayedWallX", wallX_, caller);
            registry.connect("bondingZone", depth_, caller);
        }

        // fixes (init): the same tables, the same checks
        void read(LAMMPS_NS::LAMMPS *lmp, const char *caller)
        {
            wallX_ = table(lmp, "sprayedWallX", caller);
            depth_ = table(lmp, "bondingZone", caller);
            checkRange(lmp, "bondingZone", "", depth_, 0.0, true, HUGE_VALUE, false, caller);
        }

        // distance of point p from the wall, > 0 in front of it [m]
        double distance(const double *p) const { return wallX_ - p[0]; }
        // speed of velocity v away from the wall (along its normal) [m/s]
        double awaySpeed(const double *v) const { return -v[0]; }
        bool contains(const double *p) const { return distance(p) <= depth_; }

        // a contact of particles i and j (j < 0: of i with a wall) is in the zone where
        // the middle of the two centres is (the centre of i for a wall)
        bool containsContact(double **x, int i, int j) const
        {
            if (j < 0) return contains(x[i]);
            const double middle[3] = {0.5 * (x[i][0] + x[j][0]), 0.5 * (x[i][1] + x[j][1]),
                                      0.5 * (x[i][2] + x[j][2])};
            return contains(middle);
        }

    private:
        double wallX_, depth_;

        static double table(LAMMPS_NS::LAMMPS *lmp, const char *name, const char *caller)
        {
            return static_cast<LAMMPS_NS::FixPropertyGlobal *>(
                lmp->modify->find_fix_property(name, "property/global", "scalar", 0, 0, caller))
                ->compute_scalar();
        }
    };
}

#endif
