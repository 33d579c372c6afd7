#include "freq/linear_network.hpp"

#include "freq/contact_block.hpp"
#include "freq/dofs.hpp"

#include <array>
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

bool carries(const LinearContact& c) { return c.kn != cplx(0) || c.kt != cplx(0); }

// The contact's unknowns' first indices (u_a, θ_a, u_b, θ_b), −1 where held.
std::array<int, 4> columns(const Dofs& d, const LinearContact& c) {
  const auto a = static_cast<std::size_t>(c.a), b = static_cast<std::size_t>(c.b);
  return {d.trans[a], d.rot[a], d.trans[b], d.rot[b]};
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
  const int n = r.dofs = dofs.n;
  std::vector<Eigen::Triplet<cplx>> trip;
  Eigen::Matrix<cplx, Eigen::Dynamic, 6> F = Eigen::Matrix<cplx, Eigen::Dynamic, 6>::Zero(n, 6);
  for (const auto& c : net.contacts) {
    if (!carries(c)) continue;
    const auto cols = columns(dofs, c);
    const auto blk = contact_block<cplx>(c.n, c.branch, c.Ra, c.Rb, c.kn, c.kt, c.kg);
    for (int p = 0; p < 4; ++p) {
      if (cols[p] < 0) continue;
      for (int q = 0; q < 4; ++q) {
        if (cols[q] < 0) continue;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) trip.emplace_back(cols[p] + i, cols[q] + j, blk.K(3 * p + i, 3 * q + j));
      }
      F.middleRows<3>(cols[p]) += blk.F.template middleRows<3>(3 * p);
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
    const auto cols = columns(dofs, c);
    const auto blk = contact_block<cplx>(c.n, c.branch, c.Ra, c.Rb, c.kn, c.kt, c.kg);
    Eigen::Matrix<cplx, 6, 6> sig = blk.C;
    for (int p = 0; p < 4; ++p)
      if (cols[p] >= 0) sig += blk.S.template middleCols<3>(3 * p) * Q.middleRows<3>(cols[p]);
    r.C += sig / net.volume;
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
