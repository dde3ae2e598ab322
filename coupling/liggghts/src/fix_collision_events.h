/* ----------------------------------------------------------------------
    shotcrete-cfd-dem: the project's LIGGGHTS styles.

    fix collision/events: the per-run event stream of docs/formats.md,
    written by the DEM itself, one binary file per MPI rank.

    Collision events (kinds 1-3) are detected by the contact models
    (surface model "events"): a contact that overlaps at step n but did not
    at step n-1 opens; its onset data and its peak normal force live in
    per-contact history (pairs) or in per-particle, per-wall state (walls,
    so that sliding across mesh triangles is one contact). A contact is
    written once it has ended: found when the pair touches again, and by a
    scan of all open contacts before every re-neighbouring (history of
    separated pairs is dropped there) and at the end of every run. Contacts
    still open when the simulation ends are written with flags bit 0.
    Restart files keep each rank's file position without that tail: a run
    read from one continues its file there (the open contacts come back with
    the contact history; the per-particle state is in restartable fix
    property/atom). A run whose driver defines the variable runIncomplete
    (stopped at a checkpoint) keeps its file named .part at the end.
    A contact that ends on a re-neighbouring step keeps its history one
    more step because surface model "events" raises the contact distance
    factor (setting maxSeparationSpeed).
    Bond events (4, 5) come from cohesion model "bond"; the rebound
    bookkeeping (6-10) is done here, per particle, by its owning rank.
    Coat-only encounters (11-13) come from the cohesion models ("bond",
    "paste"): an encounter is the span of steps in which the cohesion acts
    on a pair or a particle and wall (an intact bond; the paste within its
    film); it is written only if the bodies did not touch during it (no
    contact of kinds 1-3 opened since the encounter's onset), with the same
    state and record layout as a contact, kept in its own history slots
    (pairs) or per particle and wall.

    Pairs shared by two ranks (newton off) are seen on both: the owner of
    the particle with the smaller id writes.

    SPDX-License-Identifier: GPL-3.0-or-later
------------------------------------------------------------------------- */

#ifdef FIX_CLASS

FixStyle(collision/events,FixCollisionEvents)

#else

#ifndef LMP_FIX_COLLISION_EVENTS_H
#define LMP_FIX_COLLISION_EVENTS_H

#include <stdio.h>
#include <string.h>
#include <string>
#include <vector>
#include "fix.h"
#include "fix_property_atom.h"
#include "sprayed_wall_zone.h"
#include "update.h"

namespace LAMMPS_NS {

class FixCollisionEvents : public Fix {
 public:
  enum Kind {
    PARTICLE_PARTICLE = 1, PARTICLE_NOZZLE_WALL = 2, PARTICLE_SPRAYED_WALL = 3,
    BOND_FORMED = 4, BOND_BROKEN = 5, FIRST_SPRAYED_WALL_CONTACT = 6, ARRIVED = 7,
    REBOUNDED = 8, LEFT_DOMAIN = 9, REBOUND_PLANE_CROSSING = 10,
    COAT_PARTICLE_PARTICLE = 11, COAT_NOZZLE_WALL = 12, COAT_SPRAYED_WALL = 13
  };
  enum Wall { NOZZLE_WALL = 0, SPRAYED_WALL = 1, N_WALLS = 2 };

  // State of one open contact, per pair in its contact history and per particle and
  // wall in fix property/atom collisionEvents{Nozzle,Sprayed}Wall. LAST_STEP == 0: none.
  // The onset data are float32 (as in the record), packed two to a history value; the
  // relative velocity is v_I - v_J with I the smaller id, so that no value changes sign
  // when the pair is seen from the other particle (newton flag 0 for every slot).
  enum ContactSlot { LAST_STEP = 0, ONSET_STEP, ONSET_TIME, PACKED, N_CONTACT_SLOTS = PACKED + 4 };
  enum PackedValue { X = 0, Y, Z, VX, VY, VZ, VN, PEAK_FN, N_PACKED };
  static const char *contactSlotName(int slot);
  static const char *coatSlotName(int slot);

  FixCollisionEvents(class LAMMPS *, int, char **);
  ~FixCollisionEvents();
  void post_create();
  int setmask();
  void init();
  void setup_pre_exchange();
  void setup_pre_force(int);
  void pre_exchange();
  void pre_force(int);
  void end_of_step();
  void post_run();
  void write_restart(FILE *);
  void restart(char *);

