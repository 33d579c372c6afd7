// One contact's part of the linear system (the physics of src/freq, written once for the direct and
// the reduced solve). Unknowns of the pair (u_a, θ_a, u_b, θ_b); the relative displacement of the
// contact points Δ = B q + D ε and of the centres Δc = Bc q + D ε, with D ε = ε d (d the branch); the
// force in the stress's sense (tension positive) f = k Δ + kg P Δc, k = kn n nᵀ + kt (I − n nᵀ),
// P = I − n nᵀ and kg = −fn/|d| the initial-stress (geometric) term of a normal force fn carried
// (compression positive): the force turns with the branch. Energy ½ Δᵀ k Δ + ½ kg Δcᵀ P Δc, so
//   K = Bᵀ k B + kg Bcᵀ P Bc,   load F = −(Bᵀ k D + kg Bcᵀ P D),
// and the stress σ̂ V = sym(f ⊗ (Ra + Rb) n) in Voigt order (11, 22, 33, 23, 13, 12):
//   σ̂ V = S q + C ε,  S = L (k B + kg P Bc),  C = L (k + kg P) D.
#pragma once

#include <Eigen/Dense>

#include "dem/vec3.hpp"

namespace asbal::freq {

template <class T>
struct ContactBlock {
  Eigen::Matrix<T, 12, 12> K;
  Eigen::Matrix<T, 12, 6> F;
  Eigen::Matrix<T, 6, 12> S;
  Eigen::Matrix<T, 6, 6> C;
};

// The unit strains in Voigt order, engineering shear strains (γ = 1).
inline Eigen::Matrix3d unit_strain(int k) {
  Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
  static constexpr int I[6] = {0, 1, 2, 1, 0, 0}, J[6] = {0, 1, 2, 2, 2, 1};
  if (k < 3) e(k, k) = 1;
  else e(I[k], J[k]) = e(J[k], I[k]) = 0.5;
  return e;
}

template <class T>
ContactBlock<T> contact_block(const dem::Vec3& n, const dem::Vec3& branch, double Ra, double Rb, T kn, T kt, double kg) {
  using M3 = Eigen::Matrix<T, 3, 3>;
  Eigen::Matrix3d nx;
  nx << 0, -n.z(), n.y(), n.z(), 0, -n.x(), -n.y(), n.x(), 0;
  const Eigen::Matrix3d nn = n * n.transpose(), P = Eigen::Matrix3d::Identity() - nn;
  const M3 k = kn * nn.cast<T>() + kt * P.cast<T>();
  Eigen::Matrix<double, 3, 12> B, Bc = Eigen::Matrix<double, 3, 12>::Zero();
  B << -Eigen::Matrix3d::Identity(), Ra * nx, Eigen::Matrix3d::Identity(), Rb * nx;
  Bc.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
  Bc.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 3, 6> D;
  for (int s = 0; s < 6; ++s) D.col(s) = unit_strain(s) * branch;
  const Eigen::Matrix<double, 3, 1> l = (Ra + Rb) * n;
  Eigen::Matrix<double, 6, 3> L = Eigen::Matrix<double, 6, 3>::Zero();
  for (int i = 0; i < 3; ++i) L(i, i) = l(i);
  L(3, 1) = 0.5 * l(2), L(3, 2) = 0.5 * l(1);
  L(4, 0) = 0.5 * l(2), L(4, 2) = 0.5 * l(0);
  L(5, 0) = 0.5 * l(1), L(5, 1) = 0.5 * l(0);
  const Eigen::Matrix<T, 3, 12> kB = k * B.cast<T>() + (kg * P * Bc).cast<T>();
  const Eigen::Matrix<T, 3, 6> kD = k * D.cast<T>() + (kg * P * D).cast<T>();
  ContactBlock<T> out;
  out.K = B.transpose().cast<T>() * k * B.cast<T>() + (kg * Bc.transpose() * P * Bc).cast<T>();
  out.F = -(B.transpose().cast<T>() * k * D.cast<T>() + (kg * Bc.transpose() * P * D).cast<T>());
  out.S = L.cast<T>() * kB;
  out.C = L.cast<T>() * kD;
  return out;
}

}  // namespace asbal::freq
