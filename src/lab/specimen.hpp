// A virtual specimen from a mix design: the spheres of the coarse aggregate (one size type per sieve
// interval, at most five) placed at random in a periodic cube, then compacted by the servo at a
// constant mean stress until the model VMA of the design is reached (its air voids), and rested.
//
// Units: mm, s, Pa (forces Pa·mm², stiffness Pa·mm), as the dissertation's decks; the density is the
// mass-scaled one of the decks (per mm³).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "dem/engine.hpp"
#include "lab/mix_design.hpp"

namespace asbal::lab {

struct SpecimenOptions {
  long particles = 10000;          // about this many spheres
  std::uint64_t seed = 1;
  double placement_fraction = 0.25;  // solid fraction of the random placement, before compaction
  // Contact constants (the dissertation's Example 1): aggregate springs, friction, Burgers binder.
  double kn = 2e8, ks = 1e8;       // Pa·mm
  double friction = 1.0, binder_friction = 0.0;
  double compaction_friction = 0.1;  // during compaction, as the decks lower it
  rheology::Burgers binder_n{2e6, 2e5, 2e4, 2e2}, binder_s{2e6, 2e5, 2e4, 2e2};
  double cohesion = 0, binder_cohesion = 1e5;  // Pa
  double lmin_mm = 0;              // 0: twice the mastic coating on the spheres (see SpecimenReport)
  double density = 1000;           // mass-scaled, per mm³
  double fraction = 0.05;          // FRACTION of the critical time step
  double pressure_Pa = 600e3;      // compaction mean stress (the gyratory compactor's 600 kPa)
  double strain_per_cycle = 5e-5;  // the servo's rate limit, as a strain per cycle
  // Skeleton mode: compact at `pressure` until the packing jams (its volume stops changing) instead of to
  // the design's volume, then rest with the mean stress servo-held at `rest_stress_Pa` (compression
  // positive). The spheres then stand for the coarse aggregate and the share of the fines that fills the
  // design's coarse volume up to the jammed packing (SpecimenReport::lumped_fines).
  bool skeleton = false;
  double rest_stress_Pa = 0;
  long max_cycles = 200000;        // compaction budget
  long rest_cycles = 2000;
  long check_every = 50;           // cycles between checks of the target
  int threads = 1;
  std::function<void(const std::string& stage, const dem::Measurement&)> progress;
};

struct SpecimenReport {
  Volumetrics design;
  std::vector<SizeClass> classes;  // as placed (size type i+1 is classes[i])
  double lmin_mm = 0;
  double mastic_coating_mm = 0;    // mastic (fines + binder + air) volume / sphere surface area
  double target_model_vma = 0;
  long compaction_cycles = 0, rest_cycles = 0;
  dem::Measurement final;          // after the rest
  // The specimen's volumetrics from its cell volume, the mastic held at the design's volume per
  // sphere volume: air voids, VMA and VFA as the standard defines them.
  double Va = 0, VMA = 0, VFA = 0;
  double sphere_fraction = 0;      // of the cell, after the rest
  double lumped_fines = 0;         // skeleton mode: fraction of the fines' volume counted in the spheres
};

// Throws std::invalid_argument at once for a design that cannot be built (no aggregate above the cut,
// a sphere fraction above random close packing, more than five sieve intervals, too many particles)
// and std::runtime_error when compaction stalls before the target.
struct Specimen {
  dem::Engine engine;
  SpecimenReport report;
};
Specimen build_specimen(const MixDesign& mix, const SpecimenOptions& opt = {});

// The largest sphere fraction a random packing of spheres can be compacted to here (random close
// packing, a little above the monosized 0.64 for graded spheres).
inline constexpr double kMaxSphereFraction = 0.66;
inline constexpr long kMaxSpecimenParticles = 2'000'000;

}  // namespace asbal::lab
