// The iterative solves' row kernels (freq/row_kernels.hpp) against Eigen's own product and LDLᵀ solve,
// at the widths with a kernel of their own and at others, on one thread and on two.
#include <random>

#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>
#include <omp.h>

#include "freq/row_kernels.hpp"

using namespace asbal;

namespace {
// A random symmetric positive definite matrix of a sparse graph (diagonally dominant).
Eigen::SparseMatrix<double> spd(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> diag(static_cast<std::size_t>(n), 1.0);
  for (int e = 0; e < 6 * n; ++e) {
    const int i = pick(rng), j = pick(rng);
    if (i == j) continue;
    const double v = u(rng);
    t.emplace_back(i, j, v), t.emplace_back(j, i, v);
    diag[static_cast<std::size_t>(i)] += std::abs(v), diag[static_cast<std::size_t>(j)] += std::abs(v);
  }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, diag[static_cast<std::size_t>(i)]);
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

freq::RowMat random_block(int n, int k, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  freq::RowMat X(n, k);
  for (int i = 0; i < n; ++i)
    for (int c = 0; c < k; ++c) X(i, c) = u(rng);
  return X;
}

double relative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }
}  // namespace

TEST(RowKernels, ProductEqualsEigensAtEveryWidth) {
  const auto A = spd(500, 1);
  const freq::RowSparse Ar = A;
  for (int k : {1, 2, 3, 4, 5, 6, 7, 12, 13}) {
    const auto X = random_block(500, k, 10 + k);
    const Eigen::MatrixXd want = A * Eigen::MatrixXd(X);
    freq::RowMat Y, Ys;
    freq::multiply(Ar, X, Y, false);
    freq::multiply_symmetric(A, X, Ys, true);
    EXPECT_LT(relative(Y, want), 1e-15) << k;
    EXPECT_LT(relative(Ys, want), 1e-15) << k;
  }
}

TEST(RowKernels, LdltSolveEqualsEigensAndIsTheSameOnOneAndTwoThreads) {
  const auto A = spd(400, 2);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt(A);
  ASSERT_EQ(ldlt.info(), Eigen::Success);
  auto f = freq::LdltFactor::of(ldlt);
  const int before = omp_get_max_threads();
  for (int k : {1, 3, 5, 6, 12, 13}) {
    const auto B = random_block(400, k, 20 + k);
    const Eigen::MatrixXd want = ldlt.solve(Eigen::MatrixXd(B));
    freq::RowMat one = B, two = B;
    omp_set_num_threads(1);
    f.solve(one, true);
    omp_set_num_threads(2);
    f.solve(two, true);
    EXPECT_LT(relative(one, want), 1e-13) << k;
    EXPECT_LT((A * Eigen::MatrixXd(one) - Eigen::MatrixXd(B)).norm() / B.norm(), 1e-13) << k;
    EXPECT_TRUE(one == two) << k;
  }
  omp_set_num_threads(before);
}
