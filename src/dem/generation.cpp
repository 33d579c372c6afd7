// GENERATE, GEN SEED and CREATE: particles placed in the cell, overlaps rejected.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

void check_type(const char* cmd, const char* what, int t) {
  if (t < 1 || t > kTypes)
    throw std::invalid_argument(fmt::format("{}: {} {} is out of range (expected 1..{})", cmd, what, t, kTypes));
}

}  // namespace

void Engine::Impl::add_particle(const Vec3& x, int isize, int isurf) {
  Particles& p = s.p;
  const double r = s.set.sizes[isize - 1].radius;
  const double m = s.set.sizes[isize - 1].density * (4.0 / 3.0) * M_PI * r * r * r;
  p.pos.push_back(x);
  p.vel.push_back(Vec3::Zero());
  p.spin.push_back(Vec3::Zero());
  p.force.push_back(Vec3::Zero());
  p.torque.push_back(Vec3::Zero());
  p.radius.push_back(r);
  p.mass.push_back(m);
  p.inertia.push_back(0.4 * m * r * r);
  p.size_type.push_back(static_cast<std::int8_t>(isize));
  p.surf_type.push_back(static_cast<std::int8_t>(isurf));
  p.fixed.push_back(0);
  p.disp_since_save.push_back(Vec3::Zero());
  p.rot_since_save.push_back(Vec3::Zero());
  p.rotation.push_back(Vec3::Zero());
}

void Engine::generate(long n, int isize, int isurf, long max_attempts_per_particle) {
  EngineState& s = impl_->s;
  check_type("GENERATE", "size type", isize);
  check_type("GENERATE", "surface type", isurf);
  const double r = s.set.sizes[isize - 1].radius;
  if (!(r > 0))
    throw std::invalid_argument(fmt::format("GENERATE: size type {} has no RADIUS yet", isize));
  if (n < 0) throw std::invalid_argument("GENERATE: the number of particles must not be negative");
  if (n > s.set.capacity - s.p.size())
    throw std::invalid_argument(fmt::format("GENERATE: {} more particles exceed the capacity nball = {} of START "
                                            "({} already placed)",
                                            n, s.set.capacity, s.p.size()));
  // Spheres fill at most π/√18 of space; random placement jams well below (near 0.38 for one size).
  double v = 0;
  for (double q : s.p.radius) v += q * q * q;
  v = (4.0 / 3.0) * M_PI * (v + static_cast<double>(n) * r * r * r);
  const double filled = v / impl_->geom().volume(), kepler = M_PI / std::sqrt(18.0);
  if (!(filled <= kepler))
    throw std::runtime_error(fmt::format("GENERATE: {} spheres of radius {:g} would fill {:.3g} of the cell's volume "
                                            "with those placed (expected at most {:.4f}, the densest packing of spheres; "
                                            "random placement jams near 0.38)",
                                            n, r, filled, kepler));
  const CellGeom g = impl_->geom();
  double rmax = r;
  for (double q : s.p.radius) rmax = std::max(rmax, q);
  const double range = r + rmax;
  BinGrid grid;
  grid.shape(g, 2 * rmax, 2L * (s.p.size() + n) + 27);  // n <= capacity <= kMaxParticles
  const bool small = !(g.L.minCoeff() > 2 * range);  // too small for one image per pair: search all
  std::vector<std::vector<int>> bucket(static_cast<std::size_t>(grid.n[0]) * grid.n[1] * grid.n[2]);
  for (int i = 0; i < s.p.size(); ++i) bucket[grid.bin_of(s.p.pos[i])].push_back(i);

  long failures = 0;  // rejected candidates since the last placed one
  for (long placed = 0; placed < n;) {
    if (failures++ >= max_attempts_per_particle)
      throw std::runtime_error(fmt::format("GENERATE: placed only {} of {} particles of radius {:g}: {} candidates in a "
                                           "row overlapped (the spheres would fill {:.3g} of the cell; random placement "
                                           "jams near 0.38 for spheres of one size): the cell is too full",
                                           placed, n, r, max_attempts_per_particle, filled));
    Vec3 x;
    for (int k = 0; k < 3; ++k) x[k] = uniform01(s.rng) * g.L[k];
    bool overlap = false;
    auto test = [&](int j) {
      if (!overlap) overlap = g.min_image(s.p.pos[j] - x).norm() < r + s.p.radius[j];
    };
    if (small) {
      for (int j = 0; j < s.p.size() && !overlap; ++j) test(j);
    } else {
      grid.for_each_bin_near(g, x, range, [&](int bin) {
        for (int j : bucket[bin]) test(j);
      });
    }
    if (overlap) continue;
    bucket[grid.bin_of(x)].push_back(s.p.size());
    impl_->add_particle(x, isize, isurf);
    ++placed;
    failures = 0;
  }
}

void Engine::discard_random(long n) {
  if (n > 0) impl_->s.rng.discard(static_cast<unsigned long long>(n));
}

int Engine::create(const Vec3& x, int isize, int isurf) {
  EngineState& s = impl_->s;
  check_type("CREATE", "size type", isize);
  check_type("CREATE", "surface type", isurf);
  if (!(s.set.sizes[isize - 1].radius > 0))
    throw std::invalid_argument(fmt::format("CREATE: size type {} has no RADIUS yet", isize));
  if (s.p.size() >= s.set.capacity)
    throw std::invalid_argument(fmt::format("CREATE: the capacity nball = {} of START is full", s.set.capacity));
  if (!x.allFinite())
    throw std::invalid_argument(fmt::format("CREATE: expected a finite position (got {:g} {:g} {:g})", x.x(), x.y(), x.z()));
  Vec3 y = x;
  impl_->geom().wrap(y);
  impl_->add_particle(y, isize, isurf);
  return s.p.size() - 1;
}

}  // namespace asbal::dem
