// The generalised Maxwell (Prony) binder element of one direction of a contact (docs/model.md §4.2):
// n Maxwell branches (strength k_j, relaxation time τ_j) and an equilibrium spring k_inf in
// parallel. Each branch is stepped exactly for a relative velocity constant over the step,
//   f_j ← a_j f_j + b_j (−v),  a_j = exp(−Δt/τ_j),  b_j = k_j τ_j (1 − a_j),
// the spring as a branch of infinite time (a = 1, b = k_inf Δt). Forces are kept in the sign of the
// stored force (compression / force on b), so the element is driven by minus the relative velocity;
// the shear element acts componentwise. The branch forces are the contact's history columns: the
// normal element's m_n first, then the shear element's x, y and z components (m_s each).
#pragma once

#include <array>
#include <cmath>
#include <complex>

namespace asbal::dem {

inline constexpr int kMaxBinderTerms = 32;

// One direction's Prony binder: strengths k (force/length in CONSTANTS AS-GIVEN; Pa in CONSTANTS
// FILM, where the contact's are k·area/Lmin, shear E/3, as for Burgers), relaxation times tau
// (time), and the equilibrium spring k_inf (same unit as k; 0 for a binder, which flows).
// Terms at and beyond n are zero (Engine::set_binder_prony keeps them so).
struct PronyBinder {
  int n = 0;
  std::array<double, kMaxBinderTerms> k{}, tau{};
  double k_inf = 0;
  bool active() const { return n > 0 || k_inf > 0; }
  int branches() const { return n + (k_inf > 0 ? 1 : 0); }   // the history columns of one component
  double instantaneous() const {                              // k_inf + Σ k_j (the glassy stiffness)
    double s = k_inf;
    for (int j = 0; j < n; ++j) s += k[j];
    return s;
  }
  bool operator==(const PronyBinder&) const = default;
};

// Every strength times f (contact constants from the film's: f = area/Lmin, /3 in shear).
inline PronyBinder scaled(PronyBinder p, double f) {
  for (int j = 0; j < p.n; ++j) p.k[j] *= f;
  p.k_inf *= f;
  return p;
}

// k_inf + Σ k_j iωτ_j/(1 + iωτ_j): force over displacement at angular frequency ω.
inline std::complex<double> prony_stiffness(const PronyBinder& p, double omega) {
  std::complex<double> e = p.k_inf;
  for (int j = 0; j < p.n; ++j) {
    const std::complex<double> iwt(0.0, omega * p.tau[j]);
    e += p.k[j] * iwt / (1.0 + iwt);
  }
  return e;
}

namespace law {

// One direction's branches over one step (prepare(): per pair type; m = 0: no Prony element).
struct PronyStep {
  int m = 0;                                        // PronyBinder::branches()
  std::array<double, kMaxBinderTerms + 1> a{}, b{};  // f ← a f − b v
  bool operator==(const PronyStep&) const = default;
};

inline PronyStep prony_step(const PronyBinder& p, double dt) {
  PronyStep e;
  for (int j = 0; j < p.n; ++j) {
    const double x = dt / p.tau[j];
    e.a[j] = std::exp(-x);
    e.b[j] = p.k[j] * p.tau[j] * -std::expm1(-x);  // k τ (1 − a), without cancellation for Δt ≪ τ
  }
  e.m = p.n;
  if (p.k_inf > 0) {
    e.a[e.m] = 1;
    e.b[e.m] = p.k_inf * dt;
    ++e.m;
  }
  return e;
}

// One branch over the step, driven by v: f ← a_j f − b_j v (T: a double, or a vector of lanes'
// doubles, elastic_lanes.cpp).
template <class T>
inline T prony_branch(const PronyStep& e, int j, const T& f, const T& v) {
  return e.a[j] * f - e.b[j] * v;
}

// The sum of branch forces in one fixed order, four partial sums (branch j in sum j mod 4), then
// (s0 + s1) + (s2 + s3): every path rounds alike, and the adds do not wait on each other.
inline int prony_partial(int j) { return j & 3; }
template <class T>
inline T prony_total(const T& s0, const T& s1, const T& s2, const T& s3) {
  return (s0 + s1) + (s2 + s3);
}
struct PronySum {
  double s[4] = {0, 0, 0, 0};
  void add(int j, double f) { s[prony_partial(j)] += f; }
  double total() const { return prony_total(s[0], s[1], s[2], s[3]); }
};

// A contact's branch columns: column j at f[j·stride] (stride 1 for a contact's own array; the
// engine's store keeps a block of pairs column by column, PairStore).
inline double prony_sum(const double* f, int m, long stride = 1) {
  PronySum s;
  for (int j = 0; j < m; ++j) s.add(j, f[j * stride]);
  return s.total();
}

// The m branch forces f of one component driven by v over the step; returns their sum.
inline double prony_advance(const PronyStep& e, double v, double* f, long stride = 1) {
  PronySum s;
  for (int j = 0; j < e.m; ++j) {
    f[j * stride] = prony_branch(e, j, f[j * stride], v);
    s.add(j, f[j * stride]);
  }
  return s.total();
}

// m branch columns zeroed.
inline void clear_branches(double* f, int m, long stride = 1) {
  for (int j = 0; j < m; ++j) f[j * stride] = 0.0;
}

}  // namespace law
}  // namespace asbal::dem
