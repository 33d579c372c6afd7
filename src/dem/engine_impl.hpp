// The engine's private side, shared by the files that implement one step each.
#pragma once

#include <memory>
#include <vector>

#include "dem/cell.hpp"
#include "dem/contact_detection.hpp"
#include "dem/engine.hpp"

namespace asbal::dem {

struct Engine::Impl {
  EngineState s;
  std::shared_ptr<const ContactLaw> law;
  int threads = 1;

  // Derived from the settings before each run of cycles (not state).
  std::vector<PairConstants> constants;  // index pair_index(surf a, surf b, size a, size b)
  LminTable lmin{};
  BinGrid grid;
  PairList pairs;
  Contacts next;  // scratch for the contact merge
  std::vector<PairList> parts;  // per-thread scratch of update_contacts
  // Contacts of each particle in ascending contact order (CSR; entry 2k for side a, 2k+1 for b):
  // the per-particle sums run in parallel and add in the order of a serial loop over the contacts.
  std::vector<int> incidence_start, incidence;
  bool incidence_valid = false;

  // Verlet list: every pair within contact range + skin at the last build. Valid while twice the
  // summed largest step of any particle plus the cell strain times the range stays below the skin;
  // the contact set drawn from it is exactly the one a full search gives, so rebuilding never
  // changes results.
  PairList neighbours;
  bool neighbours_valid = false;
  double skin = 0, list_range = 0;
  double moved_bound = 0;   // Σ over cycles of max |Δx| (fluctuating part) since the build
  double strain_bound = 0;  // Σ over cycles of max |ė| Δt since the build
  long rebuilds = 0;
  int listed_particles = -1;

  CellGeom geom() const { return {s.cell, s.shear_step}; }
  static int pair_index(int sa, int sb, int za, int zb) {  // types 1..5
    return (((sa - 1) * kTypes + (sb - 1)) * kTypes + (za - 1)) * kTypes + (zb - 1);
  }

  void prepare();                    // time_step.cpp: constants, Lmin table
  double dt() const;                 // time_step.cpp
  void step(double dt, const ServoTargets& targets);  // engine.cpp: one cycle
  void update_contacts();            // forces.cpp: detection and merge (states kept)
  void build_neighbours();           // forces.cpp
  void build_incidence();            // forces.cpp
  void compute_forces(double dt);    // forces.cpp: law, damping, sums to particles, stress
  void move(double dt);              // motion.cpp: velocities, positions, cell, guards
  void servo(const ServoTargets& t); // servo.cpp
  void add_particle(const Vec3& x, int isize, int isurf);  // generation.cpp
};

}  // namespace asbal::dem
