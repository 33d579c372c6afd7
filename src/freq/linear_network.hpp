// The specimen's linear response to a small harmonic strain: at the strains of a dynamic-modulus test
// the contact network does not change, so the fluctuating displacements and rotations of the spheres
// under a macroscopic strain amplitude ε̂ e^{iωt} solve one complex, symmetric, sparse system
//   K*(ω) q̂ = f̂(ε̂),   K* = Σ_c B_cᵀ k*_c B_c,   f̂ = −Σ_c B_cᵀ k*_c ε̂ d_c,
// with, per contact c between a and b, the relative displacement of the contact points
//   Δ = u_b − u_a + ε̂ d + Rb n × θ_b + Ra n × θ_a   (d the branch vector, n the normal a → b),
// k*_c = kn* n nᵀ + kt* (I − n nᵀ) its complex stiffness, and the stress amplitude
//   σ̂ = (1/V) Σ_c (k*_c Δ) ⊗ (Ra + Rb) n   (the engine's branch formula, tension positive),
// and an optional initial-stress term per contact (freq/contact_block.hpp).
// Spheres without a force-carrying contact (rattlers) are left out; a cluster that does not span the
// cell is held still (it carries no stress); a network that does not span the cell is an error.
// Mechanisms of the spanning network (a rotation no contact resists, a sphere held by one contact) get
// a spring of 1e-10 times the mean diagonal stiffness: the stress they change is of that order.
#pragma once

#include <complex>
#include <vector>

#include <Eigen/Dense>

#include "dem/vec3.hpp"

namespace asbal::freq {

using cplx = std::complex<double>;
using Voigt = Eigen::Matrix<cplx, 6, 6>;  // order 11, 22, 33, 23, 13, 12; engineering shear strains

struct LinearContact {
  int a = 0, b = 0;
  dem::Vec3 n = dem::Vec3::UnitZ();       // unit normal a → b
  dem::Vec3 branch = dem::Vec3::Zero();   // centre of b's image − centre of a
  double Ra = 0, Rb = 0;
  cplx kn = 0, kt = 0;                    // complex normal and tangential stiffness at ω
  double kg = 0;                          // initial-stress term −fn/|branch| (freq/contact_block.hpp)
};

struct Network {
  int particles = 0;
  double volume = 0;                      // of the cell
  std::vector<LinearContact> contacts;
};

struct Response {
  Voigt C = Voigt::Zero();                // σ̂ = C ε̂
  int rattlers = 0;                       // spheres without stiffness, left out
  int held = 0;                           // spheres of clusters that do not span the cell, held still
  int dofs = 0;                           // unknowns solved for
};

// Throws std::runtime_error naming what is wrong when the network has no contact with stiffness or
// does not span the cell (the specimen has lost its skeleton), or when the system is singular.
Response linear_response(const Network& net);

// Uniaxial loading with the lateral stresses zero: E* = 1/S33, ν* = −(S13 + S23)/(2 S33), S = C⁻¹.
struct Uniaxial {
  cplx E = 0, nu = 0;
  [[nodiscard]] double modulus() const { return std::abs(E); }
  [[nodiscard]] double phase_deg() const;
};
Uniaxial uniaxial(const Voigt& C);

}  // namespace asbal::freq
