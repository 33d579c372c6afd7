// The engine's private side, shared by the files that implement one step each.
#pragma once

#include <algorithm>
#include <array>
#include <climits>
#include <functional>
#include <memory>
#include <vector>

#include "dem/cell.hpp"
#include "dem/contact_areas.hpp"
#include "dem/contact_detection.hpp"
#include "dem/deferred_sums.hpp"
#include "dem/thread_balance.hpp"
#include "dem/pair_store.hpp"
#include "dem/pair_sums.hpp"
#include "dem/engine.hpp"

namespace asbal::dem {

struct PairTrouble {
  int nan = INT_MAX, overlap = INT_MAX;  // first pair of each kind
  double gap = 0;                        // the overlapping pair's
  void overlapping(int k, double g) {
    if (k < overlap) overlap = k, gap = g;
  }
};

// CONSTANTS FILM's factors on a binder's contact constants for radii ra, rb: A_pap/Lmin in the normal
// direction, a third of it in shear; 1 and 1 under AS-GIVEN (or without Lmin).
struct FilmFactors {
  bool film = false;
  double n = 1, s = 1;
};
inline FilmFactors film_factors(const Settings& st, const SurfacePair& sp, double ra, double rb) {
  if (st.constants_mode != ConstantsMode::FromBinderFilm || !(sp.lmin > 0)) return {};
  const double f = binder_area(ra, rb, sp.lmin) / sp.lmin;
  return {true, f, f / 3};
}

struct FreeMotion;
struct MovedBounds {  // of the particles contact_forces() moved
  double moved2_max = 0;  // max |moved since the list build|²
  double bad = 0;         // 1: some step is not finite or longer than the radius
};

struct Engine::Impl {
  EngineState s;
  std::shared_ptr<const ContactLaw> law;
  int threads = 1;
  bool general_motion = false;  // EngineTesting::set_general_motion
  bool vector_law = true;       // EngineTesting::set_vector_law
  const std::atomic<int>* stop = nullptr;  // set_stop_flag
  Vec3 cell_ref = Vec3::Ones();  // the cell at START or the last restore (kMaxCellChange)
  double diameter_max = 0;       // of the particles, at the start of cycle()
  void check_cycle_start(double dt, const ServoTargets& t) const;  // engine_checks.cpp
  void check_step(double dt) const;                               // engine_checks.cpp: after each step
  std::string no_time_step() const;                               // engine_checks.cpp: why dt() is 0

  // Derived from the settings before each run of cycles (not state).
  std::vector<PairConstants> constants;  // index pair_index(surf a, surf b, size a, size b)
  LminTable lmin{};
  BinGrid grid;
  PairList listed;  // scratch of the Verlet list build (the storage of the list before the last)
  // The Verlet list with the contacts' history. While store_current, it holds the contacts (s.c is
  // empty); after a restore s.c holds them until the next cycle moves them into the store.
  PairStore store;
  bool store_current = false;
  bool binder_active = false;  // some prepared pair type has an active binder (prepare())
  int prony_width = 0;         // the largest prony_columns() of the pair types present (prepare())
  // This cycle keeps what only the outputs read (the damping part of each contact force): the last
  // cycle of each cycle() call and those a progress report follows.
  bool record = true;
  // This cycle measures the stress: a recording cycle, or one the servo follows (s.stress otherwise
  // keeps the last measured value, as nothing reads it before the next measuring cycle).
  bool stress_due = true;

  ThreadBalance balance;  // the split of the pair loop among its threads
  int pair_threads() const {  // the pair loop's threads: no more than its blocks of particles
    return std::max(1, std::min(threads, (s.p.size() + kBlock - 1) / kBlock));
  }
  std::vector<ThreadPairs> range_pairs;  // per thread range, kept until the next list build
  DeferredSums deferred;
  std::vector<std::array<double, 9>> stress_parts;  // per block of particles a, in block order
  mutable std::vector<int> contact_pair;  // contact i → its pair (views)
  mutable bool contact_index_valid = false;

  // Verlet list: every pair within contact range + skin at the last build. Valid while twice the
  // largest displacement of any particle since the build (fluctuating part: a pair's separation
  // changes by at most twice it) plus the cell strain times the range stays below the skin;
  // the contacts drawn from it are exactly those a full search gives, so rebuilding never changes
  // results.
  bool neighbours_valid = false;
  double skin = 0, list_range = 0;
  double moved_bound = 0;   // max over particles of |Σ Δx| (fluctuating part) since the build
  LargeVector<Vec3> moved_since_build;
  double strain_bound = 0;  // Σ over cycles of max |ė| Δt since the build
  long rebuilds = 0;
  int listed_particles = -1;

