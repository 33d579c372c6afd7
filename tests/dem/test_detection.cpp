// Contact detection: periodic images through every face, edge and corner, the shear step, and the
// cell list against an independent all-pairs search over all 27 images.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "dem/contact_detection.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

void add(Particles& p, const Vec3& x, double r, int surf = 1) {
  p.pos.push_back(x);
  p.radius.push_back(r);
  p.surf_type.push_back(static_cast<std::int8_t>(surf));
}

LminTable uniform_lmin(double l) {
  LminTable t{};
  for (auto& row : t) row.fill(l);
  return t;
}

// The centre distance of a and b's nearest image, all images tried explicitly (no nearest-image
// arithmetic shared with the engine); plain doubles keep it quick in unoptimised sanitizer builds.
double image_distance(const Particles& p, const CellGeom& g, int a, int b) {
  const double Lx = g.L.x(), Ly = g.L.y(), Lz = g.L.z(), st = g.step;
  const double dx0 = p.pos[b][0] - p.pos[a][0], dy0 = p.pos[b][1] - p.pos[a][1], dz0 = p.pos[b][2] - p.pos[a][2];
  double best = 1e300;
  for (int iy = -1; iy <= 1; ++iy)
    for (int ix = -2; ix <= 2; ++ix)  // the step can need a second x image
      for (int iz = -1; iz <= 1; ++iz) {
        const double dx = dx0 + ix * Lx + iy * st, dy = dy0 + iy * Ly, dz = dz0 + iz * Lz;
        best = std::min(best, dx * dx + dy * dy + dz * dz);
      }
  return std::sqrt(best);
}

std::set<std::pair<int, int>> all_pairs(const Particles& p, const LminTable& lmin, const CellGeom& g) {
  std::set<std::pair<int, int>> out;
  for (int a = 0; a < p.size(); ++a)
    for (int b = a + 1; b < p.size(); ++b) {
      const double best = image_distance(p, g, a, b);
      if (within_contact_range(best, p.radius[a], p.radius[b], lmin[p.surf_type[a] - 1][p.surf_type[b] - 1]))
        out.insert({a, b});
    }
  return out;
}

std::set<std::pair<int, int>> as_set(const PairList& l) {
  std::set<std::pair<int, int>> s;
  for (std::size_t i = 0; i < l.size(); ++i) s.insert({l.a[i], l.b[i]});
  return s;
}

TEST(Detection, ContactThroughEveryFaceEdgeAndCorner) {
  // 26 directions: 6 faces, 12 edges, 8 corners of a 10-cube; sphere a sits next to that boundary,
  // b's centre is 1.9 away beyond it (R = 1: overlap 0.1). Exact to 1e-12.
  const CellGeom g{Vec3(10, 10, 10), 0};
  int cases = 0;
  for (int ux = -1; ux <= 1; ++ux)
    for (int uy = -1; uy <= 1; ++uy)
      for (int uz = -1; uz <= 1; ++uz) {
        if (!ux && !uy && !uz) continue;
        const Vec3 u = Vec3(ux, uy, uz).normalized();
        Particles p;
        const Vec3 a = Vec3(5, 5, 5) + 4.5 * Vec3(ux, uy, uz);
        Vec3 b = a + 1.9 * u;
        g.wrap(b);
        add(p, a, 1.0);
        add(p, b, 1.0);
        BinGrid grid;
        PairList pairs;
        find_contact_pairs(p, uniform_lmin(0), g, 1, grid, pairs);
        ASSERT_EQ(pairs.size(), 1u) << ux << uy << uz;
        const Vec3 d = g.min_image(p.pos[1] - p.pos[0]);
        EXPECT_NEAR((d - 1.9 * u).norm(), 0, 1e-12);
        ++cases;
      }
  EXPECT_EQ(cases, 26);
}

TEST(Detection, ContactAcrossTheShearedBoundary) {
  // Step 3.7: b's image below the bottom face is at (xb − 3.7, yb − 10); a touches that image
  // (separation (0.6, −1.8, 0), |d| = 1.897 < 2) but not the unshifted one (dx = 4.3).
  const CellGeom g{Vec3(10, 10, 10), 3.7};
  Particles p;
  add(p, Vec3(2, 0.5, 5), 1.0);
  add(p, Vec3(2.6 + 3.7, 10 - 1.3, 5), 1.0);
  BinGrid grid;
  PairList pairs;
  find_contact_pairs(p, uniform_lmin(0), g, 1, grid, pairs);
  ASSERT_EQ(pairs.size(), 1u);
  const Vec3 d = g.min_image(p.pos[1] - p.pos[0]);
  EXPECT_NEAR((d - Vec3(0.6, -1.8, 0)).norm(), 0, 1e-12);
  const CellGeom unsheared{Vec3(10, 10, 10), 0};
  find_contact_pairs(p, uniform_lmin(0), unsheared, 1, grid, pairs);
  EXPECT_EQ(pairs.size(), 0u);
}

