// Dense periodic packings of equal spheres for benchmarks and comparisons with other codes: one seeded
// protocol (random gas by GENERATE, isotropic compaction by negative GRID rates to the target solid
// fraction, relaxation at zero rate), saved as CSV or as a LAMMPS data file, loaded back by CREATE.
//
// Units: SI throughout (m, kg/m³, N/m, s) by default; the engine itself is unit-agnostic, so any
// consistent system works if every field below is given in it.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/engine.hpp"
#include "dem/vec3.hpp"

namespace asbal::dem {

// The packing protocol. Defaults: 6 mm spheres of density 2230 kg/m³, placed at solid fraction 0.30,
// compacted with linear springs kn = 2.5e5 N/m, ks = kn/2, friction 0.7 and mass-proportional damping
// over `compaction_cycles` at the constant rate that ends exactly at `fraction`, then
// `relaxation_cycles` at zero rate.
struct PackingProtocol {
  int n = 512;
  double radius = 0.003;           // m
  double density = 2230;           // kg/m³
  double fraction = 0.60;          // target solid fraction (1 − VMA)
  double gas_fraction = 0.30;      // solid fraction of the random placement
  std::uint64_t seed = 1995;
  double kn = 2.5e5, ks = 1.25e5;  // N/m
  double friction = 0.7;
  double time_fraction = 0.1;      // FRACTION during compaction and relaxation
  double damp_frac = 0.5, damp_freq = 1000;  // DAMPING frac freq (Hz), mass-proportional
  long compaction_cycles = 2000;
  long relaxation_cycles = 1000;
  int threads = 1;                 // does not change the result
};

// Sphere centres in [0, L) of the cell and their radii.
struct Packing {
  Vec3 cell = Vec3::Zero();        // lx ly lz
  std::vector<Vec3> pos;
  std::vector<double> radius;
  int size() const { return static_cast<int>(pos.size()); }
  double solid_fraction() const;
  bool operator==(const Packing&) const = default;
};

// Reorders the spheres by box of a grid of boxes about `box` wide (z, then y, then x; stable), so that
// spheres close in space are close in memory. The engine's contact order follows particle order.
void sort_spatially(Packing& p, double box);

// k×k×k periodic copies of p in a cell k times larger (sphere i of copy (cx, cy, cz) is number
// ((cz·k + cy)·k + cx)·n + i).
Packing tile_packing(const Packing& p, int k);

using PackingProgress = std::function<void(const std::string& stage, const Measurement&)>;

// Runs the protocol; the result depends on the protocol fields (threads excepted) only. The spheres
// come sorted spatially (sort_spatially with boxes one diameter wide).
Packing build_packing(const PackingProtocol& proto, const PackingProgress& progress = {});

// The packing as it stands in an engine (positions and radii).
Packing packing_of(const Engine& e);

// An engine holding the packing: START with the packing's cell, capacity n, the given seed; the
// distinct radii become size types 1.. in descending order (at most 5), all of surface type 1.
// DENSITY of every size type is set to `density`. Particles are placed by CREATE in file order.
Engine engine_from_packing(const Packing& p, double density, std::uint64_t seed = 1);

// CSV: a first line "# cell lx ly lz", the header "x,y,z,r", then one sphere a line (numbers in their
// shortest round-trip form: reading them back gives the same doubles). Files are written to a temporary name and renamed.
void write_packing_csv(const Packing& p, const std::string& path);
Packing read_packing_csv(const std::string& path);

// LAMMPS data file for atom_style sphere: box 0..lx etc., one atom type, and the Atoms section as
// "id type diameter density x y z" (density: mass per volume). Reading accepts the files this writes
// (and LAMMPS's own write_data output for a single-type sphere system with a zero-origin box).
void write_lammps_data(const Packing& p, double density, const std::string& path);
Packing read_lammps_data(const std::string& path, double* density = nullptr);

}  // namespace asbal::dem
