// The per-pair contact constants derived from the settings, prepared for the time step, and whether
// the vector lanes apply (one set of constants for every pair type present).
#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

BinderConstants as_given(const Burgers& b) { return {b.E1, b.eta1, b.E2, b.eta2}; }

bool same_but_factors(LawConstants a, const LawConstants& b) {
  a.prony_factor_n = b.prony_factor_n;
  a.prony_factor_s = b.prony_factor_s;
  return a == b;
}

}  // namespace

void Engine::Impl::prepare() {
  const Settings& st = s.set;
  free_motion = motion_is_free();
  constants.assign(kTypes * kTypes * kTypes * kTypes, PairConstants{});
  binder_active = false;
  prony_width = 0;
  bool lanes = true;
  lane_pair = -1;
  lane_factors_vary = false;
  const double step = dt();
  std::array<bool, kTypes> surf_used{}, size_used{};  // only the combinations present are prepared
  for (auto t : s.p.surf_type) surf_used[t - 1] = true;
  for (auto t : s.p.size_type) size_used[t - 1] = true;
  for (int sa = 1; sa <= kTypes; ++sa)
    for (int sb = 1; sb <= kTypes; ++sb) {
      const SurfacePair& sp = st.pairs[sa - 1][sb - 1];
      lmin[sa - 1][sb - 1] = sp.lmin;
      for (int za = 1; za <= kTypes; ++za)
        for (int zb = 1; zb <= kTypes; ++zb) {
          PairConstants& c = constants[pair_index(sa, sb, za, zb)];
          const SizeType& A = st.sizes[za - 1];
          const SizeType& B = st.sizes[zb - 1];
          c.kn = sp.kn;
          c.ks = sp.ks;
          c.mu_p = sp.mu_p;
          c.mu_a = sp.mu_a;
          c.coh_p = sp.coh_p;
          c.coh_a = sp.coh_a;
          c.lmin = sp.lmin;
          c.binder_tension = st.binder_tension;
          c.bond_strength = st.bond_strength;
          c.bond_softening = st.bond_softening;
          c.integration = st.integration;
          const FilmFactors film = film_factors(st, sp, A.radius, B.radius);
          if (film.film) {
            const double area = binder_area(A.radius, B.radius, sp.lmin);
            c.binder_n = from_binder_film(sp.bn, area, sp.lmin, false);
            c.binder_s = from_binder_film(sp.bs, area, sp.lmin, true);
          } else {
            c.binder_n = as_given(sp.bn);
            c.binder_s = as_given(sp.bs);
          }
          // an active Prony series replaces its direction's Burgers constants
          c.prony_n = sp.pn.active() ? sp.pn : PronyBinder{};
          c.prony_s = sp.ps.active() ? sp.ps : PronyBinder{};
          c.prony_factor_n = sp.pn.active() ? film.n : 1.0;
          c.prony_factor_s = sp.ps.active() ? film.s : 1.0;
          if (c.prony_n.active()) c.binder_n = {};
          if (c.prony_s.active()) c.binder_s = {};
          if (A.hertz || B.hertz) {  // a size type without HERTZ borrows the other's G, ν
            const SizeType& a = A.hertz ? A : B;
            const SizeType& b = B.hertz ? B : A;
            c.hertz = {true, a.shear_modulus, a.poisson, b.shear_modulus, b.poisson};
          }
          binder_active = binder_active || c.binder_n.active() || c.binder_s.active() || c.prony_n.active() ||
                          c.prony_s.active();
          if (!(surf_used[sa - 1] && surf_used[sb - 1] && size_used[za - 1] && size_used[zb - 1])) continue;
          prony_width = std::max(prony_width, prony_columns(c));
          // the vector lanes: one set of constants for every pair type present but the Prony factors
          // (each lane's its own: lane_prony_factor), without Hertz or bonds, and a Prony binder
          // without a Burgers element beside it
          const bool mixed = prony_columns(c) > 0 && (c.binder_n.active() || c.binder_s.active());
          lanes = lanes && !c.hertz.enabled && !mixed && c.bond_strength == 0 &&
                  same_but_factors(c, lane_pair >= 0 ? constants[lane_pair] : c);
          if (lane_pair < 0) lane_pair = pair_index(sa, sb, za, zb);
          lane_prony_factor[0][(za - 1) * kTypes + zb - 1] = c.prony_factor_n;
          lane_prony_factor[1][(za - 1) * kTypes + zb - 1] = c.prony_factor_s;
          lane_factors_vary = lane_factors_vary || c.prony_factor_n != constants[lane_pair].prony_factor_n ||
                              c.prony_factor_s != constants[lane_pair].prony_factor_s;
          if (step > 0) dem::prepare(c, step);
        }
    }
  if (!lanes || step <= 0 || !vector_law) lane_pair = -1;
  // (the scalar law zeroes them at its first step with a Prony element; the lanes do not touch them)
  if (lane_pair >= 0 && prony_columns(constants[lane_pair]) > 0) store.binder.clear_kelvin();
}

}  // namespace asbal::dem
