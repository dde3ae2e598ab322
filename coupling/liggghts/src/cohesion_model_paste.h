/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    Cohesion model "paste": the fresh-concrete paste between coated
    aggregate particles, and between a particle and the sprayed wall (SPEC
    section 4; docs/dem_models.md gives the derivation and the choice). A
    Bingham paste (yield stress sigma_y, plastic viscosity mu_p) acts through
    two forces along the line of centres, added to the plain contact
    (Hertz-Mindlin, its damping, friction and rolling resistance unchanged):

    - a squeeze-film dashpot, F = -c v_n, while the bodies do not touch and
      their gap g is below the film range h_f (0 < g < h_f). Its coefficient
      is the Reynolds squeeze-film force 6 pi mu_p R*^2 v / g averaged over
      the paste layer, from the coats' thickness h_L = offset_i + offset_j
      down to the roughness h_a, and applied over h_f:
          c = 6 pi mu_p R*^2 ln(h_L / h_a) / h_f,
      so that crossing the film costs the same momentum as the full Reynolds
      film, D = c h_f / m* = 6 pi mu_p R*^2 ln(h_L/h_a) / m*, whatever the
      speed (Ennis, Tardos & Pfeffer 1991, Powder Technol. 65, 257), without
      the 1/g stiffness of the exact law;
    - the yield-stress adhesion of the paste bridge, a constant attraction
          F_a = 2 pi sigma_y R* h_L
      (the yield stress over the wetted disc, radius^2 = 2 R* h_L, of a coat
      of thickness h_L), while g < h_f, touching or not: a particle at rest
      in contact presses on its partner with F_a, which sets its friction
      and rolling resistance (Coulomb mu F_a, epsd2 mu_r R* F_a), and it
      comes off under a pull above F_a.

    Both are forces of position in the film (a film of fixed thickness gives
    the same momentum whatever the step): each step charges them on the part
    of the step's path, [g - |v_n| dt/2, g + |v_n| dt/2], that lies in the
    film (0 < g < h_f for the dashpot, g < h_f for the adhesion), so that a
    particle crossing the film in a few steps still loses exactly c h_f of
    momentum. Pairs and walls are reached up to h_f + maxSpeed dt / 2 for
    that (setting pasteMaxSpeed, default 50 m/s).

    Both act only between types with pasteContact 1 and in the near-wall
    zone (sprayed_wall_zone.h: the middle of the two centres, or the
    particle's centre for a wall), so the jet does not clump. The model
    keeps no per-contact state of its own: its cost is the film range h_f
    added to the contact distance (patch 0002) and a few operations per
    contact. With surface model "events" (fix collision/events) it keeps the
    state of each pair's coat encounter (the steps in which the paste acts,
    7 history slots) and reports those in which the bodies did not touch
    (kinds 11-13, docs/formats.md).

    Capture (docs/dem_models.md): a particle entering the film at normal speed
    v0 reaches contact at v1 (approach against c, helped by F_a), leaves
    the plain contact at e v1 (restitution e of the Hertz model) and escapes
    the film only if e v1 exceeds the speed v* that the film stops within h_f
    (against c and F_a). Without adhesion: stick iff v0 <= D (1 + 1/e), the
    viscous Stokes criterion St <= (1 + 1/e) ln(h_L/h_a) of Ennis et al.
    The paste only ever takes energy from an impact (the dashpot dissipates;
    the adhesion gives F_a h_f on the way in and takes it back on the way
    out after the contact has lost 1 - e^2 of the kinetic energy).

    Material tables (fix property/global, peratomtypepair unless noted):
    pasteContact (0/1), pasteViscosity [Pa s], pasteYieldStress [Pa],
    pasteRoughness [m], pasteFilmRange [m]; contactRadiusOffset [m]
    (peratomtype: the coat thickness), sprayedWallX and bondingZone
    (scalars, sprayed_wall_zone.h). Particles with a paste link (touching or within the film of
    a paste contact) are counted in fix property/atom bondCount, as the
    bond model counts intact bonds: that is what "deposited" and "unbonded"
    mean to fix collision/events and dump particles/vtk.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_PASTE,paste,41)
#else
#ifndef COHESION_MODEL_PASTE_H_
#define COHESION_MODEL_PASTE_H_

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>
#include "atom.h"
#include "contact_models.h"
#include "cohesion_model_base.h"
#include "fix_collision_events.h"
#include "fix_property_atom.h"
#include "math_extra_liggghts.h"
#include "modify.h"
#include "neighbor.h"
#include "shotcrete_model_params.h"
#include "sprayed_wall_zone.h"
#include "update.h"