TEST(Detection, CellListEqualsAllPairsOn100DenseConfigurations) {
  testing::TestRng rng{12345};
  long total = 0;
  for (int trial = 0; trial < 100; ++trial) {
    // sanitizer builds: a third of the particles in a third of the volume (same density)
    const double shrink = testing::kSanitized ? std::cbrt(1.0 / 3.0) : 1.0;
    const Vec3 L = shrink * Vec3(8 + 8 * rng(), 8 + 8 * rng(), 8 + 8 * rng());
    const CellGeom g{L, (rng() - 0.5) * 3 * L.x()};
    Particles p;
    const int n = static_cast<int>((150 + 100 * rng()) * shrink * shrink * shrink);
    for (int i = 0; i < n; ++i) {
      const double r = rng() < 0.3 ? 1.0 : 0.6;
      Vec3 x(rng() * L.x(), rng() * L.y(), rng() * L.z());
      add(p, x, r, 1 + static_cast<int>(2 * rng()));
    }
    LminTable lmin = uniform_lmin(0);
    lmin[0][0] = 0.2;
    lmin[0][1] = lmin[1][0] = 0.1;
    BinGrid grid;
    PairList pairs;
    find_contact_pairs(p, lmin, g, 1 + trial % 2, grid, pairs);
    const auto expected = all_pairs(p, lmin, g);
    ASSERT_EQ(as_set(pairs), expected) << "trial " << trial;
    for (std::size_t i = 1; i < pairs.size(); ++i)  // sorted by (a, b)
      ASSERT_TRUE(std::make_pair(pairs.a[i - 1], pairs.b[i - 1]) < std::make_pair(pairs.a[i], pairs.b[i]));
    total += static_cast<long>(expected.size());
  }
  EXPECT_GT(total, testing::kSanitized ? 100 * 50 : 100 * 150);  // dense: over one contact per particle
}

// With a skin the list is the Verlet list: every pair within reach + skin (to rounding), none beyond;
// at least 3 boxes along each axis (each box's periodic image found once, no nearest-image search).
TEST(Detection, VerletListWithSkinEqualsAllPairsWithinReachPlusSkin) {
  testing::TestRng rng{777};
  long listed = 0;
  const int trials = testing::kSanitized ? 10 : 40;
  for (int trial = 0; trial < trials; ++trial) {
    const Vec3 L(9 + 8 * rng(), 9 + 8 * rng(), 9 + 8 * rng());
    const CellGeom g{L, (rng() - 0.5) * 3 * L.x()};
    Particles p;
    const int n = static_cast<int>(150 + 100 * rng());
    for (int i = 0; i < n; ++i) add(p, Vec3(rng() * L.x(), rng() * L.y(), rng() * L.z()), rng() < 0.3 ? 1.0 : 0.6,
                                    1 + static_cast<int>(2 * rng()));
    LminTable lmin = uniform_lmin(0);
    lmin[0][0] = 0.2;
    const double skin = 0.3;
    BinGrid grid;
    PairList pairs;
    find_contact_pairs(p, lmin, g, 1 + trial % 2, grid, pairs, skin);
    const auto got = as_set(pairs);
    ASSERT_EQ(got.size(), pairs.size());
    for (int a = 0; a < p.size(); ++a)
      for (int b = a + 1; b < p.size(); ++b) {
        const double rsum = p.radius[a] + p.radius[b];
        const double reach = rsum + lmin[p.surf_type[a] - 1][p.surf_type[b] - 1] + kGapTolerance * rsum + skin;
        const double d = image_distance(p, g, a, b);
        if (d < reach * (1 - 1e-12)) {
          ASSERT_TRUE(got.count({a, b})) << "trial " << trial << ": pair " << a << " " << b << " at " << d;
        }
        if (d > reach * (1 + 1e-12)) {
          ASSERT_FALSE(got.count({a, b})) << "trial " << trial << ": pair " << a << " " << b << " at " << d;
        }
      }
    for (std::size_t i = 1; i < pairs.size(); ++i)
      ASSERT_TRUE(std::make_pair(pairs.a[i - 1], pairs.b[i - 1]) < std::make_pair(pairs.a[i], pairs.b[i]));
    listed += static_cast<long>(pairs.size());
  }
  EXPECT_GT(listed, trials * 200);
}

TEST(Detection, CellTooSmallIsAnError) {
  const CellGeom g{Vec3(3, 10, 10), 0};
  Particles p;
  add(p, Vec3(1, 1, 1), 1.0);
  add(p, Vec3(2, 5, 5), 1.0);
  BinGrid grid;
  PairList pairs;
  EXPECT_THROW(find_contact_pairs(p, uniform_lmin(0), g, 1, grid, pairs), std::runtime_error);
}

}  // namespace
}  // namespace asbal::dem
