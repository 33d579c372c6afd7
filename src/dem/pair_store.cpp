#include "dem/pair_store.hpp"

#include <algorithm>

namespace asbal::dem {

ContactState PairStore::state(int k) const {
  ContactState s;
  if (!contact(k)) return s;
  if (!law_state.empty()) return law_state[k];
  const ContactType t = type(k);
  if (t == ContactType::None) return s;
  const AggregateHistory h = agg.get(k);
  s.fn_agg = h.fn;
  s.fs_agg = h.fs;
  if (!binder.empty()) {
    const BinderHistory bh = binder.get(k);
    s.fn_bind = bh.fn;
    s.uk_n = bh.uk_n;
    s.fs_bind = bh.fs;
    s.uk_s = bh.uk_s;
  }
  s.last_normal = h.normal;
  s.last_type = t;
  return s;
}

void PairStore::set_state(int k, const ContactState& s) {
  if (!law_state.empty()) {
    law_state[k] = s;
    return;
  }
  agg.set_force(k, s.fn_agg, s.fs_agg);
  if (!binder.empty()) binder.set(k, {s.fn_bind, s.uk_n, s.fs_bind, s.uk_s});
}

namespace {

void resize(PairStore& s, std::size_t n, bool binder, bool damping, bool generic) {
  s.a.resize(n);
  s.b.resize(n);
  s.flag.assign(n, 0);
  s.agg.assign(n);
  s.binder.assign(binder ? n : 0);
  s.damping.assign(damping ? n : 0, Vec3::Zero());
  s.law_state.assign(generic ? n : 0, ContactState{});
  s.law_out.assign(generic ? n : 0, LawOutput{});
}

// The CSR of `pairs` (sorted by (a, b)) and the first listed partner below each particle.
void shape(PairStore& s, const PairList& pairs, int np) {
  s.first.assign(np + 1, 0);
  for (int a : pairs.a) ++s.first[a + 1];
  for (int i = 0; i < np; ++i) s.first[i + 1] += s.first[i];
  std::copy(pairs.a.begin(), pairs.a.end(), s.a.begin());
  std::copy(pairs.b.begin(), pairs.b.end(), s.b.begin());
  s.bfirst.assign(np, INT_MAX);
  for (std::size_t k = pairs.size(); k-- > 0;) s.bfirst[pairs.b[k]] = pairs.a[k];
}

}  // namespace

void rebuild(PairStore& store, const PairList& pairs, int np) {
  PairStore next;
  resize(next, pairs.size(), !store.binder.empty(), !store.damping.empty(), !store.law_state.empty());
  shape(next, pairs, np);
  const int nold = store.particles();
  for (int a = 0; a < std::min(np, nold); ++a) {  // both lists are sorted by b within a
    int j = store.first[a];
    const int jend = store.first[a + 1];
    for (int k = next.first[a]; k < next.first[a + 1]; ++k) {
      while (j < jend && store.b[j] < next.b[k]) ++j;
      if (j == jend) break;
      if (store.b[j] != next.b[k] || !store.contact(j)) continue;
      next.flag[k] = store.flag[j];
      next.agg.set(k, store.agg.get(j));
      if (!next.binder.empty()) next.binder.set(k, store.binder.get(j));
      if (!next.damping.empty()) next.damping[k] = store.damping[j];
      if (!next.law_state.empty()) {
        next.law_state[k] = store.law_state[j];
        next.law_out[k] = store.law_out[j];
      }
    }
  }
  store = std::move(next);
}

void rebuild(PairStore& store, const PairList& pairs, int np, bool generic, const Contacts& old) {
  bool binder = false;
  for (const ContactState& s : old.state)
    binder = binder || s.fn_bind != 0 || s.uk_n != 0 || s.fs_bind.squaredNorm() != 0 || s.uk_s.squaredNorm() != 0;
  resize(store, pairs.size(), binder, false, generic);
  shape(store, pairs, np);
  std::size_t j = 0;
  const std::size_t nold = old.a.size();
  for (int a = 0; a < np; ++a)
    for (int k = store.first[a]; k < store.first[a + 1]; ++k) {
      const int b = store.b[k];
      while (j < nold && (old.a[j] < a || (old.a[j] == a && old.b[j] < b))) ++j;
      if (j == nold || old.a[j] != a || old.b[j] != b) continue;
      const ContactState& s = old.state[j];
      const auto t = generic ? static_cast<ContactType>(old.type[j]) : s.last_type;
      store.flag[k] = static_cast<std::uint8_t>(kInRange | static_cast<int>(t));
      store.agg.set_geometry(k, s.last_normal, 0.0);
      store.set_state(k, s);
    }
}

void set_binder_history(PairStore& store, bool on) {
  if (on && store.binder.empty()) store.binder.assign(store.b.size());
  if (!on) store.binder.clear();
}

void set_damping_record(PairStore& store, bool on) {
  if (on && store.damping.empty()) store.damping.assign(store.b.size(), Vec3::Zero());
  if (!on) store.damping = {};
}

}  // namespace asbal::dem
