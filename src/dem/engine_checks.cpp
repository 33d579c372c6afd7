// What cycle() checks before its first cycle and after each: the set-up can run, the cell stays
// bounded. Every check is per cycle or per call, never per pair.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

constexpr const char* kRateNames[] = {"ed11", "ed22", "ed33", "ed12"};

// The cell's strain in one cycle from rate k (ed12 moves the image by 2·ed12·Ly·Δt).
double strain_per_cycle(const std::array<double, 6>& rate, int k, double dt) {
  return std::abs(rate[k]) * dt * (k == 3 ? 2 : 1);
}

}  // namespace

void Engine::Impl::check_cycle_start(double dt, const ServoTargets& t) const {
  for (const auto& [name, v] : {std::pair{"S0", t.s0}, {"S11", t.s11}, {"S22", t.s22}, {"S33", t.s33}, {"S1MS2", t.s1ms2}})
    if (v && !std::isfinite(*v)) throw std::invalid_argument(fmt::format("CYCLE: servo target {} is not finite", name));
  if (t.s0 && (t.s11 || t.s22 || t.s33 || t.s1ms2))
    throw std::invalid_argument("CYCLE: S0 servos the mean of all three normal stresses and cannot be combined with "
                                "S11, S22, S33 or S1MS2 (contradictory targets); give S0 alone");
  if (t.s1ms2 && (t.s11 || t.s22))
    throw std::invalid_argument("CYCLE: S1MS2 servos the mean of s11 and s22 and cannot be combined with S11 or S22 "
                                "(contradictory targets)");
  for (int k = 0; k < 4; ++k)
    if (!(strain_per_cycle(s.rate, k, dt) <= kMaxStrainPerCycle))
      throw std::invalid_argument(fmt::format(
          "CYCLE: the strain rate {} = {:g} strains the cell by {:g} a cycle (time step {:g}); expected at most {:g} "
          "(lower the GRID rate)",
          kRateNames[k], s.rate[k], strain_per_cycle(s.rate, k, dt), dt, kMaxStrainPerCycle));
  if (!direct_law())
    for (const auto& row : s.set.pairs)
      for (const SurfacePair& sp : row)
        if (sp.pn.active() || sp.ps.active())
          throw std::invalid_argument(fmt::format("PRONY: the Prony binder runs in the built-in contact law 'asbal' "
                                                  "only (the law is '{}')", s.set.law_name));
  const Vec3& L = s.cell;
  if (!(diameter_max < L.minCoeff()))
    throw std::invalid_argument(fmt::format("CYCLE: a sphere of diameter {:g} does not fit the cell {:g} x {:g} x {:g} "
                                            "(expected every diameter below the smallest edge)",
                                            diameter_max, L.x(), L.y(), L.z()));
  double v = 0;
  for (int i = 0; i < s.p.size(); ++i) v += (4.0 / 3.0) * M_PI * s.p.radius[i] * s.p.radius[i] * s.p.radius[i];
  if (!(v < geom().volume()))
    throw std::invalid_argument(fmt::format("CYCLE: the spheres' volume {:g} exceeds the cell's {:g} (VMA {:.3g}); "
                                            "expected spheres that fit in the cell (fewer or smaller)",
                                            v, geom().volume(), 1 - v / geom().volume()));
}

void Engine::Impl::check_step(double dt) const {
  for (int k = 0; k < 4; ++k)
    if (!(strain_per_cycle(s.rate, k, dt) <= kMaxStrainPerCycle))
      throw NumericalError(fmt::format("the servo drove the strain rate {} to {:g}, a strain of {:g} a cycle "
                                       "(expected at most {:g}): lower GAIN or give edmax",
                                       kRateNames[k], s.rate[k], strain_per_cycle(s.rate, k, dt), kMaxStrainPerCycle),
                           s.cycle, -1, -1);
  static constexpr char kAxis[] = {'x', 'y', 'z'};
  for (int k = 0; k < 3; ++k) {
    const double l = s.cell[k], ref = cell_ref[k];
    if (!(l <= ref * kMaxCellChange && l >= ref / kMaxCellChange))
      throw NumericalError(fmt::format("the cell edge l{} = {:g} has left {:g}..{:g} ({:g} times its {:g} at START or "
                                       "RESTART either way): the strain rates deform the cell without bound",
                                       kAxis[k], l, ref / kMaxCellChange, ref * kMaxCellChange, kMaxCellChange, ref),
                           s.cycle, -1, -1);
    if (!(l > diameter_max))
      throw NumericalError(fmt::format("the cell edge l{} = {:g} has shrunk below the largest sphere's diameter {:g}",
                                       kAxis[k], l, diameter_max),
                           s.cycle, -1, -1);
  }
}

std::string Engine::Impl::no_time_step() const {
  const Settings& st = s.set;
  const double kmax = k_max();
  if (!(kmax > 0)) return "give a NORMAL stiffness first (every akn is 0)";
  if (s.p.size() == 0) {
    bool sized = false;
    for (const SizeType& t : st.sizes) sized = sized || (t.radius > 0 && t.density > 0);
    if (!sized) return "give RADIUS and DENSITY of a size type first";
  }
  double mmin = 0;
  for (int i = 0; i < s.p.size(); ++i)
    if (mmin == 0 || s.p.mass[i] < mmin) mmin = s.p.mass[i];
  return fmt::format("the smallest mass {:g} (DENSITY x 4/3 pi RADIUS^3) and the largest stiffness {:g} give a time "
                     "step of {:g} (expected a positive, normal number: the density or stiffness is out of scale)",
                     mmin, kmax, st.fraction * 2.0 * std::sqrt(mmin / kmax));
}

}  // namespace asbal::dem
