#include "freq/sweep.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <Eigen/SparseLU>
#include <fmt/core.h>

#include "freq/point_residual.hpp"
#include "freq/row_kernels.hpp"
#include "freq/shifted_solver.hpp"

namespace asbal::freq {

namespace {
constexpr int kDirectUnknowns = 20000;  // above: the iterative solves are the faster (2x at 60,000 unknowns)
using Mat = Eigen::MatrixXd;
using CMat = Eigen::MatrixXcd;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Appends the part of W's columns not yet in V's span (twice-classical Gram–Schmidt, then within W).
void extend(Mat& V, Mat W) {
  for (int j = 0; j < W.cols(); ++j) {
    const double nrm = W.col(j).norm();
    if (nrm > 0) W.col(j) /= nrm;
  }
  for (int pass = 0; pass < 2 && V.cols() > 0; ++pass) W -= V * (V.transpose() * W);
  std::vector<int> keep;
  for (int j = 0; j < W.cols(); ++j) {
    for (int pass = 0; pass < 2; ++pass)
      for (int k : keep) W.col(j) -= W.col(k).dot(W.col(j)) * W.col(k);
    const double nrm = W.col(j).norm();
    if (nrm < 1e-10) continue;
    W.col(j) /= nrm;
    keep.push_back(j);
  }
  const auto r0 = V.cols();
  V.conservativeResize(W.rows(), r0 + static_cast<Eigen::Index>(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k) V.col(r0 + static_cast<Eigen::Index>(k)) = W.col(keep[k]);
}

struct Reduced {
  std::vector<Mat> K, F, S;  // Vᵀ K_t V, Vᵀ F_t, S_t V
};
// Brings the projection up to V's columns: only those from `red`'s size on are new (cost r·k·n, not r²·n).
void project(const System& sys, const Mat& V, Reduced& red, bool parallel) {
  const auto r0 = red.K.empty() ? Eigen::Index(0) : red.K[0].rows(), r = V.cols(), k = r - r0;
  if (red.K.empty()) red.K.resize(sys.terms.size()), red.F.resize(sys.terms.size()), red.S.resize(sys.terms.size());
  if (k == 0) return;
  const auto Wn = V.rightCols(k);
  const RowMat W = Wn;
  RowMat KW;
  for (std::size_t t = 0; t < sys.terms.size(); ++t) {
    const Term& term = sys.terms[t];
    multiply_symmetric(term.K, W, KW, parallel);
    const Mat VKW = V.transpose() * KW;  // r × k: the new columns (and, by symmetry, rows)
    Mat K = Mat::Zero(r, r);
    K.topLeftCorner(r0, r0) = red.K[t];
    K.rightCols(k) = VKW;
    K.bottomLeftCorner(k, r0) = VKW.topRows(r0).transpose();
    red.K[t] = std::move(K);
    Mat F(r, 6);  // (by blocks: the first projection has no old rows, which a comma initializer refuses)
    if (r0 > 0) F.topRows(r0) = red.F[t];
    F.bottomRows(k) = Wn.transpose() * term.F;
    red.F[t] = std::move(F);
    Mat S(6, r);
    if (r0 > 0) S.leftCols(r0) = red.S[t];
    S.rightCols(k) = term.S * Wn;
    red.S[t] = std::move(S);
  }
}

std::vector<cplx> coefficients(const System& sys, const SweepPoint& p) {
  std::vector<cplx> c{1.0};
  c.insert(c.end(), p.z.begin(), p.z.end());
  if (sys.has_mass) c.push_back(-p.omega * p.omega);
  return c;
}

CMat reduced_solution(const Reduced& red, const std::vector<cplx>& c) {
  const auto r = red.K[0].rows();
  CMat A = CMat::Zero(r, r), f = CMat::Zero(r, 6);
  for (std::size_t t = 0; t < c.size(); ++t) A += c[t] * red.K[t].cast<cplx>(), f += c[t] * red.F[t].cast<cplx>();
  return A.partialPivLu().solve(f);
}

CMat direct_solution(const System& sys, const std::vector<cplx>& c) {
  Eigen::SparseMatrix<cplx> K(sys.dofs.n, sys.dofs.n);
  CMat F = CMat::Zero(sys.dofs.n, 6);
  for (std::size_t t = 0; t < c.size(); ++t) {
    K += c[t] * sys.terms[t].K.cast<cplx>();
    F += c[t] * sys.terms[t].F.cast<cplx>();
  }
  Eigen::SparseLU<Eigen::SparseMatrix<cplx>> lu;
  lu.compute(K);
  if (lu.info() != Eigen::Success)
    throw std::runtime_error(fmt::format("frequency sweep: the complex stiffness of {} unknowns is singular: {}",
                                         sys.dofs.n, lu.lastErrorMessage()));
  return lu.solve(F);
}

// Eigen's dense products on one thread while the sweep runs: its blocking depends on the thread count,
// and with it the sums' rounding (the sparse products and the solves are parallel, bitwise the same).
struct DenseProductsSerial {
  int before = Eigen::nbThreads();
  DenseProductsSerial() { Eigen::setNbThreads(1); }
  ~DenseProductsSerial() { Eigen::setNbThreads(before); }
};
}  // namespace

SweepResult sweep(const SplitNetwork& net, const std::vector<SweepPoint>& points, const SweepOptions& opt) {
  const DenseProductsSerial serial;
  const auto t0 = Clock::now();
  for (const auto& p : points)
    if (static_cast<int>(p.z.size()) != net.models)
      throw std::invalid_argument(fmt::format("frequency sweep: a point gives {} binder moduli, the network has {} models",
                                              p.z.size(), net.models));
  SweepResult out;
  const System sys = assemble(net, opt.inertia);
  out.rattlers = sys.dofs.rattlers, out.held = sys.dofs.held, out.dofs = sys.dofs.n;
  out.seconds_assembly = since(t0);
  const std::size_t np = points.size();
  out.C.assign(np, Voigt::Zero());
  out.residual.assign(np, 0.0);
  out.direct.assign(np, false);
  if (np == 0) return out;
  std::vector<double> size(np);  // |z| a point needs: the mean over the models
  for (std::size_t i = 0; i < np; ++i) {
    double s = 0;
    for (const auto& z : points[i].z) s += std::abs(z);
    size[i] = net.models ? s / net.models : 0.0;
  }
  const double lo = *std::min_element(size.begin(), size.end()), hi = *std::max_element(size.begin(), size.end());
  if (net.models > 0 && !(lo > 0))
    throw std::invalid_argument("frequency sweep: a point's binder modulus is zero (a frequency of zero?)");
  std::vector<double> shifts;
  if (net.models == 0 || hi <= lo * 1.0000001) {
    shifts.push_back(net.models ? lo : 0.0);
  } else {
    const int k = std::max(2, static_cast<int>(std::ceil(std::log10(hi / lo) * opt.shifts_per_decade)) + 1);
    for (int j = 0; j < k; ++j) shifts.push_back(lo * std::pow(hi / lo, static_cast<double>(j) / (k - 1)));
  }
  const bool iterative = opt.solver == SweepSolver::Iterative ||
                         (opt.solver == SweepSolver::Auto && sys.dofs.n > kDirectUnknowns);
  out.iterative = iterative;
  const bool par = sys.dofs.n >= opt.parallel_unknowns;  // the products, sums and solves on all threads
  const auto solver = ShiftedSolver::make(iterative ? ShiftedMethod::Iterative : ShiftedMethod::Direct, sys, net.models,
                                          0.1 * opt.tolerance, par);
  Mat V(sys.dofs.n, 0);
  Reduced red;
  // the iterative solves start from the Galerkin solution of A(s) x = b in the basis so far
  const ShiftedSolver::Guess guess = [&](double s, const Mat& b) -> Mat {
    if (V.cols() == 0) return {};
    project(sys, V, red, par);
    Mat A = red.K[0];
    for (int m = 0; m < net.models; ++m) A += s * red.K[static_cast<std::size_t>(1 + m)];
    return V * A.ldlt().solve(V.transpose() * b);
  };
  for (double s : shifts) {
    solver->prepare(s);
    extend(V, solver->pair(guess));
  }
  // A point once within the tolerance keeps its solution; the others are solved again in each larger basis.
  std::vector<Evaluated> ev(np);
  std::vector<bool> done(np, false);
  PointResidual evaluate(sys, net.volume, par);
  auto evaluate_open = [&] {
    project(sys, V, red, par);
    for (std::size_t i = 0; i < np; ++i) {
      if (done[i]) continue;
      const auto c = coefficients(sys, points[i]);
      ev[i] = evaluate.in_basis(c, V, reduced_solution(red, c));
      done[i] = ev[i].residual <= opt.tolerance;
    }
  };
  evaluate_open();
  while (out.enrichments < opt.max_enrichments) {
    std::size_t worst = np;
    for (std::size_t i = 0; i < np; ++i)
      if (!done[i] && (worst == np || !(ev[i].residual <= ev[worst].residual))) worst = i;
    if (worst == np) break;
    ++out.enrichments;
    const double s = net.models ? size[worst] : 0.0;
    const bool near = std::any_of(shifts.begin(), shifts.end(), [&](double x) { return std::abs(x - s) <= 0.1 * s; });
    if (std::abs(solver->shift() - s) > 0.1 * s || (net.models == 0 && solver->shift() != 0)) solver->prepare(s);
    // the preconditioned residuals of the open points this factorisation serves (the worst first, three at most)
    std::vector<Mat> blocks;
    for (std::size_t i = worst, k = 0; k < np && blocks.size() < 3; i = (i + 1) % np, ++k) {
      if (done[i] || std::abs(size[i] - s) > 0.1 * s) continue;
      const auto c = coefficients(sys, points[i]);
      evaluate.in_basis(c, V, reduced_solution(red, c));
      blocks.push_back(solver->solve(Mat(evaluate.residual()), guess));
    }
    if (!near) shifts.push_back(s), blocks.push_back(solver->pair(guess));
    const auto before = V.cols();
    for (const auto& W : blocks) extend(V, W);
    if (V.cols() == before) break;  // nothing new: the basis cannot do better
    evaluate_open();
  }
  for (std::size_t i = 0; i < np; ++i) {
    if (ev[i].residual > opt.tolerance || !std::isfinite(ev[i].residual)) {
      if (iterative)  // a complex factorisation of this size is what the iterative solve is there to avoid
        throw std::runtime_error(fmt::format(
            "frequency sweep: point {} still has a relative residual of {:.3g} (tolerance {:.3g}) after {} enrichments of "
            "the basis ({} vectors, {} unknowns, iterative solves); try more --shifts-per-decade",
            i + 1, ev[i].residual, opt.tolerance, out.enrichments, V.cols(), sys.dofs.n));
      const auto c = coefficients(sys, points[i]);
      const CMat u = direct_solution(sys, c);
      RowMat U(sys.dofs.n, 12);
      U << u.real(), u.imag();
      ev[i] = evaluate(c, U);
      out.direct[i] = true;
      ++out.direct_solves;
    }
    if (!std::isfinite(ev[i].residual) || !ev[i].C.allFinite())
      throw std::runtime_error(fmt::format("frequency sweep: point {} has no finite solution (an ill-conditioned network of "
                                           "{} unknowns)", i + 1, sys.dofs.n));
    out.C[i] = ev[i].C;
    out.residual[i] = ev[i].residual;
  }
  out.basis = static_cast<int>(V.cols());
  const ShiftedStats& st = solver->stats();
  out.factorisations = st.factorisations, out.iterations = st.iterations, out.solves = st.solves;
  out.coarse = st.coarse;
  out.definite_without_initial_stress = st.definite_without_initial_stress;
  out.seconds_factor = st.seconds_factor, out.seconds_solve = st.seconds_solve;
  out.seconds_total = since(t0);
  return out;
}

}  // namespace asbal::freq
