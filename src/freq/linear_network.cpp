#include "freq/linear_network.hpp"

#include "freq/dofs.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <Eigen/Sparse>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <fmt/core.h>

namespace asbal::freq {

namespace {
constexpr double kRegularisation = 1e-10;
using Mat3 = Eigen::Matrix<cplx, 3, 3>;
using Vec3c = Eigen::Matrix<cplx, 3, 1>;

Eigen::Matrix3d cross(const dem::Vec3& n) {
  Eigen::Matrix3d m;
  m << 0, -n.z(), n.y(), n.z(), 0, -n.x(), -n.y(), n.x(), 0;
  return m;
}

Mat3 contact_matrix(const LinearContact& c) {
  const Eigen::Matrix3d nn = c.n * c.n.transpose();
  return c.kn * nn.cast<cplx>() + c.kt * (Eigen::Matrix3d::Identity() - nn).cast<cplx>();
}

bool carries(const LinearContact& c) { return c.kn != cplx(0) || c.kt != cplx(0); }

Eigen::Matrix3d unit_strain(int k) {
  Eigen::Matrix3d e = Eigen::Matrix3d::Zero();
  static constexpr int I[6] = {0, 1, 2, 1, 0, 0}, J[6] = {0, 1, 2, 2, 2, 1};
  if (k < 3) e(k, k) = 1;
  else e(I[k], J[k]) = e(J[k], I[k]) = 0.5;  // engineering shear γ = 1
  return e;
}

}  // namespace

Response linear_response(const Network& net) {
  if (!(net.volume > 0)) throw std::runtime_error("linear response: the cell volume must be positive");
  std::vector<Edge> edges;
  for (const auto& c : net.contacts)
    if (carries(c)) edges.push_back({c.a, c.b, c.branch});
  const Dofs dofs = number_dofs(net.particles, edges, net.contacts.size());
  Response r;
  r.rattlers = dofs.rattlers, r.held = dofs.held;
  const int n = dofs.n;
  const std::vector<int>& first = dofs.rot;
  const std::vector<int>& trans = dofs.trans;
  r.dofs = n;
  // Assembly: each contact's 12 columns (u_a, θ_a, u_b, θ_b), a column −1 where the unknown is held.
  std::vector<Eigen::Triplet<cplx>> trip;
  Eigen::Matrix<cplx, Eigen::Dynamic, 6> F = Eigen::Matrix<cplx, Eigen::Dynamic, 6>::Zero(n, 6);
  std::vector<Eigen::Matrix3d> E(6);
  for (int k = 0; k < 6; ++k) E[static_cast<std::size_t>(k)] = unit_strain(k);
  for (const auto& c : net.contacts) {
    if (!carries(c) || (first[static_cast<std::size_t>(c.a)] < 0 && first[static_cast<std::size_t>(c.b)] < 0)) continue;
    const Mat3 k = contact_matrix(c);
    Eigen::Matrix<double, 3, 12> B;
    B << -Eigen::Matrix3d::Identity(), c.Ra * cross(c.n), Eigen::Matrix3d::Identity(), c.Rb * cross(c.n);
    const int cols[4] = {trans[static_cast<std::size_t>(c.a)], first[static_cast<std::size_t>(c.a)],
                         trans[static_cast<std::size_t>(c.b)], first[static_cast<std::size_t>(c.b)]};
    const Eigen::Matrix<cplx, 12, 12> Kc = B.transpose().cast<cplx>() * k * B.cast<cplx>();
    for (int p = 0; p < 4; ++p) {
      if (cols[p] < 0) continue;
      for (int q = 0; q < 4; ++q) {
        if (cols[q] < 0) continue;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) trip.emplace_back(cols[p] + i, cols[q] + j, Kc(3 * p + i, 3 * q + j));
      }
      for (int s = 0; s < 6; ++s) {
        const Vec3c load = k * (E[static_cast<std::size_t>(s)] * c.branch).cast<cplx>();
        F.block<3, 1>(cols[p], s) -= (B.transpose().cast<cplx>() * load).segment<3>(3 * p);
      }
    }
  }
  Eigen::SparseMatrix<cplx> K(n, n);
  K.setFromTriplets(trip.begin(), trip.end());
  Eigen::Matrix<cplx, Eigen::Dynamic, 6> Q = Eigen::Matrix<cplx, Eigen::Dynamic, 6>::Zero(n, 6);
  if (n > 0) {
    // Mechanisms (a rotation no contact resists, a sphere held by one contact, planes of a lattice
    // without shear springs) get a spring of kRegularisation times the mean diagonal.
    double mean = 0;
    for (int i = 0; i < n; ++i) mean += std::abs(K.coeff(i, i));
    mean /= n;
    for (int i = 0; i < n; ++i) trip.emplace_back(i, i, cplx(kRegularisation * mean));
    K.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<cplx>> lu;
    lu.compute(K);
    if (lu.info() != Eigen::Success)
      throw std::runtime_error(fmt::format("linear response: the stiffness matrix ({} unknowns) is singular: {}", n,
                                           lu.lastErrorMessage()));
    Q = lu.solve(F);
    if (!Q.allFinite()) throw std::runtime_error("linear response: the solution is not finite (an ill-conditioned network)");
  }
  for (const auto& c : net.contacts) {
    if (!carries(c)) continue;
    const Mat3 k = contact_matrix(c);
    auto part = [&](int idx, int s) { return idx < 0 ? Vec3c::Zero().eval() : Q.block<3, 1>(idx, s).eval(); };
    for (int s = 0; s < 6; ++s) {
      const Vec3c u_a = part(trans[static_cast<std::size_t>(c.a)], s), t_a = part(first[static_cast<std::size_t>(c.a)], s);
      const Vec3c u_b = part(trans[static_cast<std::size_t>(c.b)], s), t_b = part(first[static_cast<std::size_t>(c.b)], s);
      const Eigen::Matrix3cd nx = cross(c.n).cast<cplx>();
      const Vec3c delta = u_b - u_a + (E[static_cast<std::size_t>(s)] * c.branch).cast<cplx>() + c.Rb * nx * t_b + c.Ra * nx * t_a;
      const Vec3c f = k * delta;
      const Eigen::Matrix3cd sig = f * ((c.Ra + c.Rb) * c.n).transpose().cast<cplx>() / net.volume;
      const Eigen::Matrix3cd sym = 0.5 * (sig + sig.transpose());
      r.C(0, s) += sym(0, 0), r.C(1, s) += sym(1, 1), r.C(2, s) += sym(2, 2);
      r.C(3, s) += sym(1, 2), r.C(4, s) += sym(0, 2), r.C(5, s) += sym(0, 1);
    }
  }
  return r;
}

double Uniaxial::phase_deg() const { return std::arg(E) * 180 / std::numbers::pi; }

Uniaxial uniaxial(const Voigt& C) {
  const Eigen::FullPivLU<Voigt> lu(C);
  if (!lu.isInvertible()) throw std::runtime_error("uniaxial modulus: the stiffness tensor is singular");
  const Voigt S = lu.inverse();
  return {1.0 / S(2, 2), -(S(0, 2) + S(1, 2)) / (2.0 * S(2, 2))};
}

}  // namespace asbal::freq
