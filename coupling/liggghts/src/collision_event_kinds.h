/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    The event kinds of fix collision/events, the one table of them: the
    enum of the styles and the "kinds" object of the event file's header
    are both made from it, and the post-processing reads the kinds from
    that header (docs/formats.md describes each kind).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifndef COLLISION_EVENT_KINDS_H_
#define COLLISION_EVENT_KINDS_H_

#include <sstream>
#include <string>

// KIND(enum name, number, name in the file)
#define COLLISION_EVENT_KINDS(KIND)                                      \
    KIND(PARTICLE_PARTICLE, 1, "particleParticle")                       \
    KIND(PARTICLE_NOZZLE_WALL, 2, "particleNozzleWall")                  \
    KIND(PARTICLE_SPRAYED_WALL, 3, "particleSprayedWall")                \
    KIND(BOND_FORMED, 4, "bondFormed")                                   \
    KIND(BOND_BROKEN, 5, "bondBroken")                                   \
    KIND(FIRST_SPRAYED_WALL_CONTACT, 6, "firstSprayedWallContact")       \
    KIND(ARRIVED, 7, "arrived")                                          \
    KIND(REBOUNDED, 8, "rebounded")                                      \
    KIND(LEFT_DOMAIN, 9, "leftDomain")                                   \
    KIND(REBOUND_PLANE_CROSSING, 10, "reboundPlaneCrossing")             \
    KIND(COAT_PARTICLE_PARTICLE, 11, "coatOnlyParticleParticle")         \
    KIND(COAT_NOZZLE_WALL, 12, "coatOnlyNozzleWall")                     \
    KIND(COAT_SPRAYED_WALL, 13, "coatOnlySprayedWall")

namespace CollisionEventKinds
{
#define COLLISION_EVENT_KIND_ENUM(name, number, text) name = number,
    enum Kind { COLLISION_EVENT_KINDS(COLLISION_EVENT_KIND_ENUM) };
#undef COLLISION_EVENT_KIND_ENUM

    // {"1": "particleParticle", ...}: the header's "kinds" object
    inline std::string json()
    {
        std::ostringstream out;
        const char *sep = "{";
#define COLLISION_EVENT_KIND_JSON(name, number, text) \
        out << sep << "\"" << number << "\": \"" << text << "\""; sep = ", ";
        COLLISION_EVENT_KINDS(COLLISION_EVENT_KIND_JSON)
#undef COLLISION_EVENT_KIND_JSON
        out << "}";
        return out.str();
    }
}

#endif