  // --- called by the contact models (update passes only) ---
  // surface model "events", pair instance: history slots of this contact
  void registerPairHistory(int offset);
  // cri: distance from the centre of i to the contact point; hist: the 7 slots
  inline void pairContactStep(int i, int j, const double *en, double cri, double vn, double *hist)
  {
    const double step = double(update->ntimestep);
    if (hist[LAST_STEP] == 0.0 || hist[LAST_STEP] != step - 1.0) pairOnset(i, j, en, cri, vn, hist);
    hist[LAST_STEP] = step;
  }
  static inline void contactPeak(double Fn, double *state)
  {
    if (Fn > packed(state, PEAK_FN)) setPacked(state, PEAK_FN, Fn);
  }
  // surface model "events", wall instance; wall = wallIndex(mesh of the contact), or -1
  int wallIndex(const Fix *mesh) const;
  inline double *wallState(int wall, int i) const { return wallState_[wall]->array_atom[i]; }
  inline void wallContactStep(int wall, int i, const double *en, double r, double vn)
  {
    double *state = wallState(wall, i);
    const double step = double(update->ntimestep);
    if (state[LAST_STEP] == step) return;  // touched another triangle of this wall already
    if (state[LAST_STEP] == 0.0 || state[LAST_STEP] != step - 1.0) wallOnset(wall, i, en, r, vn, state);
    state[LAST_STEP] = step;
  }
  // cohesion model "bond"; j = -1 for a bond to a wall (wall = wallIndex(mesh) or -1)
  void bondFormed(int i, int j, int wall, const double *point);
  void bondBroken(int i, int j, const double *point, double sigma, double tau, double age);

  // --- cohesion models "bond" and "paste" (update passes only): one step in which the
  // cohesion acts; cri: centre of i to the middle of the gap or overlap, Fn: the
  // magnitude of the cohesion's normal force, hist: the encounter's N_CONTACT_SLOTS
  void registerCoatPairHistory(int offset) { coatPairOffset_ = offset; }
  inline void coatPairStep(int i, int j, const double *en, double cri, double vn, double Fn, double *hist)
  {
    const double step = double(update->ntimestep);
    if (hist[LAST_STEP] == 0.0 || hist[LAST_STEP] != step - 1.0) coatPairOnset(i, j, en, cri, vn, hist);
    hist[LAST_STEP] = step;
    contactPeak(Fn, hist);
  }
  inline void coatWallStep(int wall, int i, const double *en, double r, double vn, double Fn)
  {
    double *state = coatWallState_[wall]->array_atom[i];
    const double step = double(update->ntimestep);
    if (state[LAST_STEP] != step)
    {
      if (state[LAST_STEP] == 0.0 || state[LAST_STEP] != step - 1.0) coatWallOnset(wall, i, en, r, vn, state);
      state[LAST_STEP] = step;
    }
    contactPeak(Fn, state);
  }

 private:
  struct Record {
    int kind, flags, idI, idJ;
    double time;
    double x[3], v[3];
    double diameterI, value1, value2, value3;
  };

  std::string path_;                 // events.<rank>.bin
  FILE *file_;
  long committed_;                   // file size without the tail of open contacts
  std::vector<unsigned char> buffer_;
  std::vector<std::string> wallMeshIds_[N_WALLS]; // fix mesh/surface IDs of each wall
  std::vector<const Fix *> wallMeshes_[N_WALLS];
  std::vector<double> reboundPlanes_;
  bool haveSprayedWall_;
  SHOTCRETE_PARAMS::SprayedWallZone zone_;  // needed with sprayed_wall

  class PairGran *pair_;
  int pairOffset_;                   // -1: pair style has no surface model "events"
  int coatPairOffset_;               // -1: pair style keeps no coat encounters
  class FixPropertyAtom *flags_;     // per particle: bits of the rebound bookkeeping
  FixPropertyAtom *wallState_[N_WALLS]; // per particle and wall: N_CONTACT_SLOTS
  FixPropertyAtom *coatWallState_[N_WALLS]; // the same for coat-only encounters
  class FixPropertyAtom *bondCount_;
  bool needGhostFlags_;

  FixPropertyAtom *addWallState(const char *name);
  void openFile();
  void resumeFile(long offset);
  void append(const Record &rec);
  void flushBuffer();
  void writeTail();
  double now() const;
  bool recordsPair(int i, int j) const;
  static inline float packed(const double *state, int k)
  {
    float value;
    memcpy(&value, reinterpret_cast<const char *>(state + PACKED) + k * sizeof(float), sizeof(float));
    return value;
  }
  static inline void setPacked(double *state, int k, double value)
  {
    const float f = float(value);
    memcpy(reinterpret_cast<char *>(state + PACKED) + k * sizeof(float), &f, sizeof(float));
  }
  void pairOnset(int i, int j, const double *en, double cri, double vn, double *hist);
  void wallOnset(int wall, int i, const double *en, double r, double vn, double *state);
  void contactRecord(int kind, int idI, int idJ, double diameterI, const double *state, int flags,
                     Record &rec) const;
  void pairRecord(int i, int j, const double *hist, int flags, Record &rec) const;
  void coatPairRecord(int i, int j, const double *hist, int flags, Record &rec) const;
  bool coatTouched(const double *coat, const double *contact) const;
  void coatPairOnset(int i, int j, const double *en, double cri, double vn, double *hist);
  void coatWallOnset(int wall, int i, const double *en, double r, double vn, double *state);
  void particleEvent(int kind, int i, double value1 = 0.0);
  void appendBondRecord(int kind, int i, int j, const double *point, double value1, double value2,
                        double value3);
  void closeEndedPairsInPartners(double before, bool leaving);
  void closeEndedPairsInList(double before);
  void closeEndedWallContacts(double before, bool leaving);
  void arrive(int i);
  void readWallPlane();
};

}

#endif
#endif
