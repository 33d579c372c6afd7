// The dynamic-modulus schedule of AASHTO T 342: every temperature, at each the frequencies from the
// highest down with the standard's cycle counts, on one specimen; the binder set at each temperature
// from a binder model (lab/test_setup.hpp), the test state carried from one frequency to the next.
// Before the first frequency of a temperature the inertia check: the same test at the density
// factor and at twice it, from the same state, and the change of |E*|; where it exceeds the
// tolerance the temperature's steps per period double and the check runs again.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "deck/temperature.hpp"
#include "lab/dynamic_modulus.hpp"

namespace asbal::lab {

// T 342's frequencies (Hz), from the highest, with the cycles at each; its temperatures (°C).
inline const std::vector<double> kT342Hz{25, 10, 5, 1, 0.5, 0.1};
inline const std::vector<int> kT342Cycles{200, 200, 100, 20, 15, 15};
inline const std::vector<double> kT342TemperaturesC{-10, 4.4, 21.1, 37.8, 54.4};
int t342_cycles(double f_Hz);  // the standard's count at its frequencies; 10 elsewhere

struct ScheduleOptions {
  std::vector<double> temperatures_C = kT342TemperaturesC;  // with a binder model; else one run as saved
  std::vector<double> frequencies_Hz = kT342Hz;
  int cycles = 0;                 // 0: t342_cycles at each frequency
  DynamicModulusOptions test;     // amplitude, steps per period, servo, damping (frequency, cycles set here)
  int inertia_check_cycles = 10;  // 0: no check; else both runs of the check have so many cycles
  // A check whose |E*| changes by more than this doubles the temperature's steps per period (the
  // masses a quarter) and runs again, at most max_doublings times.
  double inertia_tolerance = 0.01;
  int max_doublings = 2;
};

struct SchedulePoint {
  double T_C = 0;                 // NaN without a binder model
  double f_Hz = 0;
  int cycles = 0;
  double log_shift = 0;           // the binder model's log10 a(T)/a(Tref)
  DynamicModulusResult r;         // without its trace
};

struct InertiaCheck {
  double T_C = 0, f_Hz = 0;
  int steps_per_period = 0;
  double E1_Pa = 0, E2_Pa = 0;    // |E*| at the density factor and at twice it
  double phase1_deg = 0, phase2_deg = 0;
  double change() const { return E2_Pa / E1_Pa - 1; }
};

struct ScheduleResult {
  std::vector<SchedulePoint> points;
  std::vector<InertiaCheck> checks;
  double seconds = 0;             // wall time of the whole schedule
  long steps = 0;                 // time steps of every test, the inertia checks' included
};

using ScheduleProgress = std::function<void(const SchedulePoint*, const InertiaCheck*)>;

// Runs the schedule on copies of the specimen (one a temperature). binder null: the specimen's binder
// as saved, one pass over the frequencies (T_C NaN). Throws std::invalid_argument naming the option.
ScheduleResult run_schedule(const dem::Engine& specimen, const deck::TemperatureBinder* binder, const ScheduleOptions& o,
                            const ScheduleProgress& progress = {});

}  // namespace asbal::lab