namespace LIGGGHTS {
namespace ContactModels
{
  template<>
  class CohesionModel<COHESION_PASTE> : public CohesionModelBase
  {
  public:
    CohesionModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
        CohesionModelBase(lmp, hsetup, cmb),
        isWall_(cmb->is_wall()),
        contact_(NULL), viscosity_(NULL), yieldStress_(NULL), roughness_(NULL), range_(NULL),
        offset_(NULL), maxSpeed_(50.0), nTypes_(0),
        coatOffset_(-1), bondCount_(NULL), links_(NULL), nlocal_(0), events_(NULL)
    {
        // coat encounters are tracked where collisions are (surface model "events",
        // constructed before this model)
        if (!isWall_ && cmb->get_history_offset("eventLastStep") >= 0)
            coatOffset_ = FixCollisionEvents::addHistory(hsetup, true);
    }

    void registerSettings(Settings & settings)
    { settings.registerDoubleSetting("pasteMaxSpeed", maxSpeed_, 50.0); }

    void postSettings(IContactHistorySetup *, ContactModelBase *)
    {
        if (maxSpeed_ <= 0.0) error->all(FLERR, "cohesion model paste: pasteMaxSpeed must be > 0 (m/s)");
        // as in cohesion model bond: only the pair style may add the fix here
        if (!isWall_) SHOTCRETE_PARAMS::addBondCount(lmp, "cohesion_model paste");
    }

    void connectToProperties(PropertyRegistry & registry)
    {
        const char *caller = "cohesion_model paste";
        registry.registerProperty("pasteContact", &SHOTCRETE_PARAMS::createPasteContact);
        registry.registerProperty("pasteViscosity", &SHOTCRETE_PARAMS::createPasteViscosity);
        registry.registerProperty("pasteYieldStress", &SHOTCRETE_PARAMS::createPasteYieldStress);
        registry.registerProperty("pasteRoughness", &SHOTCRETE_PARAMS::createPasteRoughness);
        registry.registerProperty("pasteFilmRange", &SHOTCRETE_PARAMS::createPasteFilmRange);
        registry.registerProperty("contactRadiusOffset", &SHOTCRETE_PARAMS::createContactRadiusOffset);
        registry.connect("pasteContact", contact_, caller);
        registry.connect("pasteViscosity", viscosity_, caller);
        registry.connect("pasteYieldStress", yieldStress_, caller);
        registry.connect("pasteRoughness", roughness_, caller);
        registry.connect("pasteFilmRange", range_, caller);
        registry.connect("contactRadiusOffset", offset_, caller);
        zone_.connect(registry, caller);
        if (force->cg_active()) error->cg(FLERR, caller);

        events_ = static_cast<FixCollisionEvents *>(modify->find_fix_style("collision/events", 0));
        if (events_ && coatOffset_ >= 0) events_->registerCoatPairHistory(coatOffset_);
        bondCount_ = SHOTCRETE_PARAMS::findBondCount(lmp);
        if (!bondCount_)
            error->all(FLERR, "cohesion model paste in fix wall/gran needs fix property/atom bondCount: use "
                              "cohesion paste in pair_style gran too, or define "
                              "'fix bondCount all property/atom bondCount vector no no no 0 0 -1'");

        // per type pair, in one table (no per-call lookups through the property
        // tables): h_f, the reach h_f + maxSpeed dt / 2 (connectToProperties runs at
        // every run's init, after a change of the step), c / R*^2 and F_a / R*; the
        // lubrication log ln(h_L / h_a) must be positive where paste acts
        const int n = registry.max_type();
        nTypes_ = n;
        pairs_.assign((n + 1) * (n + 1), PairTable());
        const double margin = 0.5 * maxSpeed_ * update->dt;
        double range = 0.0;
        for (int a = 1; a <= n; a++)
            for (int b = 1; b <= n; b++)
            {
                if (contact_[a][b] == 0.0) continue;
                const double layer = offset_[a] + offset_[b];
                if (layer <= roughness_[a][b])
                {
                    std::ostringstream msg;
                    msg << "pasteRoughness (types " << a << " " << b << ") = " << roughness_[a][b]
                        << " must be below the paste layer contactRadiusOffset_" << a << " + contactRadiusOffset_"
                        << b << " = " << layer << " (needed by cohesion_model paste)";
                    error->all(FLERR, msg.str().c_str());
                }
                range = std::max(range, range_[a][b]);
                PairTable & t = pairs_[a * (n + 1) + b];
                t.active = true;
                t.range = range_[a][b];
                t.reach = range_[a][b] + margin;
                t.dampingPerArea = 6.0 * M_PI * viscosity_[a][b] * log(layer / roughness_[a][b]) / range_[a][b];
                t.adhesionPerRadius = 2.0 * M_PI * yieldStress_[a][b] * layer;
            }
        // pairs (and walls) whose step path reaches into the film must reach
        // surfacesClose; the model keeps no history, so nothing else is needed
        neighbor->register_contact_dist_extra(range + margin);
    }

