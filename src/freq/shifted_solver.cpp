#include "freq/shifted_solver.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>
#include <fmt/core.h>

#include "freq/coarse_space.hpp"
#include "freq/row_kernels.hpp"

namespace asbal::freq {

namespace {
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
using Sparse = Eigen::SparseMatrix<double>;

Sparse nonzero(Sparse A) {
  A.prune([](Eigen::Index, Eigen::Index, double v) { return v != 0.0; });
  return A;
}

// Each sphere's own block of B (its translations and rotations together), the rest dropped.
Sparse sphere_blocks(const Sparse& B, const Dofs& d) {
  std::vector<int> owner(static_cast<std::size_t>(B.rows()), -1);
  for (std::size_t i = 0; i < d.rot.size(); ++i)
    for (int j = 0; j < 3; ++j) {
      if (d.rot[i] >= 0) owner[static_cast<std::size_t>(d.rot[i] + j)] = static_cast<int>(i);
      if (d.trans[i] >= 0) owner[static_cast<std::size_t>(d.trans[i] + j)] = static_cast<int>(i);
    }
  std::vector<Eigen::Triplet<double>> t;
  for (Eigen::Index k = 0; k < B.outerSize(); ++k)
    for (Sparse::InnerIterator it(B, k); it; ++it)
      if (owner[static_cast<std::size_t>(it.row())] == owner[static_cast<std::size_t>(it.col())])
        t.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  Sparse D(B.rows(), B.cols());
  D.setFromTriplets(t.begin(), t.end());
  return D;
}

// Σ over the rows of X∘Y per column, summed by fixed chunks of rows (the same for any thread count).
Eigen::VectorXd column_dots(const RowMat& X, const RowMat& Y, bool parallel) {
  constexpr Eigen::Index chunk = 2048;
  const Eigen::Index n = X.rows(), chunks = (n + chunk - 1) / chunk;
  Eigen::MatrixXd part(X.cols(), chunks);
#pragma omp parallel for schedule(static) if (parallel)
  for (Eigen::Index b = 0; b < chunks; ++b) {
    const Eigen::Index r0 = b * chunk, m = std::min(n, r0 + chunk) - r0;
    part.col(b) = X.middleRows(r0, m).cwiseProduct(Y.middleRows(r0, m)).colwise().sum().transpose();
  }
  return part.rowwise().sum();
}

// Y = X + Z diag(a), row by row in parallel (Y may be X or Z: each element is read before it is written).
void add_scaled(RowMat& Y, const RowMat& X, const RowMat& Z, const Eigen::VectorXd& a, bool parallel) {
  Y.resize(X.rows(), X.cols());
#pragma omp parallel for schedule(static) if (parallel)
  for (Eigen::Index i = 0; i < X.rows(); ++i) Y.row(i) = X.row(i) + Z.row(i).cwiseProduct(a.transpose());
}

class DirectSolver final : public ShiftedSolver {
 public:
  DirectSolver(const System& sys, int models) : ShiftedSolver(sys, models) { chol_.cholmod().print = 0; }
  void prepare(double s) override {
    const auto t0 = Clock::now();
    Sparse A = sys_.terms[0].K + s * bsum_;
    if (without_geometric_) A -= sys_.geometric;
    if (!analysed_) chol_.analyzePattern(A), analysed_ = true;
    chol_.factorize(A);
    if (chol_.info() != Eigen::Success && !without_geometric_ && sys_.geometric.nonZeros() > 0) {
      without_geometric_ = stats_.definite_without_initial_stress = true;
      A -= sys_.geometric;
      chol_.factorize(A);
    }
    if (chol_.info() != Eigen::Success) not_definite(s);
    shift_ = s;
    ++stats_.factorisations;
    stats_.seconds_factor += since(t0);
  }
  Mat solve(const Mat& rhs, const Guess&) override {
    const auto t0 = Clock::now();
    Mat x = chol_.solve(rhs);
    stats_.solves += static_cast<int>(rhs.cols());
    stats_.seconds_solve += since(t0);
    return x;
  }

