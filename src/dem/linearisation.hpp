// The specimen linearised about its current state (Engine::linearise, src/dem/linearise.cpp): per
// force-carrying contact, what its response to a small harmonic relative motion at ω needs — the
// pair, the geometry (branch through the nearest periodic image, normal, contact-point lever arms),
// the forces it carries (for the initial-stress term), whether it slides, and its complex normal and
// tangential stiffness from the contact law. Where the binder's frequency dependence is one complex
// function per binder model (the built-in law, exact Burgers integration), the stiffness is also split
//   k*(ω) = k_aggregate + g · E*_m(ω),
// k_aggregate real and frequency-independent, g a geometric factor (force/length per unit of the
// model), E*_m the complex modulus of binders[m] (a Burgers or a Prony binder's shape) — so that a solver can form K_agg + Σ_m E*_m(ω) B_m.
#pragma once

#include <complex>
#include <vector>

#include "dem/law/prony_element.hpp"
#include "dem/vec3.hpp"
#include "rheology/elements.hpp"

namespace asbal::dem {

// One binder model of the split: a Burgers element of Maxwell spring 1, or a Prony series of glassy
// stiffness 1 (k_inf + Σ k_j = 1). Temperature scales its every time (dashpot, τ_j) alike.
struct BinderShape {
  bool prony = false;
  rheology::Burgers burgers{};
  PronyBinder series{};
  std::complex<double> complex_modulus(double omega) const {
    return prony ? prony_stiffness(series, omega) : burgers.complex_modulus(omega);
  }
};

struct LinearisedContact {
  int a = 0, b = 0;                      // particles, a < b
  Vec3 normal = Vec3::UnitZ();           // unit, a → b
  Vec3 branch = Vec3::Zero();            // centre of b's nearest image − centre of a
  double ra = 0, rb = 0;                 // lever arms of the contact points (the radii)
  double fn = 0;                         // normal force carried, compression positive
  Vec3 fs = Vec3::Zero();                // shear force carried, on b
  bool sliding = false;                  // Mohr–Coulomb limit reached: no tangential stiffness
  std::complex<double> kn = 0, kt = 0;   // complex stiffness at ω (force/length)
  // The split (valid where Linearisation::split): kn = kn_agg + gn·E*_{mn}(ω), kt = kt_agg + gt·E*_{mt}(ω);
  // mn, mt = −1 where the direction has no binder part.
  double kn_agg = 0, kt_agg = 0, gn = 0, gt = 0;
  int mn = -1, mt = -1;
};

struct Linearisation {
  double omega = 0;                      // rad per time unit, the kn, kt above
  double dt = 0;                         // the engine's time step (laws whose stiffness depends on it)
  Vec3 cell = Vec3::Zero();              // lx ly lz
  double shear_step = 0;                 // x-offset of the image across the y boundary
  int particles = 0;
  std::vector<Vec3> positions;           // centres, in the cell
  std::vector<double> mass, inertia;     // per particle (the inertia term −ω² M)
  std::vector<LinearisedContact> contacts;  // the force-carrying ones with stiffness, in contact order
  bool split = false;                    // every contact's split holds (the built-in law, exact binder)
  std::vector<BinderShape> binders;      // the binder models: E*_m(ω) = binders[m].complex_modulus(ω)
};

}  // namespace asbal::dem
