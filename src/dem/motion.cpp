// MOTION of the flowchart: central differences for translation and rotation (velocities at half
// steps) with mass-proportional damping on the fluctuating velocities; the cell follows
// L ← L(1 + ė_ii Δt) and the particles are wrapped into the new cell as they move.
#include <omp.h>

#include <algorithm>
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "dem/elastic_lanes.hpp"
#include "dem/engine_impl.hpp"
#include "dem/free_motion.hpp"

namespace asbal::dem {

ASBAL_LANE_CLONES
void move_free(const FreeMotion& m, int i0, int i1, double& moved2_max, double& bad) {
  double* __restrict X = m.pos;
  double* __restrict V = m.vel;
  double* __restrict W = m.spin;
  double* __restrict MV = m.moved;
  double* __restrict DS = m.disp;
  double* __restrict RS = m.rot_save;
  double* __restrict RT = m.rotation;
  const double* __restrict F = m.force;
  const double* __restrict T = m.torque;
  const double r0 = m.rate[0], r1 = m.rate[1], r2 = m.rate[2], r3x2 = 2.0 * m.rate[3];
  const double dt = m.dt, lo = m.lo, hi = m.hi, gx = m.gx, gy = m.gy, gz = m.gz;
  const double Lx = m.next.L.x(), Ly = m.next.L.y(), Lz = m.next.L.z();
  // (a point well inside, as CellGeom::wrap has it, stays as it is)
  const double wx = CellGeom::kInside * Lx, wy = CellGeom::kInside * Ly, wz = CellGeom::kInside * Lz;
  double worst = 0, reach = 0;
  constexpr int kRun = 64;  // particles moved, then wrapped (the few that left the cell) at once
  for (int c0 = i0; c0 < i1; c0 += kRun) {
    const int c1 = std::min(i1, c0 + kRun);
    double left = 0;
#pragma omp simd reduction(max : worst, reach, left)
    for (int i = c0; i < c1; ++i) {
      const double ms = m.mass[i];
      const double fx = F[3 * i] + ms * gx, fy = F[3 * i + 1] + ms * gy, fz = F[3 * i + 2] + ms * gz;
      const double im = dt / ms, ii = dt / m.inertia[i];
      const double vx = (V[3 * i] * lo + fx * im) * hi, vy = (V[3 * i + 1] * lo + fy * im) * hi,
                   vz = (V[3 * i + 2] * lo + fz * im) * hi;
      const double wx1 = (W[3 * i] * lo + T[3 * i] * ii) * hi, wy1 = (W[3 * i + 1] * lo + T[3 * i + 1] * ii) * hi,
                   wz1 = (W[3 * i + 2] * lo + T[3 * i + 2] * ii) * hi;
      V[3 * i] = vx, V[3 * i + 1] = vy, V[3 * i + 2] = vz;
      W[3 * i] = wx1, W[3 * i + 1] = wy1, W[3 * i + 2] = wz1;
      const double ux = vx * dt, uy = vy * dt, uz = vz * dt, qx = wx1 * dt, qy = wy1 * dt, qz = wz1 * dt;
      const double r = m.radius[i];
      const double nonfinite = std::isfinite(ux + uy + uz + qx + qy + qz) ? 0.0 : 1.0;
      const double far = ux * ux + uy * uy + uz * uz > r * r ? 1.0 : 0.0;
      worst = std::max(worst, std::max(nonfinite, far));
      const double mx = MV[3 * i] + ux, my = MV[3 * i + 1] + uy, mz = MV[3 * i + 2] + uz;
      MV[3 * i] = mx, MV[3 * i + 1] = my, MV[3 * i + 2] = mz;
      reach = std::max(reach, mx * mx + my * my + mz * mz);
      const double x0 = X[3 * i], y0 = X[3 * i + 1], z0 = X[3 * i + 2];
      const double x = x0 + (ux + (r0 * x0 + r3x2 * y0) * dt);
      const double y = y0 + (uy + (r1 * y0) * dt);
      const double z = z0 + (uz + (r2 * z0) * dt);
      X[3 * i] = x, X[3 * i + 1] = y, X[3 * i + 2] = z;
      const bool in = x >= 0 && x <= wx && y >= 0 && y <= wy && z >= 0 && z <= wz;
      left = std::max(left, in ? 0.0 : 1.0);
      DS[3 * i] += ux, DS[3 * i + 1] += uy, DS[3 * i + 2] += uz;
      RS[3 * i] += qx, RS[3 * i + 1] += qy, RS[3 * i + 2] += qz;
      RT[3 * i] += qx, RT[3 * i + 1] += qy, RT[3 * i + 2] += qz;
    }
    if (left != 0)
      for (int i = c0; i < c1; ++i) {
        Vec3 x(X[3 * i], X[3 * i + 1], X[3 * i + 2]);
        m.next.wrap(x);
        X[3 * i] = x.x(), X[3 * i + 1] = x.y(), X[3 * i + 2] = x.z();
      }
  }
  moved2_max = std::max(moved2_max, reach);
  bad = std::max(bad, worst);
}

namespace {
// The mass-proportional damping's factors of the central-difference step: v ← (v·lo + F·Δt/m)·hi.
struct MassDamping {
  double lo, hi;
};
MassDamping mass_damping(const Settings& st, double dt) {
  const double alpha = st.damp_mass ? 2.0 * st.damp_frac * (2.0 * M_PI * st.damp_freq) : 0.0;
  return {1.0 - 0.5 * alpha * dt, 1.0 / (1.0 + 0.5 * alpha * dt)};
}
}  // namespace

CellGeom Engine::Impl::next_cell(double dt) const {
  const double* rate = s.rate.data();
  CellGeom next = geom();
  for (int k = 0; k < 3; ++k) next.L[k] *= 1.0 + rate[k] * dt;
  next.step = s.shear_step * (1.0 + rate[0] * dt) + 2.0 * rate[3] * s.cell.y() * dt;
  return next;
}

bool Engine::Impl::motion_is_free() const {
  const Particles& p = s.p;
  return p.size() > 0 && !general_motion && !s.set.two_d &&
         std::none_of(p.fixed.begin(), p.fixed.end(), [](std::uint8_t f) { return f != 0; });
}

FreeMotion Engine::Impl::free_motion_step(double dt) {
  Particles& p = s.p;
  const MassDamping d = mass_damping(s.set, dt);
  const Vec3 g = s.set.gravity;
  return {p.pos.data()->data(), p.vel.data()->data(), p.spin.data()->data(), moved_since_build.data()->data(),
          p.disp_since_save.data()->data(), p.rot_since_save.data()->data(), p.rotation.data()->data(),
          p.force.data()->data(), p.torque.data()->data(), p.mass.data(), p.inertia.data(),
          p.radius.data(), s.rate.data(), g.x(), g.y(), g.z(), dt, d.lo, d.hi,
          next_cell(dt)};
}

void Engine::Impl::move(double dt) {
  Particles& p = s.p;
  const Settings& st = s.set;
  const double* rate = s.rate.data();
  const MassDamping md = mass_damping(st, dt);  // not a structured binding: clang 14 (fuzz build) cannot share one with OpenMP
  const double lo = md.lo, hi = md.hi;
  const int np = p.size();
  int bad_nan = INT_MAX, bad_move = INT_MAX;
  double moved2_max = free_moved.moved2_max;
  Vec3* moved = moved_since_build.data();
  CellGeom next = next_cell(dt);  // the particles are wrapped into it as they move
  const Vec3 gravity = st.gravity;
  const bool two_d = st.two_d;

  const bool free = free_motion;  // (then contact_forces() has moved them)
  if (free && free_moved.bad != 0)  // find the first particle in trouble, as the general loop does
    for (int i = 0; i < np && bad_nan == INT_MAX && bad_move == INT_MAX; ++i) {
      const Vec3 du = p.vel[i] * dt, dr = p.spin[i] * dt;
      if (!std::isfinite(du.x() + du.y() + du.z() + dr.x() + dr.y() + dr.z())) bad_nan = i;
      else if (dot3(du, du) > p.radius[i] * p.radius[i]) bad_move = i;
    }

#pragma omp parallel for schedule(static) num_threads(threads) if (!free) reduction(min : bad_nan, bad_move) \
    reduction(max : moved2_max)
  for (int i = 0; i < (free ? 0 : np); ++i) {
    const double m = p.mass[i];
    const Vec3 f = p.force[i] + m * gravity;
    const Vec3& t = p.torque[i];
    const double im = dt / m, ii = dt / p.inertia[i];
    const std::uint8_t fx = p.fixed[i];
    Vec3& v = p.vel[i];
    Vec3& w = p.spin[i];
    if (fx == 0) {
      v = (v * lo + f * im) * hi;
      w = (w * lo + t * ii) * hi;
    } else {
      for (int k = 0; k < 3; ++k) {
        if (!(fx & (1u << k))) v[k] = (v[k] * lo + f[k] * im) * hi;
        if (!(fx & (1u << (k + 3)))) w[k] = (w[k] * lo + t[k] * ii) * hi;
      }
    }
    if (two_d) {
      v.z() = 0;
      w.x() = 0;
      w.y() = 0;
    }
    const Vec3 du = v * dt, dr = w * dt;
    if (!std::isfinite(du.x() + du.y() + du.z() + dr.x() + dr.y() + dr.z())) bad_nan = std::min(bad_nan, i);
    if (dot3(du, du) > p.radius[i] * p.radius[i]) bad_move = std::min(bad_move, i);
    moved[i] += du;
    moved2_max = std::max(moved2_max, dot3(moved[i], moved[i]));
    Vec3& x = p.pos[i];
    x += du + affine_velocity(rate, x) * dt;
    next.wrap(x);
    p.disp_since_save[i] += du;
    p.rot_since_save[i] += dr;
    p.rotation[i] += dr;
  }
  if (bad_nan != INT_MAX || bad_move != INT_MAX) {
    const bool nan = bad_nan <= bad_move;
    const int i = nan ? bad_nan : bad_move;
    const std::string what =
        nan ? fmt::format("cycle {}: particle {}: velocity is not finite (NaN or infinite)", s.cycle + 1, i + 1)
            : fmt::format("cycle {}: particle {} moved {:g} in one step, more than its radius {:g} "
                          "(time step too large?)",
                          s.cycle + 1, i + 1, (p.vel[i] * dt).norm(), p.radius[i]);
    throw NumericalError(what, s.cycle + 1, i, -1);
  }

  moved_bound = std::sqrt(moved2_max);
  strain_bound += std::max({std::abs(rate[0]), std::abs(rate[1]), std::abs(rate[2])}) * dt + 2 * std::abs(rate[3]) * dt;
  s.cell = next.L;
  s.shear_step = next.step;
}

}  // namespace asbal::dem