 private:
  Eigen::CholmodSupernodalLLT<Sparse, Eigen::Lower> chol_;
  bool analysed_ = false;
};

class IterativeSolver final : public ShiftedSolver {
 public:
  IterativeSolver(const System& sys, int models, double tolerance, bool parallel)
      : ShiftedSolver(sys, models), tol_(tolerance), par_(parallel),
        blocks_(sphere_blocks(bsum_, sys.dofs)), agg_(nonzero(sys.terms[0].K - sys.geometric)) {
    const CoarseSpace cs = rigid_aggregates(sys.dofs, sys.edges, sys.stiff, kAggregate);
    stats_.coarse = static_cast<int>(cs.P.cols());
    P_ = cs.P, Pt_ = cs.P.transpose();
    K0P_ = sys.terms[0].K * cs.P, BP_ = bsum_ * cs.P, GP_ = sys.geometric * cs.P;
    coarse_.cholmod().print = 0;
  }
  void prepare(double s) override {
    const auto t0 = Clock::now();
    shift_ = s;
    build();
    if (coarse_.info() != Eigen::Success && !without_geometric_ && sys_.geometric.nonZeros() > 0) {
      without_geometric_ = stats_.definite_without_initial_stress = true;
      build();
    }
    if (coarse_.info() != Eigen::Success) not_definite(s);
    const Sparse P = agg_ + s * blocks_;
    if (!analysed_) ldlt_.analyzePattern(P), analysed_ = true;
    ldlt_.factorize(P);
    if (ldlt_.info() != Eigen::Success) not_definite(s);
    factor_ = LdltFactor::of(ldlt_);
    ++stats_.factorisations;
    stats_.seconds_factor += since(t0);
  }
  Mat solve(const Mat& rhs, const Guess& guess) override {
    const auto t0 = Clock::now();
    Mat x = guess ? guess(shift_, rhs) : Mat();
    if (x.rows() != rhs.rows() || x.cols() != rhs.cols()) x = Mat::Zero(rhs.rows(), rhs.cols());
    Mat out;
    while (!cg(rhs, x, out)) {  // negative curvature: indefinite with the initial-stress term
      if (without_geometric_ || sys_.geometric.nonZeros() == 0) not_definite(shift_);
      without_geometric_ = stats_.definite_without_initial_stress = true;
      build();
      if (coarse_.info() != Eigen::Success) not_definite(shift_);
    }
    stats_.solves += static_cast<int>(rhs.cols());
    stats_.seconds_solve += since(t0);
    return out;
  }

 private:
  // A(s), and the coarse level's A P and Pᵀ A P (factored) at the shift
  void build() {
    Sparse A = sys_.terms[0].K + shift_ * bsum_;
    Sparse AP = K0P_ + shift_ * BP_;
    if (without_geometric_) A -= sys_.geometric, AP -= GP_;
    A_ = nonzero(std::move(A));
    AP_ = AP, APt_ = AP.transpose();
    const Sparse Ac = Sparse(P_.transpose() * AP);
    if (!coarse_analysed_) coarse_.analyzePattern(Ac), coarse_analysed_ = true;
    coarse_.factorize(Ac);
  }
  RowMat coarse_solve(const RowMat& y) { return coarse_.solve(Mat(y)); }
  // The two-level preconditioner (balancing Neumann–Neumann): with Q = P Ac⁻¹ Pᵀ,
  // z = (I − Q A) M⁻¹ (I − A Q) r + Q r, M = K_agg + s blockdiag(Σ B). Z must not be R; the n × k
  // work is kept from call to call (fresh pages cost more than the arithmetic at 10⁵ spheres).
  void precondition(const RowMat& R, RowMat& Z) {
    const Eigen::VectorXd one = Eigen::VectorXd::Ones(R.cols());
    multiply(Pt_, R, coarse_rhs_, par_);
    const RowMat c1 = coarse_solve(coarse_rhs_);
    multiply(AP_, c1, work_, par_);
    add_scaled(Z, R, work_, -one, par_);
    factor_.solve(Z, par_);
    multiply(APt_, Z, coarse_rhs_, par_);
    multiply(P_, RowMat(c1 - coarse_solve(coarse_rhs_)), work_, par_);
    add_scaled(Z, Z, work_, one, par_);
  }
  // Conjugate gradients on every column at once; false at a direction of non-positive curvature.
  bool cg(const Mat& rhs, const Mat& x0, Mat& out) {
    const Eigen::Index k = rhs.cols();
    RowMat X = x0, B = rhs, R, Q;
    multiply(A_, X, Q, par_);
    add_scaled(R, B, Q, Eigen::VectorXd::Constant(k, -1.0), par_);
    const Eigen::VectorXd bnorm = column_dots(B, B, par_).cwiseSqrt();
    std::vector<bool> active(static_cast<std::size_t>(k));
    auto update_active = [&] {
      const Eigen::VectorXd rn = column_dots(R, R, par_).cwiseSqrt();
      bool any = false;
      for (Eigen::Index c = 0; c < k; ++c) {
        active[static_cast<std::size_t>(c)] = rn(c) > tol_ * bnorm(c);
        any = any || active[static_cast<std::size_t>(c)];
      }
      return any;
    };
    RowMat Z;
    precondition(R, Z);
    RowMat P = Z;
    Eigen::VectorXd rz = column_dots(R, Z, par_);
    for (int it = 0; it < kMaxIterations && update_active(); ++it) {
      for (Eigen::Index c = 0; c < k; ++c)
        if (!active[static_cast<std::size_t>(c)]) P.col(c).setZero();
      multiply(A_, P, Q, par_);
      ++stats_.iterations;
      const Eigen::VectorXd pq = column_dots(P, Q, par_);
      Eigen::VectorXd alpha = Eigen::VectorXd::Zero(k);
      for (Eigen::Index c = 0; c < k; ++c) {
        if (!active[static_cast<std::size_t>(c)]) continue;
        if (!(pq(c) > 0)) return false;
        alpha(c) = rz(c) / pq(c);
      }
      add_scaled(X, X, P, alpha, par_);  // element by element: in place
      add_scaled(R, R, Q, -alpha, par_);
      precondition(R, Z);
      const Eigen::VectorXd rz1 = column_dots(R, Z, par_);
      Eigen::VectorXd beta = Eigen::VectorXd::Zero(k);
      for (Eigen::Index c = 0; c < k; ++c)
        if (active[static_cast<std::size_t>(c)] && rz(c) != 0) beta(c) = rz1(c) / rz(c);
      add_scaled(P, Z, P, beta, par_);
      rz = rz1;
    }
    out = X;
    return true;
  }

