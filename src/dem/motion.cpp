// MOTION of the flowchart: central differences for translation and rotation (velocities at half
// steps) with mass-proportional damping on the fluctuating velocities; the cell follows
// L ← L(1 + ė_ii Δt) and the particles are wrapped into the new cell as they move.
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

void Engine::Impl::move(double dt) {
  Particles& p = s.p;
  const Settings& st = s.set;
  const double* rate = s.rate.data();
  const double alpha = st.damp_mass ? 2.0 * st.damp_frac * (2.0 * M_PI * st.damp_freq) : 0.0;
  const double lo = 1.0 - 0.5 * alpha * dt, hi = 1.0 / (1.0 + 0.5 * alpha * dt);
  const int np = p.size();
  int bad_nan = INT_MAX, bad_move = INT_MAX;
  double moved2_max = 0;
  Vec3* moved = moved_since_build.data();

  // the cell after this step: the particles are wrapped into it as they move
  CellGeom next = geom();
  for (int k = 0; k < 3; ++k) next.L[k] *= 1.0 + rate[k] * dt;
  next.step = s.shear_step * (1.0 + rate[0] * dt) + 2.0 * rate[3] * s.cell.y() * dt;
  const Vec3 gravity = st.gravity;
  const bool two_d = st.two_d;

#pragma omp parallel for schedule(static) num_threads(threads) reduction(min : bad_nan, bad_move) \
    reduction(max : moved2_max)
  for (int i = 0; i < np; ++i) {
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