    void beginPass(SurfacesIntersectData & sidata, ForceData &, ForceData &)
    {
        if (isWall_ || !sidata.computeflag) return;
        SHOTCRETE_PARAMS::resetPairLinks(lmp, bondCount_);
        // the pass counts particle-particle links here (countLink without its lookups)
        links_ = bondCount_->array_atom;
        nlocal_ = atom->nlocal;
    }

    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

    // touching: the adhesion (and the film dashpot for the part of a step spent in the
    // film just before or after touching); the plain contact carries the rest
    void surfacesIntersect(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
        const PairTable & t = pairs_[sidata.itype * (nTypes_ + 1) + sidata.jtype];
        if (!t.active) return;
        const int j = isWall_ ? -1 : sidata.j;
        if (!zone_.containsContact(atom->x, sidata.i, j)) return;
        const double rEff = isWall_ ? sidata.radi : sidata.radi * sidata.radj / sidata.radsum;
        double Fn;
        film(t, -sidata.deltan, sidata.vn, rEff, Fn);
        apply(Fn, sidata.en, i_forces, j_forces);
        if (sidata.computeflag) link(sidata.i, j);
        encounter(sidata, j, -sidata.deltan, sidata.vn, sidata.en, sidata.r, Fn, true);
    }

    inline void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

    // within the film range, not touching: adhesion and the film dashpot
    void surfacesClose(SurfacesCloseData & scdata, ForceData & i_forces, ForceData & j_forces)
    {
        // set again below by the encounter if the paste acts
        if (coatOffset_ >= 0 && scdata.contact_flags) *scdata.contact_flags &= ~CONTACT_COHESION_MODEL;
        const PairTable & t = pairs_[scdata.itype * (nTypes_ + 1) + scdata.jtype];
        if (!t.active) return;
        double en[3], r, gap, rEff;
        int j;
        if (isWall_)
        {
            // fix wall/gran hands over full intersect data with r and en set
            const SurfacesIntersectData & sidata = static_cast<const SurfacesIntersectData &>(scdata);
            r = sidata.r;
            gap = r - scdata.radi;
            if (gap >= t.reach) return;
            if (!zone_.containsContact(atom->x, scdata.i, -1)) return;
            vectorCopy3D(sidata.en, en);
            rEff = scdata.radi;
            j = -1;
        }
        else
        {
            // beyond the reach (most pairs of the contact distance with surface model
            // "events"), or outside the zone: no square root
            const double reachSum = scdata.radsum + t.reach;
            if (scdata.rsq >= reachSum * reachSum) return;
            j = scdata.j;
            if (!zone_.containsContact(atom->x, scdata.i, j)) return;
            r = sqrt(scdata.rsq);
            gap = r - scdata.radsum;
            const double rinv = 1.0 / r;
            vectorScalarMult3D(scdata.delta, rinv, en);
            rEff = scdata.radi * scdata.radj / scdata.radsum;
        }
        const double vn = (scdata.v_i[0] - scdata.v_j[0]) * en[0] + (scdata.v_i[1] - scdata.v_j[1]) * en[1] +
                          (scdata.v_i[2] - scdata.v_j[2]) * en[2];
        double Fn;
        if (!film(t, gap, vn, rEff, Fn)) return;
        apply(Fn, en, i_forces, j_forces);
        scdata.has_force_update = true;
        if (scdata.computeflag && gap < t.range) link(scdata.i, j);
        encounter(scdata, j, gap, vn, en, r, Fn, false);
    }

  private:
    // the constants of one type pair (connectToProperties)
    struct PairTable
    {
        PairTable() : active(false), range(0.0), reach(0.0), dampingPerArea(0.0), adhesionPerRadius(0.0) {}
        bool active;               // pasteContact 1
        double range;              // h_f
        double reach;              // h_f + maxSpeed dt / 2: the farthest gap visited
        double dampingPerArea;     // c / R*^2
        double adhesionPerRadius;  // F_a / R*
    };

