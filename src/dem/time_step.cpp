// The time step (docs/model.md §6).
#include <cmath>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

// The binder's instantaneous stiffness in contact units in one direction (Burgers: the Maxwell
// spring E1; Prony: k_inf + Σ k_j), times the film factor f (1 in CONSTANTS AS-GIVEN). Under the
// 1995 rule a Burgers binder given AS-GIVEN does not count: ASBAL's decks keep their printed steps
// (Example 2's test binder, E1 = 2e9, is eight times its kn).
double binder_instantaneous(const Burgers& b, const PronyBinder& p, double f, bool counted) {
  if (p.active()) return p.instantaneous() * f;
  return counted && b.E1 > 0 && b.eta1 > 0 && b.E2 > 0 && b.eta2 > 0 ? b.E1 * f : 0.0;
}

// Past this fraction of 2·sqrt(m_min/k_total) the step is unsafe: sqrt(12)·f reaches half the
// explicit scheme's limit for the lightest particle on twelve springs (forces.cpp holds the
// stiffness damping to the same margin).
constexpr double kSafeFraction = 0.5 / 3.4641016151377544;

}  // namespace

double Engine::Impl::k_max(bool every_binder) const {
  const Settings& st = s.set;
  double kmax = 0;
  for (const auto& row : st.pairs)
    for (const auto& sp : row) kmax = std::max(kmax, sp.kn);
  if (!(kmax > 0)) return 0;  // (a binder alone does not make a time step)
  // the binders of the pair types present (every type while there are no particles)
  const bool any = s.p.size() > 0;
  std::array<bool, kTypes> surf{}, size{};
  for (auto t : s.p.surf_type) surf[t - 1] = true;
  for (auto t : s.p.size_type) size[t - 1] = true;
  for (int sa = 0; sa < kTypes; ++sa)
    for (int sb = 0; sb < kTypes; ++sb) {
      const SurfacePair& sp = st.pairs[sa][sb];
      if (any && !(surf[sa] && surf[sb])) continue;
      for (int za = 0; za < kTypes; ++za)
        for (int zb = 0; zb < kTypes; ++zb) {
          const double ra = st.sizes[za].radius, rb = st.sizes[zb].radius;
          if ((any && !(size[za] && size[zb])) || !(ra > 0 && rb > 0)) continue;
          const FilmFactors f = film_factors(st, sp, ra, rb);
          const bool counted = f.film || every_binder;
          kmax = std::max({kmax, binder_instantaneous(sp.bn, sp.pn, f.n, counted),
                           binder_instantaneous(sp.bs, sp.ps, f.s, counted)});
        }
    }
  return kmax;
}

double Engine::Impl::min_mass() const {
  const Settings& st = s.set;
  std::array<bool, kTypes> present{};
  for (auto z : s.p.size_type) present[z - 1] = true;
  const bool any = s.p.size() > 0;
  double mmin = 0;
  for (int z = 0; z < kTypes; ++z) {
    const SizeType& t = st.sizes[z];
    if ((any && !present[z]) || t.radius <= 0 || t.density <= 0) continue;
    const double m = t.density * (4.0 / 3.0) * M_PI * t.radius * t.radius * t.radius;
    if (mmin == 0 || m < mmin) mmin = m;
  }
  return mmin;
}

double Engine::Impl::dt() const {
  const double mmin = min_mass(), kmax = k_max();
  if (mmin <= 0 || kmax <= 0) return 0;
  return s.set.fraction * 2.0 * std::sqrt(mmin / kmax);
}

Engine::TimeStepCheck Engine::Impl::time_step_check() const {
  Engine::TimeStepCheck c;
  c.dt = dt();
  if (!(c.dt > 0)) return c;
  c.k_max = k_max();
  c.k_total = k_max(true);
  c.fraction = s.set.fraction;
  c.effective_fraction = c.fraction * std::sqrt(c.k_total / c.k_max);
  c.safe_fraction = kSafeFraction;
  c.unsafe = c.effective_fraction > kSafeFraction;
  return c;
}

}  // namespace asbal::dem