  CellGeom geom() const { return {s.cell, s.shear_step}; }
  static int pair_index(int sa, int sb, int za, int zb) {  // types 1..5
    return (((sa - 1) * kTypes + (sb - 1)) * kTypes + (za - 1)) * kTypes + (zb - 1);
  }

  void prepare();                    // pair_constants.cpp: constants, Lmin table, lane_pair
  double dt() const;                 // time_step.cpp
  // time_step.cpp: the stiffness of dt()'s rule (0: no NORMAL); every_binder: as TIMESTEP TOTAL
  double k_max(bool every_binder) const;
  double k_max() const { return k_max(s.set.time_step_rule == TimeStepRule::Total); }
  double min_mass() const;
  Engine::TimeStepCheck time_step_check() const;
  void step(double dt, const ServoTargets& targets);  // engine.cpp: one cycle
  void update_neighbours();          // neighbours.cpp: the Verlet list, when it is due
  void contact_forces(double dt);    // forces.cpp: contacts, law, damping, sums to particles, stress
  // pair_pass.cpp: the threads' pass over the pairs, running `physics` on stretches of rows and
  // `motion` on the particles whose sums are complete (bad, moved: per thread)
  using PairPhysics = std::function<void(int row_from, int row_to, PairRows& rows, PairTrouble& bad)>;
  using PairMotion = std::function<void(int from, int to, MovedBounds& moved)>;
  void pair_pass(const PairPhysics& physics, const PairMotion& motion, std::vector<PairTrouble>& bad,
                 std::vector<MovedBounds>& moved);
  // The physics of the rows [lo, hi): forces.cpp,
  template <bool Generic, bool Binder, bool Damp>
  void pair_loop(int lo, int hi, double dt, double beta, PairRows& rows, PairTrouble& bad);
  // and the same in the vector units (forces_lanes.cpp), for engines whose pair types present share
  // one set of constants, constants[lane_pair], without Hertz
  void lane_pair_loop(int lo, int hi, double dt, double beta, PairRows& rows, PairTrouble& bad);
  int lane_pair = -1;  // prepare(): that pair type, or −1
  // and the Prony factors of the pair types present, normal and shear, by size types (za − 1)·kTypes +
  // zb − 1; whether they differ (else every lane has lane_pair's)
  std::array<std::array<double, kTypes * kTypes>, 2> lane_prony_factor{};
  bool lane_factors_vary = false;
  bool direct_law() const { return s.set.law_name == "asbal" && law->name() == "asbal"; }
  // contacts.cpp: the contacts of the last cycle, from the store or the restored s.c
  int contact_count() const;
  ContactView contact(int i) const;
  template <class F>
  void for_each_contact(F&& f) const;  // f(const ContactView&) in contact order
  ContactView store_view(int a, int k) const;
  ContactView list_view(int i) const;
  int bond_view(int a, int b, const law::Bond& h) const;  // ContactView::bond
  void index_contacts() const;       // contact_pair
  Contacts contact_list() const;     // with histories, for capture()
  void release_store();              // s.c ← the store (before a restore-like change)
  // No particle fixed, 3-D, not general_motion (prepare()): the pair loop's threads move the
  // particles as their sums complete (contact_forces()), and move() does the rest.
  bool free_motion = false;
  bool motion_is_free() const;       // motion.cpp
  FreeMotion free_motion_step(double dt);  // motion.cpp: this step's, for move_free
  MovedBounds free_moved;            // contact_forces(): of the particles it moved this cycle
  CellGeom next_cell(double dt) const;  // motion.cpp: the cell after this step
  void move(double dt);              // motion.cpp: velocities, positions, cell, guards
  void servo(const ServoTargets& t); // servo.cpp
  ServoClip servo_clip;      // servo(): the run of cycles a servo rate has sat at edmax
  void add_particle(const Vec3& x, int isize, int isurf);  // generation.cpp
};

template <class F>
void Engine::Impl::for_each_contact(F&& f) const {
  if (!store_current) {
    for (int i = 0; i < s.c.size(); ++i) f(list_view(i));
    return;
  }
  for (int a = 0; a < store.particles(); ++a)
    for (int k = store.first[a]; k < store.first[a + 1]; ++k)
      if (store.contact(k)) f(store_view(a, k));
}

}  // namespace asbal::dem
