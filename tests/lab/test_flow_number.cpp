// Francken's model and the flow number: a series made with known constants gives them back and the
// cycle where d²εp/dN² = 0, solved independently by Newton's method; no tertiary flow, no flow number.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "lab/flow_number.hpp"

using namespace asbal::lab;

TEST(FlowNumber, FranckenSeriesGivesBackItsConstantsAndItsFlowNumber) {
  const Francken made{2e-3, 0.35, 1e-4, 1.5e-3};
  std::vector<double> N, e;
  for (double n = 1; n <= 4000; n *= 1.05) N.push_back(std::round(n)), e.push_back(made.strain(std::round(n)));
  const auto r = flow_number(N, e);
  ASSERT_TRUE(r.flow_number.has_value());
  // Newton on A B (B − 1) N^(B − 2) + C D² e^(D N) = 0 from N = 1000.
  double n = 1000;
  for (int i = 0; i < 100; ++i) {
    const double g = made.A * made.B * (made.B - 1) * std::pow(n, made.B - 2) + made.C * made.D * made.D * std::exp(made.D * n);
    const double dg = made.A * made.B * (made.B - 1) * (made.B - 2) * std::pow(n, made.B - 3) +
                      made.C * std::pow(made.D, 3) * std::exp(made.D * n);
    n -= g / dg;
  }
  EXPECT_NEAR(*r.flow_number / n, 1.0, 1e-3) << *r.flow_number << " vs " << n;
  EXPECT_LT(r.rms, 1e-6 * made.strain(4000));
  EXPECT_NEAR(r.fit.B, made.B, 1e-3);
}

TEST(FlowNumber, PrimaryAndSecondaryOnlyHasNoFlowNumber) {
  std::vector<double> N, e;
  for (double n = 1; n <= 2000; n *= 1.1) N.push_back(n), e.push_back(3e-3 * std::pow(n, 0.3));
  const auto r = flow_number(N, e);
  EXPECT_FALSE(r.flow_number.has_value());
  EXPECT_THROW((void)flow_number({1, 2, 3}, {1, 2, 3}), std::invalid_argument);
}