    const bool isWall_;
    double **contact_, **viscosity_, **yieldStress_, **roughness_, **range_;
    double *offset_;
    SHOTCRETE_PARAMS::SprayedWallZone zone_;
    double maxSpeed_;
    int nTypes_;
    std::vector<PairTable> pairs_;     // [a * (nTypes_ + 1) + b]
    int coatOffset_;                   // the coat encounter's history slots, -1: none
    FixPropertyAtom *bondCount_;
    double **links_;                   // bondCount's array in this pair pass (beginPass)
    int nlocal_;
    FixCollisionEvents *events_;

    // a paste link of i with j (j < 0: a wall): SHOTCRETE_PARAMS::countLink, the pair
    // pass with the array and nlocal of its beginPass
    inline void link(int i, int j)
    {
        if (j < 0)
        {
            SHOTCRETE_PARAMS::countLink(lmp, bondCount_, i, j);
            return;
        }
        links_[i][0] += 1.0;
        if (j < nlocal_) links_[j][0] += 1.0;
    }

    // a step in which the paste acted: the coat encounter of fix collision/events (its
    // history is kept over re-neighbouring while the paste acts). While the bodies touch
    // (touching) only the contact's first step is reported: an encounter that holds a
    // contact is not coat-only and is not written, and an encounter that starts in the
    // step after a contact continues it (FixCollisionEvents::coatPairTouch).
    inline void encounter(SurfacesCloseData & data, int j, double gap, double vn, const double *en,
                          double r, double Fn, bool touching)
    {
        if (!events_ || !(data.computeflag && data.shearupdate)) return;
        if (isWall_)
        {
            const int wall = events_->wallIndex(data.fix_mesh);
            if (wall < 0) return;
            if (touching) events_->coatWallTouch(wall, data.i, en, r, vn, fabs(Fn));
            else events_->coatWallStep(wall, data.i, en, r, vn, fabs(Fn), true);
        }
        else if (coatOffset_ >= 0 && data.contact_history)
        {
            double *coat = &data.contact_history[coatOffset_];
            if (touching)
                events_->coatPairTouch(data.i, j, en, data.radi + 0.5 * gap, vn, fabs(Fn), coat);
            else
            {
                if (data.contact_flags) *data.contact_flags |= CONTACT_COHESION_MODEL;
                events_->coatPairStep(data.i, j, en, data.radi + 0.5 * gap, vn, fabs(Fn), coat, true);
            }
        }
    }

    // Length of [lo, hi] inside [from, to].
    static inline double inside(double lo, double hi, double from, double to)
    { return std::max(0.0, std::min(hi, to) - std::max(lo, from)); }

    // The film force Fn at gap g (< 0: overlap) and normal velocity vn (dg/dt): the
    // dashpot on the share of the step's path [g - |vn| dt/2, g + |vn| dt/2] inside
    // (0, h_f), the adhesion on its share below h_f. Returns whether any acted.
    // The common cases first: a step wholly in the overlap (a resting contact of a
    // deposit: adhesion only), wholly beyond h_f, wholly in the film; the shares of a
    // step that crosses 0 or h_f as before (the same values up to round-off).
    inline bool film(const PairTable & t, double g, double vn, double rEff, double & Fn) const
    {
        const double h = t.range;
        const double half = 0.5 * fabs(vn) * update->dt;
        const double lo = g - half, hi = g + half;
        if (lo >= h)
        {
            Fn = 0.0;
            return false;
        }
        const double adhesion = t.adhesionPerRadius * rEff;
        if (hi <= 0.0)
        {
            Fn = -adhesion;
            return true;
        }
        const double damping = t.dampingPerArea * rEff * rEff;
        if (lo >= 0.0 && hi <= h)
        {
            // half > 0 here unless g is exactly 0 or h_f with vn = 0, where the dashpot is 0
            Fn = -damping * vn - adhesion;
            return true;
        }
        double inFilm, belowRange;
        if (half > 0.0)
        {
            const double share = 1.0 / (2.0 * half);
            inFilm = inside(lo, hi, 0.0, h) * share;
            belowRange = (std::min(hi, h) - lo) * share;
        }
        else
        {
            inFilm = (g > 0.0 && g < h) ? 1.0 : 0.0;
            belowRange = 1.0;
        }
        Fn = -inFilm * damping * vn - belowRange * adhesion;
        return true;
    }

    // a normal force Fn along en on i (Fn > 0 pushes the bodies apart), opposite on j
    inline void apply(double Fn, const double *en, ForceData & i_forces, ForceData & j_forces) const
    {
        vectorAddMultiple3D(i_forces.delta_F, Fn, en, i_forces.delta_F);
        if (!isWall_) vectorAddMultiple3D(j_forces.delta_F, -Fn, en, j_forces.delta_F);
    }
  };
}
}
#endif // COHESION_MODEL_PASTE_H_
#endif
