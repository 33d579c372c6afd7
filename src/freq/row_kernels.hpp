// The iterative shift solves' two inner loops over blocks of k right-hand sides stored row by row
// (n × k, row-major): the sparse product and the LDLᵀ triangular solves, each column's sums in the
// same order whatever k, the columns' grouping or the thread count, and rounded alike in every
// vector clone (row_kernels.cpp is built without fused multiply-adds).
#pragma once

#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

namespace asbal::freq {

using RowSparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// Y = A X, rows on all threads when parallel.
void multiply(const RowSparse& A, const RowMat& X, RowMat& Y, bool parallel);
// Y = K X for a symmetric K kept by columns (compressed), each column taken as the row it equals.
void multiply_symmetric(const Eigen::SparseMatrix<double>& K, const RowMat& X, RowMat& Y, bool parallel);

// A factor P A Pᵀ = L D Lᵀ (L unit lower, its strict part column by column), as Eigen's SimplicialLDLT
// keeps it; solve() overwrites B with A⁻¹ B, the columns in groups on all threads when parallel.
// L is the factorisation's own: valid while it is, until its next factorize().
struct LdltFactor {
  const Eigen::SparseMatrix<double>* L = nullptr;  // strictly lower, column-major, compressed
  Eigen::VectorXd inverse_d;                       // 1 / D
  Eigen::VectorXi perm;            // (P b)[perm[i]] = b[i]
  static LdltFactor of(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>& f);
  void solve(RowMat& B, bool parallel);

 private:
  std::vector<std::vector<double>> work_;  // a group of columns each, kept from call to call
};

}  // namespace asbal::freq
