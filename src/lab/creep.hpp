// Static creep: a constant axial stress σ0 (above the confinement σc, held on all three axes) from t = 0,
// the axial strain ε(t) recorded on a logarithmic time axis, the creep compliance D(t) = ε(t)/σ0.
// Stresses and strains compression positive here.
#pragma once

#include <vector>

#include "dem/engine.hpp"
#include "lab/stress_control.hpp"

namespace asbal::lab {

struct CreepOptions {
  double stress_Pa = 100e3;          // σ0
  double confinement_Pa = 0;         // σc
  double duration_s = 10;            // (0, 1e5]
  // The quasi-static rule of the other tests (lab/dynamic_modulus.hpp): Δt = dt_s exactly, every density
  // scaled so that it is step_fraction of the critical step, × density_factor.
  double dt_s = 1e-3;
  double step_fraction = 0.2;
  double density_factor = 1;
  StressControlOptions control;       // the axial stress control's (lab/stress_control.hpp)
  bool lateral_control = true;       // hold the lateral stresses at σc
  int samples_per_decade = 10;       // 1..1000
};

struct CreepSample {
  double t_s;                        // since the load was applied
  double axial_strain;               // compression positive, rebased at t = 0
  double lateral_strain;             // mean of ε11 and ε22, compression positive
  double axial_stress_Pa;            // σ33 − σc reached (compression positive)
  double compliance_per_Pa;          // D(t) = ε(t)/σ0
};

struct CreepResult {
  std::vector<CreepSample> samples;  // at the first step, then samples_per_decade a decade, and the end
  double dt = 0;
  double density_factor = 0;         // × the densities as saved: the rule's × the option's
  long steps = 0;
  double stiffness_Pa = 0, lowest_frequency_Hz = 0;  // as RepeatedLoadResult's
};

// Throws std::invalid_argument naming the option for input out of range.
CreepResult creep(dem::Engine& e, const CreepOptions& opt);

}  // namespace asbal::lab
