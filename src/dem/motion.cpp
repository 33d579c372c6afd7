// MOTION of the flowchart: central differences for translation and rotation (velocities at half
// steps) with mass-proportional damping on the fluctuating velocities, then the cell follows
// L ← L(1 + ė_ii Δt) and the particles are wrapped back into it.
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
  double step_max = 0;

#pragma omp parallel for schedule(static) num_threads(threads) reduction(min : bad_nan, bad_move) \
    reduction(max : step_max)
  for (int i = 0; i < np; ++i) {
    const Vec3 f = p.force[i] + p.mass[i] * st.gravity;
    const std::uint8_t fx = p.fixed[i];
    Vec3& v = p.vel[i];
    Vec3& w = p.spin[i];
    for (int k = 0; k < 3; ++k) {
      if (!(fx & (1u << k))) v[k] = (v[k] * lo + f[k] / p.mass[i] * dt) * hi;
      if (!(fx & (1u << (k + 3)))) w[k] = (w[k] * lo + p.torque[i][k] / p.inertia[i] * dt) * hi;
    }
    if (st.two_d) {
      v.z() = 0;
      w.x() = 0;
      w.y() = 0;
    }
    const Vec3 du = v * dt, dr = w * dt;
    if (!std::isfinite(du.squaredNorm() + dr.squaredNorm())) bad_nan = std::min(bad_nan, i);
    const double len = du.norm();
    step_max = std::max(step_max, len);
    if (len > p.radius[i]) bad_move = std::min(bad_move, i);
    p.pos[i] += du + affine_velocity(rate, p.pos[i]) * dt;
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

  moved_bound += step_max;
  strain_bound += std::max({std::abs(rate[0]), std::abs(rate[1]), std::abs(rate[2])}) * dt + 2 * std::abs(rate[3]) * dt;
  const double ly_old = s.cell.y();
  for (int k = 0; k < 3; ++k) s.cell[k] *= 1.0 + rate[k] * dt;
  s.shear_step = s.shear_step * (1.0 + rate[0] * dt) + 2.0 * rate[3] * ly_old * dt;
  const CellGeom g = geom();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int i = 0; i < np; ++i) g.wrap(p.pos[i]);
}

}  // namespace asbal::dem
