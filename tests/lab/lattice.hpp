// A lattice whose answer is known: a simple cubic array of spheres (radius R, spacing a = 2R + gap)
// joined by Burgers binder bridges only (Type II, gap < Lmin). Under an axial stress σ33 each z bridge
// carries σ33 a²/(2R), its elongation is a ε33, so the lattice's compliance is (a²/2R) × the bridge's
// (no Poisson coupling: the x and y bridges are not strained). Shared by the lab tests.
#pragma once

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "dem/engine.hpp"

namespace asbal::testing {

struct Lattice {
  double R = 1.0, gap = 0.05, lmin = 0.1;
  rheology::Burgers binder{1e6, 2e4, 5e5, 1e5};  // contact Km, Cm, Kk, Ck (force/length, force·time/length)
  double a() const { return 2 * R + gap; }
  // Creep compliance of the bridge's Burgers element: 1/Km + t/Cm + (1 − e^{−Kk t/Ck})/Kk.
  double bridge_compliance(double t) const {
    return 1 / binder.E1 + t / binder.eta1 + (1 - std::exp(-binder.E2 * t / binder.eta2)) / binder.E2;
  }
  double lattice_factor() const { return a() * a() / (2 * R); }  // strain per stress ÷ bridge compliance

  // k³ spheres; the density sets the engine's time step to dt (a perfect lattice in a periodic cell
  // follows the affine field exactly, every particle alike, so the mass changes nothing else).
  dem::Engine build(int k, double dt) const {
    dem::Engine e(k * a(), k * a(), k * a(), 1, k * k * k, 1);
    e.set_radius(1, R);
    const double kn = 1e7, fraction = 0.05;
    const double m = kn * std::pow(dt / (2 * fraction), 2);
    e.set_density(1, m / (4.0 / 3 * std::numbers::pi * R * R * R));
    for (int z = 0; z < k; ++z)
      for (int y = 0; y < k; ++y)
        for (int x = 0; x < k; ++x) e.create({(x + 0.5) * a(), (y + 0.5) * a(), (z + 0.5) * a()}, 1, 1);
    e.set_normal(1, 1, kn, binder);
    e.set_shear(1, 1, kn / 2, binder);
    e.set_friction(1, 1, 0.5, 10.0);
    e.set_cohesion(1, 1, 0, 1e12, lmin);  // Lmin > gap: every neighbour is a Type II bridge
    e.set_binder_tension(true);            // the bridge pulls as it pushes: the linear element
    e.set_fraction(fraction);
    return e;
  }
};

// run() must throw std::invalid_argument whose message names the option.
template <class F>
void expect_refused(F&& run, const std::string& option) {
  try {
    run();
    ADD_FAILURE() << option << " accepted";
  } catch (const std::invalid_argument& x) {
    EXPECT_NE(std::string(x.what()).find(option), std::string::npos) << x.what();
  }
}

}  // namespace asbal::testing
