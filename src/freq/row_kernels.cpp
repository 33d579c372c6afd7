#include "freq/row_kernels.hpp"

#include <algorithm>
#include <stdexcept>

#include <omp.h>

#include "dem/vector_clones.hpp"

namespace asbal::freq {

namespace {
using Index = Eigen::Index;

// K > 0: the width known at compile time (the vector units take a row's columns at once); 0: k.
template <int K>
ASBAL_LANE_CLONES void product_rows(const int* outer, const int* inner, const double* val, Index r0, Index r1,
                                    const double* X, double* Y, Index k) {
  const Index w = K > 0 ? K : k;
  for (Index i = r0; i < r1; ++i) {
    double acc[K > 0 ? K : 1];
    double* y = Y + i * w;
    if constexpr (K > 0) {
      for (Index c = 0; c < K; ++c) acc[c] = 0;
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const double v = val[p];
        const double* x = X + static_cast<Index>(inner[p]) * K;
        for (Index c = 0; c < K; ++c) acc[c] += v * x[c];
      }
      for (Index c = 0; c < K; ++c) y[c] = acc[c];
    } else {
      for (Index c = 0; c < w; ++c) y[c] = 0;
      for (int p = outer[i]; p < outer[i + 1]; ++p) {
        const double v = val[p];
        const double* x = X + static_cast<Index>(inner[p]) * w;
        for (Index c = 0; c < w; ++c) y[c] += v * x[c];
      }
    }
  }
}

// L D Lᵀ y = b in place for a block of width W (0: w) stored row by row, already permuted.
template <int W>
ASBAL_LANE_CLONES void ldlt_rows(const int* Lp, const int* Li, const double* Lx, const double* inverse_d, Index n,
                                 double* y, Index w) {
  const Index m = W > 0 ? W : w;
  for (Index j = 0; j < n; ++j) {
    const double* yj = y + j * m;
    for (int p = Lp[j]; p < Lp[j + 1]; ++p) {
      double* yi = y + static_cast<Index>(Li[p]) * m;
      const double v = Lx[p];
      for (Index c = 0; c < m; ++c) yi[c] -= v * yj[c];
    }
  }
  for (Index j = 0; j < n; ++j)
    for (Index c = 0; c < m; ++c) y[j * m + c] *= inverse_d[j];
  for (Index j = n - 1; j >= 0; --j) {
    double* yj = y + j * m;
    for (int p = Lp[j]; p < Lp[j + 1]; ++p) {
      const double* yi = y + static_cast<Index>(Li[p]) * m;
      const double v = Lx[p];
      for (Index c = 0; c < m; ++c) yj[c] -= v * yi[c];
    }
  }
}

using ProductFn = void (*)(const int*, const int*, const double*, Index, Index, const double*, double*, Index);
using LdltFn = void (*)(const int*, const int*, const double*, const double*, Index, double*, Index);
template <template <int> class Pick>
auto by_width(Index k) {
  switch (k) {
    case 1: return Pick<1>::fn;
    case 2: return Pick<2>::fn;
    case 3: return Pick<3>::fn;
    case 4: return Pick<4>::fn;
    case 6: return Pick<6>::fn;
    case 12: return Pick<12>::fn;
    default: return Pick<0>::fn;
  }
}
template <int K>
struct PickProduct {
  static constexpr ProductFn fn = &product_rows<K>;
};
template <int W>
struct PickLdlt {
  static constexpr LdltFn fn = &ldlt_rows<W>;
};

void product(Index n, const int* outer, const int* inner, const double* val, const RowMat& X, RowMat& Y, bool parallel) {
  const Index k = X.cols();
  Y.resize(n, k);
  const ProductFn f = by_width<PickProduct>(k);
  constexpr Index chunk = 256;  // rows a task
  const Index chunks = (n + chunk - 1) / chunk;
#pragma omp parallel for schedule(static) if (parallel)
  for (Index b = 0; b < chunks; ++b) f(outer, inner, val, b * chunk, std::min(n, (b + 1) * chunk), X.data(), Y.data(), k);
}
}  // namespace

void multiply(const RowSparse& A, const RowMat& X, RowMat& Y, bool parallel) {
  if (!A.isCompressed()) {
    RowSparse C = A;
    C.makeCompressed();
    return multiply(C, X, Y, parallel);
  }
  product(A.rows(), A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), X, Y, parallel);
}

void multiply_symmetric(const Eigen::SparseMatrix<double>& K, const RowMat& X, RowMat& Y, bool parallel) {
  if (!K.isCompressed()) {
    Eigen::SparseMatrix<double> C = K;
    C.makeCompressed();
    return multiply_symmetric(C, X, Y, parallel);
  }
  product(K.cols(), K.outerIndexPtr(), K.innerIndexPtr(), K.valuePtr(), X, Y, parallel);
}

LdltFactor LdltFactor::of(const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower>& f) {
  LdltFactor out;
  out.L = &f.matrixL().nestedExpression();
  if (!out.L->isCompressed()) throw std::logic_error("LdltFactor: the factor is not compressed");
  out.inverse_d = f.vectorD().cwiseInverse();
  const auto n = static_cast<int>(out.inverse_d.size());
  out.perm = f.permutationP().size() ? Eigen::VectorXi(f.permutationP().indices()) : Eigen::VectorXi::LinSpaced(n, 0, n - 1);
  return out;
}

void LdltFactor::solve(RowMat& B, bool parallel) {
  const Index n = B.rows(), k = B.cols();
  const int groups = parallel ? static_cast<int>(std::min<Index>(omp_get_max_threads(), k)) : 1;
  if (static_cast<int>(work_.size()) < groups) work_.resize(static_cast<std::size_t>(groups));
#pragma omp parallel for schedule(static, 1) num_threads(groups) if (groups > 1)
  for (int g = 0; g < groups; ++g) {
    const Index c0 = k * g / groups, w = k * (g + 1) / groups - c0;
    std::vector<double>& y = work_[static_cast<std::size_t>(g)];
    y.resize(static_cast<std::size_t>(n * w));
    for (Index i = 0; i < n; ++i)
      for (Index c = 0; c < w; ++c) y[static_cast<std::size_t>(perm[i] * w + c)] = B(i, c0 + c);
    by_width<PickLdlt>(w)(L->outerIndexPtr(), L->innerIndexPtr(), L->valuePtr(), inverse_d.data(), n, y.data(), w);
    for (Index i = 0; i < n; ++i)
      for (Index c = 0; c < w; ++c) B(i, c0 + c) = y[static_cast<std::size_t>(perm[i] * w + c)];
  }
}

}  // namespace asbal::freq
