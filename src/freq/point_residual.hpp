// A sweep point's stress and relative residual for unknowns U, kept as [real | imaginary] blocks of
// 12 columns row by row (no complex n × 6 temporaries; the n × 12 work is kept from point to point).
#pragma once

#include <vector>

#include "freq/row_kernels.hpp"
#include "freq/split_network.hpp"

namespace asbal::freq {

struct Evaluated {
  Voigt C;              // σ̂ = C ε̂
  double residual = 0;  // ‖K(c) U − f(c)‖ / ‖f(c)‖, the largest of the six strains
};

class PointResidual {
 public:
  using Mat = Eigen::MatrixXd;
  using CMat = Eigen::MatrixXcd;
  // parallel: the products and row loops on all threads (bitwise the same for any count)
  PointResidual(const System& sys, double volume, bool parallel) : sys_(sys), volume_(volume), par_(parallel) {}
  // c: the terms' coefficients (1, z_1 … z_M, −ω²); U = [Re | Im] of the unknowns, n × 12
  Evaluated operator()(const std::vector<cplx>& c, const RowMat& U);
  // the same for U = V y (y: r × 6)
  Evaluated in_basis(const std::vector<cplx>& c, const Mat& V, const CMat& y);
  // after a call: K(c) U − f(c) as [Re | Im], n × 12
  const RowMat& residual() const { return R_; }

 private:
  const System& sys_;
  double volume_;
  bool par_;
  RowMat U_, KU_, R_, F_;
};

}  // namespace asbal::freq
