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

    The parts, one file each: the fix itself (arguments, set-up, LIGGGHTS
    hooks, restart: fix_collision_events.cpp), the event file (event_file.h),
    the contact life-cycle tracker (contacts and coat encounters: onset,
    peak, end, record; collision_contacts.cpp) and the rebound and bond
    events (collision_rebound.cpp). The kinds: collision_event_kinds.h.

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
#include "collision_event_kinds.h"
#include "event_file.h"
#include "fix_property_atom.h"
#include "sprayed_wall_zone.h"
#include "update.h"

namespace LAMMPS_NS {

class FixCollisionEvents : public Fix {
 public:
  typedef CollisionEventKinds::Kind Kind;
  enum Wall { NOZZLE_WALL = 0, SPRAYED_WALL = 1, N_WALLS = 2 };

  // State of one open contact, per pair in its contact history and per particle and
  // wall in fix property/atom collisionEvents{Nozzle,Sprayed}Wall. LAST_STEP == 0: none.
  // The onset data are float32 (as in the record), packed two to a history value; the
  // relative velocity is v_I - v_J with I the smaller id, so that no value changes sign
  // when the pair is seen from the other particle (newton flag 0 for every slot).
  enum ContactSlot { LAST_STEP = 0, ONSET_STEP, ONSET_TIME, PACKED, N_CONTACT_SLOTS = PACKED + 4 };
  enum PackedValue { X = 0, Y, Z, VX, VY, VZ, VN, PEAK_FN, N_PACKED };

  // the N_CONTACT_SLOTS history values of a contact (surface model "events") or of a
  // coat encounter (cohesion models), added to a pair style's contact history; returns
  // the offset of the first
  template <class HistorySetup>
  static int addHistory(HistorySetup *hsetup, bool coat)
  {
    static const char *const contactNames[N_CONTACT_SLOTS] = {
        "eventLastStep", "eventOnsetStep", "eventOnsetTime", "eventOnset0", "eventOnset1",
        "eventOnset2", "eventOnset3"};
    static const char *const coatNames[N_CONTACT_SLOTS] = {
        "coatLastStep", "coatOnsetStep", "coatOnsetTime", "coatOnset0", "coatOnset1",
        "coatOnset2", "coatOnset3"};
    const char *const *names = coat ? coatNames : contactNames;
    const int offset = hsetup->add_history_value(names[0], "0");
    for (int s = 1; s < N_CONTACT_SLOTS; s++) hsetup->add_history_value(names[s], "0");
    return offset;
  }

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

  // --- contact life cycle, called by the contact models (update passes only) ---
  // surface model "events", pair instance: history slots of this contact
  void registerPairHistory(int offset) { pairOffset_ = offset; }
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

  // cohesion models "bond" and "paste": one step in which the cohesion acts; cri: centre
  // of i to the middle of the gap or overlap, Fn: the magnitude of the cohesion's normal
  // force, hist: the encounter's N_CONTACT_SLOTS. afterContact (cohesion model "paste",
  // which reports no steps of a contact but its first, coatPairTouch): an encounter that
  // starts while the bodies touch or in the step after they touched continues that
  // contact (it is not coat-only).
  void registerCoatPairHistory(int offset) { coatPairOffset_ = offset; }
  inline void coatPairStep(int i, int j, const double *en, double cri, double vn, double Fn, double *hist,
                           bool afterContact = false)
  {
    const double step = double(update->ntimestep);
    if (hist[LAST_STEP] == 0.0 || hist[LAST_STEP] != step - 1.0)
      coatPairOnset(i, j, en, cri, vn, hist, afterContact);
    hist[LAST_STEP] = step;
    contactPeak(Fn, hist);
  }
  inline void coatWallStep(int wall, int i, const double *en, double r, double vn, double Fn,
                           bool afterContact = false)
  {
    double *state = coatWallState_[wall]->array_atom[i];
    const double step = double(update->ntimestep);
    if (state[LAST_STEP] != step)
    {
      if (state[LAST_STEP] == 0.0 || state[LAST_STEP] != step - 1.0)
        coatWallOnset(wall, i, en, r, vn, state, afterContact);
      state[LAST_STEP] = step;
    }
    contactPeak(Fn, state);
  }
  // cohesion model "paste" in a step in which the bodies touch (after surface model
  // "events" saw the contact): only the contact's first step is an encounter step. An
  // encounter that holds a contact is not written, so the others need no tracking (in a
  // deposit, the paste acts on every resting contact every step).
  inline void coatPairTouch(int i, int j, const double *en, double cri, double vn, double Fn, double *hist)
  {
    const double *contact = hist - coatPairOffset_ + pairOffset_;
    if (contact[ONSET_STEP] == double(update->ntimestep)) coatPairStep(i, j, en, cri, vn, Fn, hist, true);
  }
  inline void coatWallTouch(int wall, int i, const double *en, double r, double vn, double Fn)
  {
    if (wallState(wall, i)[ONSET_STEP] == double(update->ntimestep)) coatWallStep(wall, i, en, r, vn, Fn, true);
  }

