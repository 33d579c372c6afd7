// The time step (docs/model.md §6).
#include <cmath>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

// The binder's instantaneous stiffness in contact units in one direction (Burgers: the Maxwell
// spring E1; Prony: k_inf + Σ k_j), times the film factor f (1 in CONSTANTS AS-GIVEN). A Burgers
// binder given AS-GIVEN does not count: the 1995 rule (kn alone) holds for ASBAL's decks, whose
// printed steps it reproduces (Example 2's test binder, E1 = 2e9, is eight times its kn).
double binder_instantaneous(const Burgers& b, const PronyBinder& p, double f, bool film) {
  if (p.active()) return p.instantaneous() * f;
  return film && b.E1 > 0 && b.eta1 > 0 && b.E2 > 0 && b.eta2 > 0 ? b.E1 * f : 0.0;
}

}  // namespace

double Engine::Impl::k_max() const {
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
      const bool film = st.constants_mode == ConstantsMode::FromBinderFilm && sp.lmin > 0;
      for (int za = 0; za < kTypes; ++za)
        for (int zb = 0; zb < kTypes; ++zb) {
          const double ra = st.sizes[za].radius, rb = st.sizes[zb].radius;
          if ((any && !(size[za] && size[zb])) || !(ra > 0 && rb > 0)) continue;
          const double f = film ? binder_area(ra, rb, sp.lmin) / sp.lmin : 1.0;
          kmax = std::max({kmax, binder_instantaneous(sp.bn, sp.pn, f, film),
                           binder_instantaneous(sp.bs, sp.ps, film ? f / 3 : 1.0, film)});
        }
    }
  return kmax;
}

double Engine::Impl::dt() const {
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
  const double kmax = k_max();
  if (mmin <= 0 || kmax <= 0) return 0;
  return st.fraction * 2.0 * std::sqrt(mmin / kmax);
}

}  // namespace asbal::dem
