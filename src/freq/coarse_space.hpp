// The coarse level of the iterative shift solves (freq/shifted_solver.hpp): aggregates of neighbouring
// spheres and their rigid-body motions. The block-diagonal-binder preconditioner holds the aggregate
// springs and each sphere's own binder block; what it leaves to the iterations are the long waves of the
// binder network, in which neighbouring spheres move nearly as one body. Each aggregate (spheres grown
// breadth-first over the contacts to about `target`, whole Type I clusters kept in one) gives six
// columns of the prolongation P: its translation t and rotation θ, a sphere at r from the aggregate's
// centre moving u = t + θ × r, turning θ (the centres unwrapped along the branches).
#pragma once

#include <vector>

#include <Eigen/Sparse>

#include "freq/dofs.hpp"

namespace asbal::freq {

struct CoarseSpace {
  Eigen::SparseMatrix<double> P;  // unknowns × coarse unknowns (the columns no unknown moves left out)
  int aggregates = 0;
  std::vector<int> of;            // aggregate of each sphere, −1: not an unknown
};

// edges: the contacts with stiffness; stiff: per edge, an aggregate spring (Type I); target: spheres
// an aggregate grows to (aggregates below a third of it join a neighbour).
CoarseSpace rigid_aggregates(const Dofs& dofs, const std::vector<Edge>& edges, const std::vector<char>& stiff, int target);

}  // namespace asbal::freq