  // --- bond events, called by cohesion model "bond"; j = -1 for a bond to a wall
  // (wall = wallIndex(mesh) or -1) ---
  void bondFormed(int i, int j, int wall, const double *point);
  void bondBroken(int i, int j, const double *point, double sigma, double tau, double age);

 private:
  void writeOpenTail();
  typedef EventFile::Record Record;

  // the fix (fix_collision_events.cpp)
  EventFile *file_;
  std::vector<std::string> wallMeshIds_[N_WALLS]; // fix mesh/surface IDs of each wall
  std::vector<const Fix *> wallMeshes_[N_WALLS];
  class PairGran *pair_;
  class FixPropertyAtom *bondCount_;
  bool needGhostFlags_;
  FixPropertyAtom *addWallState(const char *name);
  std::string headerFields() const;
  double now() const { return update->get_cur_time(); }
  bool recordsPair(int i, int j) const;

  // the contact life-cycle tracker (collision_contacts.cpp)
  int pairOffset_;                   // -1: pair style has no surface model "events"
  int coatPairOffset_;               // -1: pair style keeps no coat encounters
  FixPropertyAtom *wallState_[N_WALLS]; // per particle and wall: N_CONTACT_SLOTS
  FixPropertyAtom *coatWallState_[N_WALLS]; // the same for coat-only encounters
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
  void startState(double *state, const double *point, const double *velocity, double vn) const;
  void pairOnset(int i, int j, const double *en, double cri, double vn, double *hist);
  void wallOnset(int wall, int i, const double *en, double r, double vn, double *state);
  void coatPairOnset(int i, int j, const double *en, double cri, double vn, double *hist, bool afterContact);
  void coatWallOnset(int wall, int i, const double *en, double r, double vn, double *state, bool afterContact);
  void continueContact(double *coat, const double *contact) const;
  void writeContact(int kind, int idI, int idJ, double diameterI, const double *state, bool open);
  void writePair(int kind, int i, int j, const double *state, bool open);
  bool coatTouched(const double *coat, const double *contact) const;
  // write and close the contacts and encounters whose last step is before `before`
  // (leaving: also those of particles leaving the domain); tail: write them as still
  // open at the end of the run (flags bit 0) and keep them open
  void closeEndedPairsInPartners(double before, bool leaving);
  void closeEndedPairsInList(double before, bool tail);
  void closeEndedWallContacts(double before, bool leaving, bool tail);

  // the rebound and bond events (collision_rebound.cpp)
  class FixPropertyAtom *flags_;     // per particle: bits of the rebound bookkeeping
  std::vector<double> reboundPlanes_;
  bool haveSprayedWall_;
  SHOTCRETE_PARAMS::SprayedWallZone zone_;  // needed with sprayed_wall
  bool hasLeft(int i) const;
  bool isDeposited(int i) const;
  void touchedDeposit(int i, int j);
  void touchedSprayedWall(int i);
  void arrive(int i);
  bool markLeaving();
  void updateRebounds();
  void particleEvent(int kind, int i, double value1 = 0.0);
  void writeBond(int kind, int i, int j, const double *point, double value1, double value2,
                 double value3);
};

}

#endif
#endif
