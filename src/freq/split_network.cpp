#include "freq/split_network.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "freq/contact_block.hpp"

namespace asbal::freq {

namespace {
constexpr double kRegularisation = 1e-10;

bool carries(const SplitContact& c) { return c.kn0 != 0 || c.kt0 != 0 || c.gn != 0 || c.gt != 0; }
}  // namespace

SplitNetwork split_network(const dem::Linearisation& lin, bool initial_stress) {
  if (!lin.split)
    throw std::invalid_argument("frequency sweep: the specimen's contact law has no aggregate/binder split (the built-in "
                                "law with exact binder integration has)");
  SplitNetwork net;
  net.particles = lin.particles;
  net.volume = lin.cell.x() * lin.cell.y() * lin.cell.z();
  net.models = static_cast<int>(lin.binders.size());
  net.mass = lin.mass, net.inertia = lin.inertia;
  for (const auto& c : lin.contacts) {
    SplitContact s;
    s.a = c.a, s.b = c.b, s.n = c.normal, s.branch = c.branch, s.Ra = c.ra, s.Rb = c.rb;
    s.kn0 = c.kn_agg, s.kt0 = c.kt_agg, s.gn = c.gn, s.gt = c.gt, s.mn = c.mn, s.mt = c.mt;
    const double d = c.branch.norm();
    if (initial_stress && d > 0) s.kg = -c.fn / d;
    net.contacts.push_back(s);
  }
  return net;
}

Network network_at(const SplitNetwork& net, const std::vector<cplx>& z) {
  if (static_cast<int>(z.size()) != net.models) throw std::invalid_argument("network_at: one modulus per binder model");
  Network out;
  out.particles = net.particles, out.volume = net.volume;
  for (const auto& c : net.contacts) {
    LinearContact l;
    l.a = c.a, l.b = c.b, l.n = c.n, l.branch = c.branch, l.Ra = c.Ra, l.Rb = c.Rb, l.kg = c.kg;
    l.kn = c.kn0 + (c.mn < 0 ? cplx(0) : c.gn * z[static_cast<std::size_t>(c.mn)]);
    l.kt = c.kt0 + (c.mt < 0 ? cplx(0) : c.gt * z[static_cast<std::size_t>(c.mt)]);
    out.contacts.push_back(l);
  }
  return out;
}

System assemble(const SplitNetwork& net, bool mass) {
  if (!(net.volume > 0)) throw std::runtime_error("linear response: the cell volume must be positive");
  System sys;
  for (const auto& c : net.contacts)
    if (carries(c)) sys.edges.push_back({c.a, c.b, c.branch}), sys.stiff.push_back(c.kn0 != 0 || c.kt0 != 0);
  sys.dofs = number_dofs(net.particles, sys.edges, net.contacts.size());
  const Dofs& d = sys.dofs;
  const int n = d.n, M = net.models;
  sys.has_mass = mass;
  sys.terms.resize(static_cast<std::size_t>(1 + M + (mass ? 1 : 0)));
  std::vector<std::vector<Eigen::Triplet<double>>> trip(sys.terms.size());
  // every contact adds its 16 blocks of 3 × 3 to the aggregate term (and to the binder's, with one model)
  for (std::size_t t = 0; t < std::min<std::size_t>(trip.size(), M == 1 ? 2 : 1); ++t) trip[t].reserve(144 * sys.edges.size());
  std::vector<Eigen::Triplet<double>> geo;
  for (auto& t : sys.terms) {
    t.F = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(n, 6);
    t.S = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n);
    t.C.setZero();
  }
  auto add = [&](std::size_t t, const ContactBlock<double>& blk, const std::array<int, 4>& cols) {
    Term& term = sys.terms[t];
    term.C += blk.C;
    for (int p = 0; p < 4; ++p) {
      if (cols[p] < 0) continue;
      for (int q = 0; q < 4; ++q) {
        if (cols[q] < 0) continue;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) trip[t].emplace_back(cols[p] + i, cols[q] + j, blk.K(3 * p + i, 3 * q + j));
      }
      term.F.middleRows<3>(cols[p]) += blk.F.middleRows<3>(3 * p);
      term.S.middleCols<3>(cols[p]) += blk.S.middleCols<3>(3 * p);
    }
  };
  for (const auto& c : net.contacts) {
    if (!carries(c)) continue;
    const auto a = static_cast<std::size_t>(c.a), b = static_cast<std::size_t>(c.b);
    const std::array<int, 4> cols{d.trans[a], d.rot[a], d.trans[b], d.rot[b]};
    add(0, contact_block<double>(c.n, c.branch, c.Ra, c.Rb, c.kn0, c.kt0, c.kg), cols);
    if (c.kg != 0) {
      const auto g = contact_block<double>(c.n, c.branch, c.Ra, c.Rb, 0.0, 0.0, c.kg);
      for (int p = 0; p < 4; ++p)
        for (int q = 0; q < 4; ++q)
          if (cols[p] >= 0 && cols[q] >= 0)
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) geo.emplace_back(cols[p] + i, cols[q] + j, g.K(3 * p + i, 3 * q + j));
    }
    for (int m = 0; m < M; ++m) {
      const double gn = c.mn == m ? c.gn : 0, gt = c.mt == m ? c.gt : 0;
      if (gn != 0 || gt != 0) add(static_cast<std::size_t>(1 + m), contact_block<double>(c.n, c.branch, c.Ra, c.Rb, gn, gt, 0), cols);
    }
  }
  if (mass)
    for (int i = 0; i < net.particles; ++i) {
      const auto k = static_cast<std::size_t>(i);
      for (int j = 0; j < 3; ++j) {
        if (d.trans[k] >= 0) trip.back().emplace_back(d.trans[k] + j, d.trans[k] + j, net.mass[k]);
        if (d.rot[k] >= 0) trip.back().emplace_back(d.rot[k] + j, d.rot[k] + j, net.inertia[k]);
      }
    }
  sys.geometric.resize(n, n);
  sys.geometric.setFromTriplets(geo.begin(), geo.end());
  for (std::size_t t = 0; t < sys.terms.size(); ++t) {
    Eigen::SparseMatrix<double>& K = sys.terms[t].K;
    K.resize(n, n);
    K.setFromTriplets(trip[t].begin(), trip[t].end());
    std::vector<Eigen::Triplet<double>>().swap(trip[t]);  // (at 10⁵ spheres a term's triplets are 1 GB)
    if (mass && t + 1 == sys.terms.size()) continue;
    double mean = 0;
    for (int i = 0; i < n; ++i) mean += std::abs(K.coeff(i, i));
    mean /= std::max(n, 1);
    Eigen::SparseMatrix<double> reg(n, n);
    reg.setIdentity();
    K += kRegularisation * mean * reg;
    K.prune([](Eigen::Index, Eigen::Index, double v) { return v != 0.0; });  // the blocks of contacts without this term
  }
  return sys;
}

}  // namespace asbal::freq
