// Stress control of the cell's normal stresses, one time step at a time: each rate ė_ii is chosen each
// step so that σ_ii follows a target that moves within the step (a haversine pulse, a step) rather than
// one held per CYCLE as the deck's servo. Each component has its own control; the coupling between them
// (Poisson's) is part of the drift each one estimates.
//
// The engine's stress measured after a cycle is that of the positions before the cycle's own motion,
// so the rate chosen for cycle k is seen after cycle k+1. With s_j the stress of the positions after
// cycle j, s_j = s_{j−1} + M Δε_j + d_j (M = dσ_ii/dε_ii over a step, d the drift at zero rate:
// the binder's relaxation, the particles' motion), the control predicts s_{k−1} from the measured
// s_{k−2} and the increment already applied, ŝ_{k−1} = s_{k−2} + M Δε_{k−1} + d̂, and sets
//   M Δε_k = (T_k − T_{k−1}) − d̂ + κ (T_{k−1} − ŝ_{k−1}),
// feed-forward of the target's increment and of the drift, plus κ of the remaining error; d̂ follows the
// observed drift with weight β a step (a low-pass, against the particles' ringing). On a specimen that
// flows (the binder above its relaxation times, no skeleton) the drift is the flow, and the control
// keeps the stress without winding up: it has no integral of the error.
#pragma once

#include <optional>

#include "dem/engine.hpp"

namespace asbal::lab {

struct StressControlOptions {
  double kappa = 0.5;   // (0, 1]
  double beta = 0.5;    // [0, 1]; 0: no drift estimate
};

class NormalStressControl {
 public:
  // component 0, 1, 2 (σ11, σ22, σ33); m: the measurement after the last cycle before the test (the
  // stress the control starts from); stiffness M > 0 (stress unit).
  NormalStressControl(int component, const StressControlOptions& o, double stiffness, const dem::Measurement& m);
  // ė_ii for the next cycle, which takes the positions to stress target_next (tension positive), from the
  // measurement after the last cycle; dt the time step; |ė_ii| ≤ max_rate (the increment remembered is the
  // one applied).
  double rate(const dem::Measurement& m, double target_next, double dt, double max_rate);
  double stiffness() const { return M_; }
  // The target that the last measurement's stress corresponds to (the one given two calls before).
  double target_of_last_measurement() const { return T_prev2_; }

 private:
  int i_;
  StressControlOptions o_;
  double M_;
  double s_prev_, v_prev_ = 0, v_prev2_ = 0, T_prev_, T_prev2_, drift_ = 0;
  bool started_ = false;
};

// A test's loading: the axial stress σc + σ(t), the lateral stresses held at σc (or their rates left at
// zero), one cycle a step. Stresses compression positive here.
struct StressPathOptions {
  StressControlOptions control;
  double confinement_Pa = 0;         // >= 0, finite (the drivers check it)
  bool lateral_control = true;
};

class StressPath {
 public:
  // Measures the axial and lateral stiffness on the engine (its state restored) and zeroes its rates.
  StressPath(dem::Engine& e, const StressPathOptions& o);
  // One cycle towards an axial stress σc + axial (Pa, compression positive) at its end.
  const dem::Measurement& step(dem::Engine& e, double axial);
  const dem::Measurement& last() const { return m_; }
  // |σ33 − its target| and the larger |σ11, σ22 − target| of the last measurement (Pa).
  double axial_error() const { return std::abs(m_.s33 - c_[2]->target_of_last_measurement()); }
  double lateral_error() const;
  double axial_stiffness() const { return c_[2]->stiffness(); }

 private:
  StressPathOptions o_;
  dem::Measurement m_;
  std::optional<NormalStressControl> c_[3];
};

// dσ_ii/dε_ii of the specimen over one step (component 0, 1, 2): the strain applied over one cycle, the
// stress read the cycle after, less the same with no strain; the state restored.
double normal_stiffness(dem::Engine& e, int component, double strain = -1e-6);

}  // namespace asbal::lab