  static constexpr int kMaxIterations = 5000;  // the outer residual check judges what it reaches
  static constexpr int kAggregate = 64;         // spheres an aggregate of the coarse level grows to
  double tol_;
  bool par_;  // the products, sums and triangular solves on all threads
  Sparse blocks_, agg_;
  RowSparse A_;
  RowSparse P_, Pt_, AP_, APt_;
  Sparse K0P_, BP_, GP_;
  Eigen::CholmodSupernodalLLT<Sparse, Eigen::Lower> coarse_;
  bool coarse_analysed_ = false;
  Eigen::SimplicialLDLT<Sparse, Eigen::Lower> ldlt_;
  LdltFactor factor_;  // ldlt_'s, for the solves of a block of columns at once
  RowMat work_, coarse_rhs_;  // the preconditioner's
  bool analysed_ = false;
};
}  // namespace

ShiftedSolver::ShiftedSolver(const System& sys, int models) : sys_(sys), models_(models) {
  const int n = sys.dofs.n;
  bsum_ = Sparse(n, n);
  fsum_ = Mat::Zero(n, 6);
  for (int m = 0; m < models; ++m) {
    bsum_ += sys.terms[static_cast<std::size_t>(1 + m)].K;
    fsum_ += sys.terms[static_cast<std::size_t>(1 + m)].F;
  }
}

void ShiftedSolver::not_definite(double s) const {
  throw std::runtime_error(fmt::format(
      "frequency sweep: the stiffness K_agg + {:.3g} B of {} unknowns is not positive definite (a pre-stressed network "
      "whose initial-stress term outweighs its contacts, or a mechanism the regularisation cannot hold)",
      s, sys_.dofs.n));
}

ShiftedSolver::Mat ShiftedSolver::pair(const Guess& guess) {
  const Mat u = solve(sys_.terms[0].F + shift_ * fsum_, guess);
  Mat out(sys_.dofs.n, 12);
  out << u, solve(fsum_ - bsum_ * u, guess);
  return out;
}

std::unique_ptr<ShiftedSolver> ShiftedSolver::make(ShiftedMethod m, const System& sys, int models, double tolerance,
                                                   bool parallel) {
  if (m == ShiftedMethod::Direct) return std::make_unique<DirectSolver>(sys, models);
  return std::make_unique<IterativeSolver>(sys, models, tolerance, parallel);
}

}  // namespace asbal::freq
