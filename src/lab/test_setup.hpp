// What every test on a saved specimen sets up before it loads it (dynamic modulus, flow number): the
// specimen read from its state file, the binder of every binder pair set from a binder model at a
// temperature (CONSTANTS FILM, the model's Prony series at T: deck/temperature's computation), and a
// lateral servo that holds s11 and s22 at a target while the axial strain is driven.
//
// Units: the specimen's (mm, s, Pa); temperatures °C; stresses tension positive.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "deck/temperature.hpp"
#include "dem/engine.hpp"

namespace asbal::lab {

// The specimen of a state file (asbal specimen, a deck's SAVE), its threads and binder tension set.
// Throws std::runtime_error naming the file when it cannot be read.
dem::Engine load_specimen(const std::string& sav, int threads, bool binder_tension);

// VMA and VFA (%) from the specimen's summary (NAME.json beside NAME.sav, asbal specimen); false
// when there is none or it lacks them.
bool specimen_volumetrics(const std::string& sav, double& vma_pct, double& vfa_pct);

// The binder at a temperature: a binder model file (Prony terms and a shift law) at temperature_C,
// every modulus × mastic (the stiffening by the fines).
struct BinderAtTemperature {
  std::string model_file;  // empty: the specimen's binder constants as saved
  double temperature_C = 25;
  double mastic = 1;
};

// Reads the model and checks that its shift law covers every temperature given; errors name the
// option (--binder-model, --temperature, --mastic) and what was expected.
deck::TemperatureBinder load_binder_for(const BinderAtTemperature& b, const std::vector<double>& temperatures_C);

// Sets the binder of every surface pair that has one to the model at T (CONSTANTS FILM: the Prony
// strengths are moduli in Pa, the engine turns them into contact constants by A_pap/Lmin). Returns
// one line saying what was set.
std::string set_binder_at(dem::Engine& e, const deck::TemperatureBinder& b, double T_C);

// The lateral servo of a test: each step it sets the lateral strain increments (11 and 22 each) from
// the lateral stresses measured after the last step, a PI law in velocity form,
//   Δε_k = Δε_{k−1} − [kp (e_k − e_{k−1}) + ki e_k] / M,   e = s_ii − target,
// M the lateral stiffness (Pa). The increment carries on what the last one did (the Poisson coupling of
// a smooth axial strain), the two terms correct it. The engine's stress after a step is that of the
// strain before the step's own increment, a delay of one step: with it the law is stable for an M
// down to half the specimen's (a loop gain up to 2) at the default gains, and its error is a few
// tenths of a per cent of the coupled lateral stress at 200 steps a period (docs/lab.md §3).
struct LateralServoOptions {
  double target_Pa = 0;   // the lateral stress held (tension positive: −confinement)
  double kp = 0.3, ki = 0.1;
};

class LateralServo {
 public:
  LateralServo(const LateralServoOptions& o, double stiffness_Pa);
  // The lateral strain rates (11, 22) for the next step from the stresses measured after the last one.
  std::pair<double, double> rates(const dem::Measurement& m, double dt);
  double stiffness() const { return M_; }

 private:
  LateralServoOptions o_;
  double M_;
  double d_[2] = {0, 0}, e_prev_[2] = {0, 0};
  bool started_ = false;
};

// The stiffness M of the servo's law: the instantaneous axial stiffness of the specimen, measured by
// one small axial step (state restored), times the lateral factor (both laterals move together).
double lateral_stiffness(dem::Engine& e, double strain = 1e-6);

}  // namespace asbal::lab
