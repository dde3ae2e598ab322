/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    Cohesion model "bond": the bonded contact of SPEC section 4 (seed 001
    eqs. 7-12, in the standard parallel-bond form of Potyondy & Cundall
    2004, Int. J. Rock Mech. Min. Sci. 41, 1329), for particle pairs
    (pair_style gran) and particle-wall contacts (fix wall/gran).

    Formation: the contact spheres (physical radius + contactRadiusOffset of
    the type) overlap, bondFormation of the two types is 1, the bond midpoint
    lies in the near-wall zone (sprayed_wall_zone.h), and the
    contact has no bond yet (a broken bond re-forms only after the contact
    spheres have separated). All meshes of a fix wall/gran share one model:
    give the sprayed wall and the nozzle their own atom types, and
    bondFormation decides which of them bonds.
    Loads start at zero and grow incrementally with the relative motion at
    the contact point (v_n, v_t, w_n, w_t of particle i relative to j):
        dFn = -v_n S_n A dt       dFt = -v_t S_t A dt
        dMn = -w_n S_t J dt       dMt = -w_t S_n (J/2) dt
    A = pi R_B^2, J = pi R_B^4 / 2, R_B = lambda min(R_i, R_j) (R_i for a
    wall). Fn > 0 is compression. Ft and Mt are kept perpendicular to the
    current normal (projected, length kept). Breakage when
        -Fn/A + 2 |Mt| R_B / J >= sigma_max  or  |Ft|/A + |Mn| R_B / J >= tau_max.
    The normal spring carries tension only (Fn <= 0): the paste yields in
    compression and hands compression over to Hertz, so a bond that forms
    when the coats first touch stores no energy on the approach (SPEC
    section 4; the undamped compressive bond returned the impact energy).
    Every spring has a dashpot in parallel, zeta times the critical damping
    of its mode (bondDampingRatio): c_n = 2 zeta sqrt(m* k_n) (normal, while
    in tension), c_t = 2 zeta sqrt(m* k_t), c_tw = 2 zeta sqrt(I* k_tw),
    c_b = 2 zeta sqrt(I* k_b), with k_n = S_n A, k_t = S_t A, k_tw = S_t J,
    k_b = S_n J/2, m* and I* = 2/5 m R^2 the pair's effective mass and moment
    of inertia (m_i, I_i for a wall). The dashpot forces are not stored and
    do not enter the breakage criterion (the spring loads are the bond's).
    Loads act on i as F = Fn n + Ft, M = Mn n + Mt - cri n x Ft (and the
    opposite force, -M - crj n x Ft on j). The bond acts whether or not the
    physical spheres overlap (Hertz acts in addition when they do); with
    tangential model "history/bonded" friction does not slip while bonded.

    Material tables (fix property/global): bondNormalStiffness,
    bondTangentialStiffness, bondNormalStrength, bondShearStrength,
    bondRadiusMultiplier, bondDampingRatio, bondFormation (peratomtypepair), contactRadiusOffset
    (peratomtype), sprayedWallX and bondingZone (scalar, sprayed_wall_zone.h). Per-contact
    history: bondState (0 none, 1 intact, 2 broken), bondFn, bondFt_xyz,
    bondMn, bondMt_xyz, bondFormationTime. Intact bonds per particle: fix
    property/atom bondCount (see shotcrete_model_params.h).

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifdef COHESION_MODEL
COHESION_MODEL(COHESION_BOND,bond,40)
#else
#ifndef COHESION_MODEL_BOND_H_
#define COHESION_MODEL_BOND_H_

#include <algorithm>
#include <cmath>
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
  namespace BondHistory
  {
    enum { STATE = 0, FN, FT, MN = FT + 3, MT, FORMATION_TIME = MT + 3, SIZE };
    const double NONE = 0.0, INTACT = 1.0, BROKEN = 2.0;
  }

  template<>
  class CohesionModel<COHESION_BOND> : public CohesionModelBase
  {
    // one contact as the bond sees it; j < 0 for a wall
    struct Contact
    {
      int i, j, itype, jtype;
      double radi, radj, r, cri, crj;
      const double *en, *v_i, *v_j, *omega_i, *omega_j;
      const Fix *mesh;   // wall mesh, NULL for a pair
    };

  public:
    CohesionModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
        CohesionModelBase(lmp, hsetup, cmb),
        isWall_(cmb->is_wall()),
        Sn_(NULL), St_(NULL), sigmaMax_(NULL), tauMax_(NULL), lambda_(NULL), zeta_(NULL), formation_(NULL),
        offset_(NULL), coatOffset_(-1),
        bondCount_(NULL),
        events_(NULL)
    {
        using namespace BondHistory;
        static const char *const names[SIZE] = {
            "bondState", "bondFn", "bondFt_x", "bondFt_y", "bondFt_z", "bondMn",
            "bondMt_x", "bondMt_y", "bondMt_z", "bondFormationTime"};
        // vectors in the frame of i flip sign when the pair is seen from j
        for (int s = 0; s < SIZE; s++)
        {
            const bool flips = (s >= FT && s < FT + 3) || (s >= MT && s < MT + 3);
            const int offset = hsetup->add_history_value(names[s], flips ? "1" : "0");
            if (s == STATE) historyOffset_ = offset;
        }
        cmb->add_history_offset("bondState", historyOffset_);
        // the bond's encounters are tracked where collisions are (surface model "events",
        // constructed before this model): fix collision/events kinds 11-13
        if (!isWall_ && cmb->get_history_offset("eventLastStep") >= 0)
            coatOffset_ = FixCollisionEvents::addHistory(hsetup, true);
    }

    void registerSettings(Settings &) {}

    void postSettings(IContactHistorySetup *, ContactModelBase *)
    {
        // a fix may only be added here for the pair style: fix wall/gran calls this
        // from its constructor, while the fix list is being extended
        if (!isWall_) SHOTCRETE_PARAMS::addBondCount(lmp, "cohesion_model bond");
    }

    void connectToProperties(PropertyRegistry & registry)
    {
        const char *caller = "cohesion_model bond";
        registry.registerProperty("bondNormalStiffness", &SHOTCRETE_PARAMS::createBondNormalStiffness);
        registry.registerProperty("bondTangentialStiffness", &SHOTCRETE_PARAMS::createBondTangentialStiffness);
        registry.registerProperty("bondNormalStrength", &SHOTCRETE_PARAMS::createBondNormalStrength);
        registry.registerProperty("bondShearStrength", &SHOTCRETE_PARAMS::createBondShearStrength);
        registry.registerProperty("bondRadiusMultiplier", &SHOTCRETE_PARAMS::createBondRadiusMultiplier);
        registry.registerProperty("bondDampingRatio", &SHOTCRETE_PARAMS::createBondDampingRatio);
        registry.registerProperty("bondFormation", &SHOTCRETE_PARAMS::createBondFormation);
        registry.registerProperty("contactRadiusOffset", &SHOTCRETE_PARAMS::createContactRadiusOffset);
        registry.connect("bondNormalStiffness", Sn_, caller);
        registry.connect("bondTangentialStiffness", St_, caller);
        registry.connect("bondNormalStrength", sigmaMax_, caller);
        registry.connect("bondShearStrength", tauMax_, caller);
        registry.connect("bondRadiusMultiplier", lambda_, caller);
        registry.connect("bondDampingRatio", zeta_, caller);
        registry.connect("bondFormation", formation_, caller);
        registry.connect("contactRadiusOffset", offset_, caller);
        zone_.connect(registry, caller);
        if (force->cg_active()) error->cg(FLERR, caller);

        bondCount_ = SHOTCRETE_PARAMS::findBondCount(lmp);
        if (!bondCount_)
            error->all(FLERR, "cohesion model bond in fix wall/gran needs fix property/atom bondCount: use "
                              "cohesion bond in pair_style gran too, or define "
                              "'fix bondCount all property/atom bondCount vector no no no 0 0 -1'");
        events_ = static_cast<FixCollisionEvents *>(modify->find_fix_style("collision/events", 0));
        if (events_ && coatOffset_ >= 0) events_->registerCoatPairHistory(coatOffset_);

        // bonded pairs must stay in the neighbour list (and their history must survive
        // re-neighbouring) up to breakage: the contact-sphere gap plus the pure-tension
        // elongation at break, 10 % margin (contact distance = radsum + extra, patch 0002)
        const int n = registry.max_type();
        double extra = 0.0;
        for (int a = 1; a <= n; a++)
            for (int b = 1; b <= n; b++)
                extra = std::max(extra, offset_[a] + offset_[b] + sigmaMax_[a][b] / Sn_[a][b]);
        neighbor->register_contact_dist_extra(1.1 * extra);
    }

    void beginPass(SurfacesIntersectData & sidata, ForceData &, ForceData &)
    {
        // the pair pass recounts the particle-particle bonds of all owned particles
        if (isWall_ || !sidata.computeflag) return;
        SHOTCRETE_PARAMS::resetPairLinks(lmp, bondCount_);
    }

    void endPass(SurfacesIntersectData &, ForceData &, ForceData &) {}

    void surfacesIntersect(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
        if (!sidata.contact_history) return;
        Contact c;
        c.i = sidata.i;
        c.j = isWall_ ? -1 : sidata.j;
        c.itype = sidata.itype;
        c.jtype = sidata.jtype;
        c.radi = sidata.radi;
        c.radj = isWall_ ? 0.0 : sidata.radj;
        c.r = sidata.r;
        c.en = sidata.en;
        c.cri = isWall_ ? sidata.r : sidata.cri;
        c.crj = isWall_ ? 0.0 : sidata.crj;
        c.v_i = sidata.v_i;
        c.v_j = sidata.v_j;
        c.omega_i = sidata.omega_i;
        c.omega_j = isWall_ ? NULL : sidata.omega_j;
        c.mesh = isWall_ ? sidata.fix_mesh : NULL;
        step(c, sidata.contact_history, sidata.computeflag,
             sidata.computeflag && sidata.shearupdate, i_forces, j_forces);
        markContact(sidata.contact_flags, sidata.contact_history[historyOffset_]);
    }

    inline void endSurfacesIntersect(SurfacesIntersectData &, ForceData &, ForceData &) {}

    // separated contacts: bonds stretched beyond touching, and formation across the gap
    void surfacesClose(SurfacesCloseData & scdata, ForceData & i_forces, ForceData & j_forces)
    {
        if (!scdata.contact_history) return;
        double * const h = &scdata.contact_history[historyOffset_];
        Contact c;
        double en[3];
        c.i = scdata.i;
        c.itype = scdata.itype;
        c.jtype = scdata.jtype;
        c.radi = scdata.radi;
        c.v_i = scdata.v_i;
        c.v_j = scdata.v_j;
        if (isWall_)
        {
            // fix wall/gran hands over full intersect data with r and en set
            const SurfacesIntersectData & sidata = static_cast<const SurfacesIntersectData &>(scdata);
            if (h[BondHistory::STATE] == BondHistory::NONE &&
                sidata.r - c.radi >= offset_[c.itype] + offset_[c.jtype])
                return;
            c.j = -1;
            c.radj = 0.0;
            c.r = sidata.r;
            c.en = sidata.en;
            c.cri = sidata.r;
            c.crj = 0.0;
            c.omega_i = sidata.omega_i;
            c.omega_j = NULL;
            c.mesh = sidata.fix_mesh;
        }
        else
        {
            if (h[BondHistory::STATE] == BondHistory::NONE)
            {
                const double dform = scdata.radsum + offset_[c.itype] + offset_[c.jtype];
                if (scdata.rsq >= dform * dform)
                {
                    markContact(scdata.contact_flags, BondHistory::NONE);
                    return;
                }
            }
            c.j = scdata.j;
            c.radj = scdata.radj;
            c.r = sqrt(scdata.rsq);
            vectorScalarMult3D(scdata.delta, 1.0 / c.r, en);
            c.en = en;
            const double deltan = scdata.radsum - c.r;
            c.cri = scdata.radi - 0.5 * deltan;
            c.crj = scdata.radj - 0.5 * deltan;
            // the pair style sets angular velocities for overlapping pairs only
            c.omega_i = atom->omega[c.i];
            c.omega_j = atom->omega[c.j];
            c.mesh = NULL;
        }
        const bool bonded = step(c, scdata.contact_history, scdata.computeflag,
                                 scdata.computeflag && scdata.shearupdate, i_forces, j_forces);
        if (bonded) scdata.has_force_update = true;
        markContact(scdata.contact_flags, h[BondHistory::STATE]);
    }

  private:
    const bool isWall_;
    int historyOffset_;
    int coatOffset_;                   // the bond's encounter slots (fix collision/events), -1: none
    double **Sn_, **St_, **sigmaMax_, **tauMax_, **lambda_, **zeta_, **formation_;
    double *offset_;
    SHOTCRETE_PARAMS::SprayedWallZone zone_;
    FixPropertyAtom *bondCount_;
    FixCollisionEvents *events_;

    // keep the history of contacts with a bond or a broken bond over re-neighbouring
    static void markContact(int *flags, double state)
    {
        if (!flags) return;
        if (state != BondHistory::NONE) *flags |= CONTACT_COHESION_MODEL;
        else *flags &= ~CONTACT_COHESION_MODEL;
    }

    // remove the component along n, keep the length (rotation with the pair)
    static void rotateWithNormal(double *v, const double *en)
    {
        const double before = vectorMag3DSquared(v);
        if (before == 0.0) return;
        vectorAddMultiple3D(v, -vectorDot3D(v, en), en, v);
        const double after = vectorMag3DSquared(v);
        if (after > 0.0) vectorScalarMult3D(v, sqrt(before / after));
    }

    void contactPoint(const Contact & c, double * point) const
    { vectorAddMultiple3D(atom->x[c.i], -c.cri, c.en, point); }

    // advance the bond of one contact by one step (if update) and apply its loads;
    // returns whether an intact bond acted
    bool step(const Contact & c, double * history, bool computeflag, bool update_history,
              ForceData & i_forces, ForceData & j_forces)
    {
        using namespace BondHistory;
        double * const h = &history[historyOffset_];
        const int a = c.itype, b = c.jtype;
        const double RB = lambda_[a][b] * (c.j >= 0 ? std::min(c.radi, c.radj) : c.radi);
        const double A = M_PI * RB * RB;
        const double J = 0.5 * M_PI * RB * RB * RB * RB;
        const double dformExcess = offset_[a] + offset_[b];   // gap at which the spheres touch
        const double gap = c.j >= 0 ? c.r - (c.radi + c.radj) : c.r - c.radi;

        Motion motion;
        bool haveMotion = false;
        if (update_history)
        {
            if (h[STATE] == INTACT)
            {
                relativeMotion(c, motion);
                haveMotion = true;
                advance(c, motion, h, A, J);
            }
            else if (h[STATE] == NONE)
            {
                if (gap < dformExcess && formation_[a][b] != 0.0 &&
                    zone_.containsContact(atom->x, c.i, c.j))
                {
                    for (int s = FN; s < FORMATION_TIME; s++) h[s] = 0.0;
                    h[STATE] = INTACT;
                    h[FORMATION_TIME] = update->get_cur_time();
                    if (events_)
                    {
                        double point[3];
                        contactPoint(c, point);
                        events_->bondFormed(c.i, c.j, c.mesh ? events_->wallIndex(c.mesh) : -1, point);
                    }
                }
            }
            else if (gap >= dformExcess)
                h[STATE] = NONE;

            if (h[STATE] == INTACT)
            {
                const double sigma = -h[FN] / A + 2.0 * vectorMag3D(&h[MT]) * RB / J;
                const double tau = vectorMag3D(&h[FT]) / A + fabs(h[MN]) * RB / J;
                if (sigma >= sigmaMax_[a][b] || tau >= tauMax_[a][b])
                {
                    if (events_)
                    {
                        double point[3];
                        contactPoint(c, point);
                        events_->bondBroken(c.i, c.j, point, sigma, tau,
                                            update->get_cur_time() - h[FORMATION_TIME]);
                    }
                    for (int s = FN; s < FORMATION_TIME; s++) h[s] = 0.0;
                    h[STATE] = BROKEN;
                }
            }
        }
        if (h[STATE] != INTACT) return false;
        if (!haveMotion) relativeMotion(c, motion);

        // spring and dashpot loads on i, opposite on j; the dashpots act on the motion
        // of the contact point like the springs, the normal one only while in tension
        double F[3], M[3], Ft[3], enCrossFt[3];
        double cn, ct, ctw, cb;
        dampingCoefficients(c, A, J, cn, ct, ctw, cb);
        const double Fn = h[FN] - (h[FN] < 0.0 ? cn * motion.vn : 0.0);
        vectorAddMultiple3D(&h[FT], -ct, motion.vt, Ft);
        vectorAddMultiple3D(Ft, Fn, c.en, F);
        vectorAddMultiple3D(&h[MT], -cb, motion.wt, M);
        vectorAddMultiple3D(M, h[MN] - ctw * motion.wn, c.en, M);
        vectorCross3D(c.en, Ft, enCrossFt);
        vectorAdd3D(i_forces.delta_F, F, i_forces.delta_F);
        vectorAdd3D(i_forces.delta_torque, M, i_forces.delta_torque);
        vectorAddMultiple3D(i_forces.delta_torque, -c.cri, enCrossFt, i_forces.delta_torque);
        if (c.j >= 0)
        {
            vectorSubtract3D(j_forces.delta_F, F, j_forces.delta_F);
            vectorSubtract3D(j_forces.delta_torque, M, j_forces.delta_torque);
            vectorAddMultiple3D(j_forces.delta_torque, -c.crj, enCrossFt, j_forces.delta_torque);
        }
        if (computeflag) count(c);
        if (events_ && update_history)
        {
            if (c.j < 0)
            {
                const int wall = events_->wallIndex(c.mesh);
                if (wall >= 0) events_->coatWallStep(wall, c.i, c.en, c.r, motion.vn, vectorMag3D(F));
            }
            else if (coatOffset_ >= 0)
                events_->coatPairStep(c.i, c.j, c.en, c.cri, motion.vn, vectorMag3D(F), &history[coatOffset_]);
        }
        return true;
    }

    // relative motion of the contact point of i against j: normal and tangential
    // velocity, normal (twisting) and tangential (bending) angular velocity
    struct Motion { double vn, vt[3], wn, wt[3]; };

    static void relativeMotion(const Contact & c, Motion & m)
    {
        const double * const en = c.en;
        double vrel[3], wsum[3], wrel[3], tmp[3];
        vectorSubtract3D(c.v_i, c.v_j, vrel);
        vectorScalarMult3D(c.omega_i, c.cri, wsum);
        if (c.omega_j)
        {
            vectorAddMultiple3D(wsum, c.crj, c.omega_j, wsum);
            vectorSubtract3D(c.omega_i, c.omega_j, wrel);
        }
        else
            vectorCopy3D(c.omega_i, wrel);
        m.vn = vectorDot3D(vrel, en);
        vectorAddMultiple3D(vrel, -m.vn, en, m.vt);
        vectorCross3D(wsum, en, tmp);
        vectorSubtract3D(m.vt, tmp, m.vt);
        m.wn = vectorDot3D(wrel, en);
        vectorAddMultiple3D(wrel, -m.wn, en, m.wt);
    }

    void advance(const Contact & c, const Motion & m, double * h, double A, double J) const
    {
        using namespace BondHistory;
        const int a = c.itype, b = c.jtype;
        const double dt = update->dt;
        const double * const en = c.en;

        // tension only: the compressed paste yields, Hertz carries compression
        h[FN] = std::min(h[FN] - m.vn * Sn_[a][b] * A * dt, 0.0);
        rotateWithNormal(&h[FT], en);
        vectorAddMultiple3D(&h[FT], -St_[a][b] * A * dt, m.vt, &h[FT]);
        h[MN] -= m.wn * St_[a][b] * J * dt;
        rotateWithNormal(&h[MT], en);
        vectorAddMultiple3D(&h[MT], -Sn_[a][b] * 0.5 * J * dt, m.wt, &h[MT]);
    }

    // dashpots of the four bond modes (see the header comment)
    void dampingCoefficients(const Contact & c, double A, double J, double & cn, double & ct,
                             double & ctw, double & cb) const
    {
        const int a = c.itype, b = c.jtype;
        const double zeta = zeta_[a][b];
        if (zeta == 0.0)
        {
            cn = ct = ctw = cb = 0.0;
            return;
        }
        const double *rmass = atom->rmass;
        const double mi = rmass[c.i];
        const double Ii = 0.4 * mi * c.radi * c.radi;
        double meff = mi, Ieff = Ii;
        if (c.j >= 0)
        {
            const double mj = rmass[c.j];
            const double Ij = 0.4 * mj * c.radj * c.radj;
            meff = mi * mj / (mi + mj);
            Ieff = Ii * Ij / (Ii + Ij);
        }
        cn = 2.0 * zeta * sqrt(meff * Sn_[a][b] * A);
        ct = 2.0 * zeta * sqrt(meff * St_[a][b] * A);
        ctw = 2.0 * zeta * sqrt(Ieff * St_[a][b] * J);
        cb = 2.0 * zeta * sqrt(Ieff * Sn_[a][b] * 0.5 * J);
    }

    void count(const Contact & c) { SHOTCRETE_PARAMS::countLink(lmp, bondCount_, c.i, c.j); }
  };
}
}
#endif // COHESION_MODEL_BOND_H_
#endif
