// Packings of the benchmark (dem/packing.hpp): the protocol reaches its solid fraction, is a function
// of its seed, and the CSV and LAMMPS files give back the same doubles.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "dem/packing.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

// 128 spheres (the smallest cell that holds the contact range twice), short protocol: sanitizer
// builds run the engine about 100x slower.
PackingProtocol small_protocol(std::uint64_t seed) {
  PackingProtocol q;
  q.n = 128;
  q.seed = seed;
  q.compaction_cycles = testing::kSanitized ? 60 : 400;
  q.relaxation_cycles = testing::kSanitized ? 20 : 100;
  return q;
}

const Packing& small_packing() {
  static const Packing p = build_packing(small_protocol(7));
  return p;
}

std::string scratch(const std::string& name) {
  return ::testing::TempDir() + "asbal_packing_" + std::to_string(getpid()) + "_" +
         ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" + name;
}

TEST(Packing, ReachesTheTargetSolidFraction) {
  const Packing& p = small_packing();
  ASSERT_EQ(p.size(), 128);
  // The compaction rate is chosen to end exactly at 0.60: only the rounding of the compounded
  // edge updates remains (the issue asks for 1 %; 1e-9 relative is what the rate gives).
  EXPECT_NEAR(p.solid_fraction(), 0.60, 0.60 * 1e-9);
  const double vs = 128 * (4.0 / 3.0) * M_PI * 0.003 * 0.003 * 0.003;
  EXPECT_NEAR(p.cell.x(), std::cbrt(vs / 0.60), 1e-12);
  for (const Vec3& x : p.pos)
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(x[k], 0);
      EXPECT_LT(x[k], p.cell[k]);
    }
}

TEST(Packing, SameSeedSamePackingAnyThreads) {
  PackingProtocol q = small_protocol(7);
  q.threads = 2;
  EXPECT_TRUE(build_packing(q) == small_packing());  // bitwise, and with two threads
  const Packing other = build_packing(small_protocol(8));
  EXPECT_NE(other.pos[0], small_packing().pos[0]);
}

TEST(Packing, CompactionMakesContacts) {
  // The spheres are pushed together: overlapping pairs exist after the protocol (independent count
  // over all pairs, nearest image).
  const Packing& p = small_packing();
  int touching = 0;
  for (int i = 0; i < p.size(); ++i)
    for (int j = i + 1; j < p.size(); ++j) {
      Vec3 d = p.pos[j] - p.pos[i];
      for (int k = 0; k < 3; ++k) d[k] -= std::round(d[k] / p.cell[k]) * p.cell[k];
      if (d.norm() < p.radius[i] + p.radius[j]) ++touching;
    }
  EXPECT_GT(touching, p.size());  // more than one contact per sphere (a gas at 0.30 has almost none)
}

TEST(Packing, CsvRoundTripIsExact) {
  const std::string f = scratch("p.csv");
  write_packing_csv(small_packing(), f);
  EXPECT_TRUE(read_packing_csv(f) == small_packing());
  std::remove(f.c_str());
}

TEST(Packing, LammpsDataRoundTripIsExact) {
  const std::string f = scratch("p.data");
  write_lammps_data(small_packing(), 2230, f);
  double rho = 0;
  EXPECT_TRUE(read_lammps_data(f, &rho) == small_packing());
  EXPECT_EQ(rho, 2230);
  std::remove(f.c_str());
}

TEST(Packing, LammpsAtomsInAnyOrderAndShiftedBox) {
  const std::string f = scratch("q.data");
  std::ofstream(f) << "title\n\n2 atoms\n1 atom types\n\n-1 1 xlo xhi\n0 2 ylo yhi\n0 3 zlo zhi\n\n"
                      "Atoms # sphere\n\n2 1 0.5 7 0.5 1 1 0 0 0\n1 1 0.25 7 -0.5 0.5 2\n";
  const Packing p = read_lammps_data(f);
  ASSERT_EQ(p.size(), 2);
  EXPECT_EQ(p.cell, Vec3(2, 2, 3));
  EXPECT_EQ(p.pos[0], Vec3(0.5, 0.5, 2));  // atom 1, x shifted by −xlo
  EXPECT_EQ(p.radius[0], 0.125);
  EXPECT_EQ(p.pos[1], Vec3(1.5, 1, 1));
  std::remove(f.c_str());
}

TEST(Packing, MalformedFilesNameFileAndLine) {
  const std::string f = scratch("bad.csv");
  std::ofstream(f) << "# cell 1 1 1\nx,y,z,r\n0.1,0.2,0.3,0.05\n0.1,zz,0.3,0.05\n";
  try {
    read_packing_csv(f);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(f + ":4: expected x,y,z,r"), std::string::npos) << e.what();
  }
  std::ofstream(f) << "x,y,z,r\n";
  EXPECT_THROW(read_packing_csv(f), std::runtime_error);
  std::ofstream(f) << "t\n\n3 atoms\n0 1 xlo xhi\n0 1 ylo yhi\n0 1 zlo zhi\n\nAtoms\n\n1 1 0.1 1 0 0 0\n";
  try {
    read_lammps_data(f);
    FAIL() << "accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("expected 3 atoms, found 1"), std::string::npos) << e.what();
  }
  std::remove(f.c_str());
}

TEST(Packing, TilingKeepsFractionAndContacts) {
  const Packing& p = small_packing();
  const Packing t = tile_packing(p, 2);
  ASSERT_EQ(t.size(), 8 * p.size());
  EXPECT_NEAR(t.solid_fraction(), p.solid_fraction(), 1e-12);
  EXPECT_EQ(t.pos[7 * p.size() + 3], p.pos[3] + p.cell);  // copy (1, 1, 1)
  // Each copy sees the same neighbours: the contact count scales by 8 exactly.
  Engine a = engine_from_packing(p, 2230), b = engine_from_packing(t, 2230);
  for (Engine* e : {&a, &b}) {
    e->set_normal(1, 1, 2.5e5, {});
    e->cycle(1);
  }
  EXPECT_GT(a.contact_count(), 0);
  EXPECT_EQ(b.contact_count(), 8 * a.contact_count());
}

TEST(Packing, EngineFromPackingHoldsTheSameSpheres) {
  const Packing& p = small_packing();
  const Engine e = engine_from_packing(p, 2230);
  EXPECT_TRUE(packing_of(e) == p);
  EXPECT_NEAR(e.measure().vma, 0.40, 1e-9);
  EXPECT_NEAR(e.particles().mass[0], 2230 * (4.0 / 3.0) * M_PI * 0.003 * 0.003 * 0.003, 1e-18);
}

}  // namespace
}  // namespace asbal::dem
