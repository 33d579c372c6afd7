// The specimen's linear system with the binder's frequency dependence factored out:
//   K(ω) = K_agg + Σ_m z_m B_m − ω² M,   f(ω) = f_agg + Σ_m z_m f_m,   z_m = E*_m(ω a_T),
// K_agg, B_m real symmetric (aggregate springs and initial stress; binder bridges per unit of binder
// model m), M the masses and moments of inertia; the stress σ̂ V = Σ_t c_t (C_t ε̂ + S_t q̂) with the
// same coefficients c = (1, z_1 … z_M, −ω²). Built from the engine's linearisation (dem/linearisation.hpp).
#pragma once

#include <vector>

#include <Eigen/Sparse>

#include "dem/linearisation.hpp"
#include "freq/dofs.hpp"
#include "freq/linear_network.hpp"

namespace asbal::freq {

struct SplitContact {
  int a = 0, b = 0;
  dem::Vec3 n = dem::Vec3::UnitZ(), branch = dem::Vec3::Zero();
  double Ra = 0, Rb = 0;
  double kn0 = 0, kt0 = 0;    // aggregate part
  double kg = 0;              // initial-stress term −fn/|branch|
  double gn = 0, gt = 0;      // binder part: gn z_mn normal, gt z_mt tangential
  int mn = -1, mt = -1;
};

struct SplitNetwork {
  int particles = 0;
  double volume = 0;
  int models = 0;             // binder models
  std::vector<SplitContact> contacts;
  std::vector<double> mass, inertia;  // per particle (the inertia term)
};

// From the engine's linearisation; throws std::invalid_argument when it has no split (a law other
// than the built-in one, or the asbal1995 binder integration). initial_stress: keep the kg term.
SplitNetwork split_network(const dem::Linearisation& lin, bool initial_stress = true);

// The network at one set of binder moduli z (size models), for the direct solve (linear_response).
Network network_at(const SplitNetwork& net, const std::vector<cplx>& z);

// The assembled terms t = 0 (aggregate), 1..M (binder models), M + 1 (mass, when asked), each with
// the mechanism regularisation of linear_network.hpp (1e-10 of the term's mean diagonal).
struct Term {
  Eigen::SparseMatrix<double> K;
  Eigen::Matrix<double, Eigen::Dynamic, 6> F;   // load of the six unit strains
  Eigen::Matrix<double, 6, Eigen::Dynamic> S;   // stress × V of the unknowns
  Eigen::Matrix<double, 6, 6> C;                // stress × V of the unit strains
};
struct System {
  Dofs dofs;
  std::vector<Term> terms;
  bool has_mass = false;
  Eigen::SparseMatrix<double> geometric;  // the initial-stress part of terms[0].K (indefinite)
  std::vector<Edge> edges;                // the contacts with stiffness (the coarse level's aggregates)
  std::vector<char> stiff;                // per edge: carries an aggregate spring (Type I)
};
System assemble(const SplitNetwork& net, bool mass);

}  // namespace asbal::freq
