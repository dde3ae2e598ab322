/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    Surface model "events": the kinematics of surface model "default"
    (inherited, unchanged) plus the detection of collision events for
    fix collision/events: onset of a contact, its impact normal speed and
    its peak normal force (normal model force, read after all models ran).
    Pair contacts keep this state in their contact history (7 slots, see
    FixCollisionEvents::ContactSlot); wall contacts keep it per particle and
    per wall in the fix, so a particle sliding over several triangles of one
    mesh is one contact. Which wall a mesh is (nozzle, sprayed) is told to
    fix collision/events by fix mesh/surface ID.

    Setting: maxSeparationSpeed [m/s] (default 40). A contact that ends at a
    re-neighbouring step must keep its history for one more step, so the
    contact distance is raised (patch 0002: radsum + extra) by one step of
    separation at this relative speed.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifdef SURFACE_MODEL
SURFACE_MODEL(SURFACE_EVENTS,events,40)
#else
#ifndef SURFACE_MODEL_EVENTS_H_
#define SURFACE_MODEL_EVENTS_H_

#include "contact_models.h"
#include "surface_model_base.h"
#include "surface_model_default.h"
#include "fix_collision_events.h"
#include "fix_mesh_surface.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

namespace LIGGGHTS {
namespace ContactModels
{
  template<>
  class SurfaceModel<SURFACE_EVENTS> : public SurfaceModel<SURFACE_DEFAULT>
  {
    typedef SurfaceModel<SURFACE_DEFAULT> Kinematics;

  public:
    SurfaceModel(LAMMPS * lmp, IContactHistorySetup * hsetup, class ContactModelBase * cmb) :
        Kinematics(lmp, hsetup, cmb),
        isWall_(cmb->is_wall()),
        historyOffset_(-1),
        maxSeparationSpeed_(40.0),
        events_(NULL)
    {
        if (!isWall_)
        {
            historyOffset_ = FixCollisionEvents::addHistory(hsetup, false);
            cmb->add_history_offset("eventLastStep", historyOffset_);
        }
    }

    inline void registerSettings(Settings & settings)
    {
        Kinematics::registerSettings(settings);
        settings.registerDoubleSetting("maxSeparationSpeed", maxSeparationSpeed_, 40.0);
    }

    inline void postSettings(IContactHistorySetup * hsetup, ContactModelBase * cmb)
    {
        Kinematics::postSettings(hsetup, cmb);
        if (maxSeparationSpeed_ <= 0.0)
            error->all(FLERR, "surface model events: maxSeparationSpeed must be > 0 (m/s)");
    }

    inline void connectToProperties(PropertyRegistry & registry)
    {
        Kinematics::connectToProperties(registry);
        events_ = static_cast<FixCollisionEvents *>(modify->find_fix_style("collision/events", 0));
        if (!events_)
            error->all(FLERR, "surface model events needs a fix collision/events (defined before the first run)");
        // walls keep their contact state per particle: only pairs need the longer range
        if (isWall_) return;
        events_->registerPairHistory(historyOffset_);
        neighbor->register_contact_dist_extra(maxSeparationSpeed_ * update->dt);
    }

    inline bool checkSurfaceIntersect(SurfacesIntersectData & sidata)
    { return Kinematics::checkSurfaceIntersect(sidata); }

    inline void surfacesIntersect(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    {
        Kinematics::surfacesIntersect(sidata, i_forces, j_forces);
        if (!(sidata.computeflag && sidata.shearupdate)) return;
        if (isWall_)
        {
            // primitive walls and meshes not named to fix collision/events give -1
            const int wall = events_->wallIndex(sidata.fix_mesh);
            if (wall >= 0) events_->wallContactStep(wall, sidata.i, sidata.en, sidata.r, sidata.vn);
        }
        else if (sidata.contact_history)
            events_->pairContactStep(sidata.i, sidata.j, sidata.en, sidata.cri, sidata.vn,
                                     &sidata.contact_history[historyOffset_]);
    }

    // after the normal, cohesion, tangential and rolling models: sidata.Fn is final
    inline void endSurfacesIntersect(SurfacesIntersectData & sidata, TriMesh * mesh, double * const dF)
    {
        Kinematics::endSurfacesIntersect(sidata, mesh, dF);
        if (!(sidata.computeflag && sidata.shearupdate)) return;
        if (isWall_)
        {
            const int wall = events_->wallIndex(sidata.fix_mesh);
            if (wall >= 0) FixCollisionEvents::contactPeak(sidata.Fn, events_->wallState(wall, sidata.i));
        }
        else if (sidata.contact_history)
            FixCollisionEvents::contactPeak(sidata.Fn, &sidata.contact_history[historyOffset_]);
    }

    inline void surfacesClose(SurfacesCloseData & scdata, ForceData & i_forces, ForceData & j_forces)
    { Kinematics::surfacesClose(scdata, i_forces, j_forces); }
    inline void beginPass(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    { Kinematics::beginPass(sidata, i_forces, j_forces); }
    inline void endPass(SurfacesIntersectData & sidata, ForceData & i_forces, ForceData & j_forces)
    { Kinematics::endPass(sidata, i_forces, j_forces); }
    inline void tally_pp(double val, int i, int j, int index) { Kinematics::tally_pp(val, i, j, index); }
    inline void tally_pw(double val, int i, int j, int index) { Kinematics::tally_pw(val, i, j, index); }

  private:
    const bool isWall_;
    int historyOffset_;
    double maxSeparationSpeed_;
    FixCollisionEvents *events_;
  };
}
}
#endif // SURFACE_MODEL_EVENTS_H_
#endif
