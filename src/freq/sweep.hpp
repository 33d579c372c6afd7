// The linear response at many frequencies (and temperatures) at once, by a reduced basis built from
// real factorisations (docs/frequency-domain.md §3). With K(z) = K_agg + Σ_m z_m B_m (− ω² M):
//   1. real shifts s_j > 0, log-spaced over the |z| the points need; each A_j = K_agg + s_j Σ B_m is
//      symmetric positive definite and factored by CHOLMOD (supernodal, in the BLAS), or, for large
//      networks, solved by preconditioned conjugate gradients (freq/shifted_solver.hpp);
//   2. the six unit-strain solutions u(s_j) and their derivatives du/ds at each shift, orthonormalised
//      into a real basis V;
//   3. every point solved in the span of V (Galerkin: Vᵀ K(z) V y = Vᵀ f(z), dense, small), its
//      residual ‖K(z) V y − f(z)‖/‖f(z)‖ checked;
//   4. where it is above the tolerance, the basis enriched at that point (a shift at |z|, and the
//      preconditioned residual A⁻¹ r), and as a last resort the point solved directly (complex LU).
#pragma once

#include <vector>

#include "freq/split_network.hpp"

namespace asbal::freq {

struct SweepPoint {
  double omega = 0;            // rad per time unit (the inertia term)
  std::vector<cplx> z;         // E*_m at the point, one per binder model
};

// Direct: CHOLMOD factorisations of the real shifts; Iterative: preconditioned conjugate gradients
// (memory linear in n, freq/shifted_solver.hpp), no complex direct fallback; Auto: direct up to
// 20,000 unknowns.
enum class SweepSolver { Auto, Direct, Iterative };

struct SweepOptions {
  double tolerance = 1e-6;     // relative residual each point must reach
  double shifts_per_decade = 0.75;
  int max_enrichments = 12;
  bool inertia = false;        // − ω² M
  SweepSolver solver = SweepSolver::Auto;
  // iterative: from this many unknowns on, the products and solves run on all threads (below, starting
  // the threads costs more than they save); bitwise the same results for any thread count
  int parallel_unknowns = 20000;
};

struct SweepResult {
  std::vector<Voigt> C;        // σ̂ = C ε̂ at each point
  std::vector<double> residual;
  std::vector<bool> direct;    // solved by the direct fallback
  int rattlers = 0, held = 0, dofs = 0;
  int basis = 0, factorisations = 0, enrichments = 0, direct_solves = 0;
  bool iterative = false;      // the shifts solved by conjugate gradients (factorisations: preconditioners built)
  long iterations = 0;         // conjugate-gradient iterations, all right-hand sides at once
  int solves = 0;              // real right-hand sides solved
  int coarse = 0;              // unknowns of the iterative solves' coarse level
  bool definite_without_initial_stress = false;  // the shifts were factored without the initial-stress term
  double seconds_assembly = 0, seconds_factor = 0, seconds_solve = 0, seconds_total = 0;
};

// Throws std::runtime_error naming what is wrong for a network that has lost its skeleton (see
// number_dofs), a shifted matrix that is not positive definite (an unstable pre-stressed network) or
// a point no solve resolves.
SweepResult sweep(const SplitNetwork& net, const std::vector<SweepPoint>& points, const SweepOptions& opt = {});

}  // namespace asbal::freq
