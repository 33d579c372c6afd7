#include "freq/point_residual.hpp"

#include <algorithm>
#include <cmath>

namespace asbal::freq {

namespace {
using Index = Eigen::Index;
constexpr Index kChunk = 2048;  // rows a task: fixed, so that the sums do not follow the thread count
}  // namespace

Evaluated PointResidual::operator()(const std::vector<cplx>& c, const RowMat& U) {
  const Index n = sys_.dofs.n;
  R_.setZero(n, 12), F_.setZero(n, 12);
  Evaluated e;
  e.C.setZero();
  for (std::size_t t = 0; t < sys_.terms.size(); ++t) {
    const Term& term = sys_.terms[t];
    multiply_symmetric(term.K, U, KU_, par_);  // K U, real and imaginary parts in one pass over K
    const double cr = c[t].real(), ci = c[t].imag();
#pragma omp parallel for schedule(static) if (par_)
    for (Index i = 0; i < n; ++i)
      for (Index s = 0; s < 6; ++s) {
        const double kr = KU_(i, s), ki = KU_(i, 6 + s), f = term.F(i, s);
        R_(i, s) += cr * kr - ci * ki, R_(i, 6 + s) += cr * ki + ci * kr;
        F_(i, s) += cr * f, F_(i, 6 + s) += ci * f;
      }
    const Mat SU = term.S * U;
    e.C += c[t] * (term.C.cast<cplx>() + SU.leftCols(6).cast<cplx>() + cplx(0, 1) * SU.rightCols(6).cast<cplx>());
  }
  R_ -= F_;
  e.C /= volume_;
  double r2[6] = {}, f2[6] = {};
  for (Index i = 0; i < n; ++i)
    for (Index s = 0; s < 6; ++s) {
      r2[s] += R_(i, s) * R_(i, s) + R_(i, 6 + s) * R_(i, 6 + s);
      f2[s] += F_(i, s) * F_(i, s) + F_(i, 6 + s) * F_(i, 6 + s);
    }
  const double fmax = std::sqrt(*std::max_element(f2, f2 + 6));
  for (int s = 0; s < 6; ++s)
    e.residual = std::max(e.residual, std::sqrt(r2[s]) / std::max(std::sqrt(f2[s]), 1e-14 * fmax + 1e-300));
  return e;
}

Evaluated PointResidual::in_basis(const std::vector<cplx>& c, const Mat& V, const CMat& y) {
  const Index n = V.rows(), chunks = (n + kChunk - 1) / kChunk;
  Mat Y(y.rows(), 12);
  Y << y.real(), y.imag();
  U_.resize(n, 12);
#pragma omp parallel for schedule(static) if (par_)
  for (Index b = 0; b < chunks; ++b) {
    const Index r0 = b * kChunk, m = std::min(n, r0 + kChunk) - r0;
    U_.middleRows(r0, m).noalias() = V.middleRows(r0, m) * Y;
  }
  return (*this)(c, U_);
}

}  // namespace asbal::freq
