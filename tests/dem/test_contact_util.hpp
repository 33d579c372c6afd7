// Shared helpers of the contact-law tests: geometry built from a normal and a gap, and the Burgers
// closed forms of docs/model.md §2 written independently of src/rheology.
#pragma once

#include <cmath>

#include "dem/contact_law.hpp"

namespace asbal::dem::testing {

inline ContactGeometry geometry(const Vec3& n, double gap, double ra, double rb, const Vec3& v_rel = Vec3::Zero()) {
  ContactGeometry g;
  g.normal = n.normalized();
  g.gap = gap;
  g.ra = ra;
  g.rb = rb;
  g.distance = ra + rb + gap;
  g.rel_velocity = v_rel;
  return g;
}

// Burgers element (E1, λ1, E2, λ2) in the p/q form of docs/model.md §2.
struct BurgersForm {
  double p1, p2, q1, q2, r1, r2, E1;
  BurgersForm(double E1_, double l1, double E2, double l2)
      : p1(l1 / E1_ + l1 / E2 + l2 / E2), p2(l1 * l2 / (E1_ * E2)), q1(l1), q2(l1 * l2 / E2), r1(0), r2(0), E1(E1_) {
    const double A = std::sqrt(std::abs(p1 * p1 - 4 * p2));
    r1 = (p1 + A) / (2 * p2);
    r2 = 1 / (p2 * r1);  // r1 r2 = 1/p2, without the cancellation of (p1 − A)/(2 p2)
  }
  // docs/model.md §2.1 as printed: σ(t) at constant rate from σ(0) = s0 (its σ̇(0+) is E1·rate).
  double printed(double t, double s0, double rate) const {
    const double alpha = q1 * rate;
    const double beta = (s0 * (p2 * r1 * r1 - p1 * r1) + rate * (q1 - q2 * r1)) / (p2 * r1 * (r1 - r2));
    const double gamma = (s0 * (p1 * r2 - p2 * r2 * r2) + rate * (q2 * r2 - q1)) / (p2 * r2 * (r1 - r2));
    return alpha + beta * std::exp(-r1 * t) + gamma * std::exp(-r2 * t);
  }
  // Relaxation modulus E(t) of docs/model.md §2 and its integral over [t0, t1].
  double c1() const { return (q1 - q2 * r1) / (p2 * (r2 - r1)); }
  double c2() const { return -(q1 - q2 * r2) / (p2 * (r2 - r1)); }
  double relaxation(double t) const { return c1() * std::exp(-r1 * t) + c2() * std::exp(-r2 * t); }
  double relaxation_integral(double t0, double t1) const {
    return c1() * (std::exp(-r1 * t0) - std::exp(-r1 * t1)) / r1 + c2() * (std::exp(-r2 * t0) - std::exp(-r2 * t1)) / r2;
  }
};

// Stage-by-stage closed form σ(t) = α + β e^(−r1 t) + γ e^(−r2 t) carrying σ and σ̇ across stages;
// at a rate change σ is continuous and σ̇ jumps by E1 Δrate (the Maxwell spring responds at once).
struct BurgersStages {
  BurgersForm f;
  double sigma = 0, sigma_dot = 0, rate = 0;
  explicit BurgersStages(const BurgersForm& form) : f(form) {}
  double at(double t, double r) const {  // σ at time t into a stage of rate r started from the current state
    const double sd0 = sigma_dot + f.E1 * (r - rate);
    const double alpha = f.q1 * r, u = sigma - alpha;
    const double beta = -(sd0 + f.r2 * u) / (f.r1 - f.r2), gamma = (sd0 + f.r1 * u) / (f.r1 - f.r2);
    return alpha + beta * std::exp(-f.r1 * t) + gamma * std::exp(-f.r2 * t);
  }
  void run(double t, double r) {  // complete a stage of duration t at rate r
    const double sd0 = sigma_dot + f.E1 * (r - rate);
    const double alpha = f.q1 * r, u = sigma - alpha;
    const double beta = -(sd0 + f.r2 * u) / (f.r1 - f.r2), gamma = (sd0 + f.r1 * u) / (f.r1 - f.r2);
    sigma = alpha + beta * std::exp(-f.r1 * t) + gamma * std::exp(-f.r2 * t);
    sigma_dot = -f.r1 * beta * std::exp(-f.r1 * t) - f.r2 * gamma * std::exp(-f.r2 * t);
    rate = r;
  }
};

}  // namespace asbal::dem::testing
