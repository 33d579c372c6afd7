// The specimen's linear response on networks whose answer is known: a simple cubic lattice of complex
// springs (E* = 2R kn*/a², ν* = 0, G* = R kt*/a²), rattlers left out, and a network that does not span
// the cell refused with what is wrong.
#include <complex>
#include <numbers>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "freq/linear_network.hpp"
#include "rheology/elements.hpp"

using namespace asbal;
using freq::cplx;
using ::testing::HasSubstr;

namespace {
constexpr double R = 1.0, a = 2.05;

freq::Network lattice(int k, cplx kn, cplx kt, int extra = 0) {
  freq::Network net;
  net.particles = k * k * k + extra;
  net.volume = std::pow(k * a, 3);
  auto id = [k](int x, int y, int z) { return ((z + k) % k * k + (y + k) % k) * k + (x + k) % k; };
  for (int z = 0; z < k; ++z)
    for (int y = 0; y < k; ++y)
      for (int x = 0; x < k; ++x)
        for (int d = 0; d < 3; ++d) {
          freq::LinearContact c;
          c.a = id(x, y, z);
          c.b = id(x + (d == 0), y + (d == 1), z + (d == 2));
          c.n = dem::Vec3(d == 0, d == 1, d == 2);
          c.branch = a * c.n;
          c.Ra = c.Rb = R;
          c.kn = kn, c.kt = kt;
          net.contacts.push_back(c);
        }
  return net;
}
}  // namespace

TEST(LinearNetwork, SimpleCubicBurgersLatticeGivesTheAnalyticModuliAtThreeFrequencies) {
  const rheology::Burgers bn{1e6, 2e4, 5e5, 1e5}, bs{4e5, 1e4, 2e5, 5e4};
  for (double f : {0.1, 5.0, 25.0}) {
    const double w = 2 * std::numbers::pi * f;
    const cplx kn = 1e7 + bn.complex_modulus(w), kt = 5e6 + bs.complex_modulus(w);  // Type I: spring + binder
    const auto r = freq::linear_response(lattice(4, kn, kt));
    const auto u = freq::uniaxial(r.C);
    const cplx E = 2 * R * kn / (a * a), G = R * kt / (a * a);
    EXPECT_LT(std::abs(u.E - E) / std::abs(E), 1e-6) << f;
    EXPECT_LT(std::abs(u.nu), 1e-9) << f;
    EXPECT_NEAR(u.phase_deg(), std::arg(E) * 180 / std::numbers::pi, 1e-6) << f;
    EXPECT_LT(std::abs(r.C(5, 5) - G) / std::abs(G), 1e-6) << f;
    EXPECT_EQ(r.rattlers, 0);
    EXPECT_EQ(r.dofs, 6 * 64 - 3);
  }
}

TEST(LinearNetwork, RattlersAreLeftOutAndSlidingContactsCarryNoShear) {
  // One extra sphere without contacts; tangential stiffness zero (every contact sliding): the rotations
  // and the planes' shear are mechanisms, regularised, and the normal response is unchanged.
  const auto r = freq::linear_response(lattice(3, cplx(2e6, 3e5), 0.0, 1));
  EXPECT_EQ(r.rattlers, 1);
  const cplx E = 2 * R * cplx(2e6, 3e5) / (a * a);
  EXPECT_LT(std::abs(r.C(2, 2) - E) / std::abs(E), 1e-8);
  EXPECT_LT(std::abs(r.C(5, 5)), 1e-8 * std::abs(E));  // no shear springs: no shear stiffness
  EXPECT_THROW((void)freq::uniaxial(r.C), std::runtime_error);
}

TEST(LinearNetwork, ANetworkThatDoesNotSpanTheCellIsRefusedSayingSo) {
  freq::Network net;
  net.particles = 3, net.volume = 1000;
  freq::LinearContact c;
  c.a = 0, c.b = 1, c.n = dem::Vec3::UnitX(), c.branch = 2 * c.n, c.Ra = c.Rb = 1, c.kn = 1e6;
  net.contacts.push_back(c);
  try {
    (void)freq::linear_response(net);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("does not span the cell (1 clusters, the largest of 2 of 3 particles)"));
  }
  net.contacts[0].kn = 0;
  EXPECT_THROW((void)freq::linear_response(net), std::runtime_error);
}
