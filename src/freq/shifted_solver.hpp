// The real shifted systems A(s) x = b, A(s) = K_agg + s Σ_m B_m, of the reduced-basis sweep
// (docs/frequency-domain.md §3), solved one of two ways:
//   Direct    — CHOLMOD's supernodal Cholesky of A(s) (fill grows as n^{4/3}: 0.7 GB at 6·10⁴ unknowns);
//   Iterative — conjugate gradients on all right-hand sides at once (one pass over A per iteration),
//               preconditioned by P(s) = K_agg + s · blockdiag(Σ_m B_m): the aggregate springs exactly
//               (the stiff part at a small binder modulus) and each sphere's own 6×6 block of the
//               binder, factored by a simplicial LDLᵀ (the Type I network is sparse: little fill), with
//               a coarse level of the aggregates' rigid motions (freq/coarse_space.hpp, its Pᵀ A P
//               factored by CHOLMOD) against the long waves, the two combined as balancing
//               Neumann–Neumann; memory linear in n; started from the caller's guess (the reduced basis).
// With the initial-stress term A(s) may be indefinite: the shift is then solved without that term
// from then on (definite_without_initial_stress), as the factorisation does.
#pragma once

#include <functional>
#include <memory>

#include <Eigen/Dense>

#include "freq/split_network.hpp"

namespace asbal::freq {

enum class ShiftedMethod { Direct, Iterative };

struct ShiftedStats {
  int factorisations = 0;      // shifts prepared (factorised, or preconditioned)
  long iterations = 0;         // conjugate-gradient iterations (iterative), summed over the solves
  int solves = 0;              // right-hand sides solved
  int coarse = 0;              // unknowns of the coarse level (iterative)
  bool definite_without_initial_stress = false;
  double seconds_factor = 0, seconds_solve = 0;
};

class ShiftedSolver {
 public:
  using Mat = Eigen::MatrixXd;
  // guess(A-shift, rhs): a starting solution (iterative only; may be empty for none).
  using Guess = std::function<Mat(double, const Mat&)>;
  // tolerance: the relative residual of each column the iterative solve stops at; parallel: its products,
  // sums and solves on all threads (bitwise the same for any count).
  static std::unique_ptr<ShiftedSolver> make(ShiftedMethod m, const System& sys, int models, double tolerance,
                                             bool parallel);
  virtual ~ShiftedSolver() = default;
  double shift() const { return shift_; }
  const ShiftedStats& stats() const { return stats_; }
  // Throws std::runtime_error when A(s) (without the initial-stress term too) is not positive definite.
  virtual void prepare(double s) = 0;
  virtual Mat solve(const Mat& rhs, const Guess& guess = {}) = 0;
  // u(s) and du/ds for the six unit strains at the prepared shift (12 columns).
  Mat pair(const Guess& guess = {});

 protected:
  ShiftedSolver(const System& sys, int models);
  [[noreturn]] void not_definite(double s) const;
  const System& sys_;
  int models_;
  Eigen::SparseMatrix<double> bsum_;
  Mat fsum_;  // Σ_m F_m
  double shift_ = -1;
  bool without_geometric_ = false;
  ShiftedStats stats_;
};

}  // namespace asbal::freq
