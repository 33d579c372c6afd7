// The repeated-load (flow number) test, AASHTO T 378 / NCHRP 9-29: haversine axial stress pulses
// σ(t) = σd sin²(π t / t_load) for t_load (0.1 s), then a rest (0.9 s) at the contact stress, on top of
// the confinement σc held on all three axes; the permanent axial strain read at the end of each rest;
// stop at a number of cycles (10,000) or a permanent strain (5 %); the flow number from Francken's fit
// (lab/flow_number.hpp). Stresses compression positive here, the engine's tension positive.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dem/engine.hpp"
#include "lab/flow_number.hpp"
#include "lab/stress_control.hpp"

namespace asbal::lab {

struct PulseSchedule {
  double load_s = 0.1, rest_s = 0.9;    // haversine duration, rest (s)
  // The quasi-static rule (lab/dynamic_modulus.hpp, quasi_static_step, at the frequency 1/t_load):
  // Δt = t_load/steps_per_load exactly, every density × the rule's factor × density_factor.
  int steps_per_load = 100;
  double step_fraction = 0.2;           // the rule's Δt as a fraction of the critical step
  double density_factor = 1;
  StressControlOptions control;          // the axial stress control's (lab/stress_control.hpp)
};

struct RepeatedLoadOptions {
  PulseSchedule schedule;
  double deviator_Pa = 600e3;           // σd, the haversine's peak above the confinement
  double confinement_Pa = 0;            // σc, on all three axes (0: unconfined)
  double contact_Pa = 0;                // axial stress kept above σc in the rest (seating load)
  bool lateral_control = true;          // hold the lateral stresses at σc (else the lateral rates stay zero)
  int max_cycles = 10000;               // stop rule: cycles, 1..kMaxPulseCycles
  double max_strain = 0.05;             // stop rule: permanent axial strain, (0, 0.5]
  int seating_steps = 0;                // steps at σc + contact before the first pulse (strains rebased after)
};
inline constexpr int kMaxPulseCycles = 100000;

struct PulseCycle {
  int cycle;                            // 1-based
  double time_s;                        // at the end of its rest, from the first pulse
  double permanent_strain;              // axial, compression positive, at the end of the rest
  double peak_strain;                   // largest axial strain in the cycle
  double resilient_strain;              // peak − permanent
  double peak_stress_Pa;                // largest axial stress reached (compression positive)
  double stress_error_Pa;               // largest |σ33 − target| in the cycle
  double lateral_error_Pa;              // largest |σ11 or σ22 − target| in the cycle
  double coordination;
};

struct RepeatedLoadResult {
  std::vector<PulseCycle> cycles;
  std::string stop_reason;              // "cycles" or "strain"
  double dt = 0;                        // the time step used
  double density_factor = 0;            // × the densities as saved: the quasi-static rule's × the option's
  long steps_per_cycle = 0;
  double stiffness_Pa = 0;              // the axial dσ33/dε33 over one step (the control's)
  double lowest_frequency_Hz = 0;       // estimate of the specimen's lowest mode: c/(2 L), c = sqrt(stiffness/ρ)
  std::optional<FlowNumber> flow;       // Francken's fit (six cycles or more)
};

// Called after every cycle (for progress and intermediate files); may be empty.
using PulseProgress = std::function<void(const RepeatedLoadResult&)>;

// Runs the test on the engine as it stands. Throws std::invalid_argument naming the option for input
// out of range (durations ≤ 0 or above 100 s, stresses negative or not finite, stop rules out of range).
RepeatedLoadResult repeated_load(dem::Engine& e, const RepeatedLoadOptions& opt, const PulseProgress& progress = {});

// dεp/dN per cycle: central differences, one-sided at the ends (0 for fewer than two cycles).
std::vector<double> permanent_strain_rate(const std::vector<PulseCycle>& cycles);

// The haversine pulse at t within a cycle of the schedule: σd sin²(π t/t_load) for t < t_load, else 0.
double haversine(double t, double load_s, double deviator);

// Checks a schedule (the option names as the command's); sets the densities and the time step by the
// quasi-static rule; returns the steps of a load and of a rest.
struct PulseSteps {
  long load = 0, rest = 0;
  double dt = 0, density_factor = 0;  // the rule's × the option's
};
PulseSteps apply_schedule(dem::Engine& e, const PulseSchedule& s);
// The estimated lowest frequency of the specimen (Hz) from an axial stiffness: the cell's mass density.
double lowest_frequency(const dem::Engine& e, double stiffness);

}  // namespace asbal::lab
