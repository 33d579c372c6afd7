#include "dem/pair_store.hpp"

#include <omp.h>

#include <algorithm>
#include <stdexcept>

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
  if (!bond.empty()) s.bond = bond.get(k);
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
  if (!bond.empty()) bond.set(k, s.bond);
}

namespace {

void resize(PairStore& s, std::size_t n, bool binder, bool bond, bool damping, bool generic) {  // (history_width set)
  s.a.resize(n);
  s.b.resize(n);
  s.flag.assign(n, 0);
  s.agg.assign(n);
  s.binder.assign(binder ? n : 0);
  s.bond.assign(bond ? n : 0);
  s.damping.assign(damping ? n : 0, Vec3::Zero());
  s.law_state.assign(generic ? n : 0, ContactState{});
  s.law_out.assign(generic ? n : 0, LawOutput{});
  s.law_history.assign(history_size(n, s.history_width), 0.0);
}

// The CSR of the store's pairs (a, b sorted by (a, b)) and the first listed partner below each
// particle.
void shape(PairStore& s, int np) {
  s.first.assign(np + 1, 0);
  for (int a : s.a) ++s.first[a + 1];
  for (int i = 0; i < np; ++i) s.first[i + 1] += s.first[i];
  s.bfirst.assign(np, INT_MAX);
  for (std::size_t k = s.b.size(); k-- > 0;) s.bfirst[s.b[k]] = s.a[k];
}

// v sized n, its contents scratch: storage with room for an eighth more, rather than a reallocation
// (fresh pages, and a copy of the old contents) each time a list grows a little.
template <class V>
void fit(V& v, std::size_t n) {
  if (v.capacity() < n) {
    v = {};
    v.reserve(n + n / 8);
  }
  v.resize(n);
}

// v[i] ← v[from[i]] (zero where from[i] < 0), through `spare`, which is left with v's old storage.
template <class V>
void remap(V& v, V& spare, const LargeVector<int>& from, long n, int threads) {
  if (v.empty()) return;
  fit(spare, n);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) spare[i] = from[i] >= 0 ? v[from[i]] : typename V::value_type{};
  v.swap(spare);
}

// The history columns, w per pair (by blocks: history_index), likewise (a pair without a history:
// zero).
void remap_columns(LargeVector<double>& v, LargeVector<double>& spare, const LargeVector<int>& from, long n, int w,
                   int threads) {
  if (v.empty() || w == 0) return;
  fit(spare, history_size(n, w));
#pragma omp parallel for schedule(static) num_threads(threads)
  for (long i = 0; i < n; ++i) {
    double* y = spare.data() + history_index(i, w);
    if (from[i] >= 0) {
      const double* x = v.data() + history_index(from[i], w);
      for (long c = 0; c < w * kHistoryBlock; c += kHistoryBlock) y[c] = x[c];
    } else {
      law::clear_branches(y, w, kHistoryBlock);
    }
  }
  v.swap(spare);
}
}  // namespace

// Field by field, so that at most one field is held twice (the peak memory of a large run).
void rebuild(PairStore& store, PairList& pairs, int np, int threads) {
  const long n = static_cast<long>(pairs.size());
  auto& from = store.from;  // new pair → the old one whose contact history it keeps
  from.resize(n);
  const int nold = store.particles();
#pragma omp parallel num_threads(threads)
  {  // both lists are sorted by (a, b); each thread takes a stretch of the new one
    const long t = omp_get_thread_num(), nt = omp_get_num_threads();
    int a = -1, j = 0, jend = 0;
    for (long k = n * t / nt; k < n * (t + 1) / nt; ++k) {
      from[k] = -1;
      const int pa = pairs.a[k], pb = pairs.b[k];
      if (pa >= nold) continue;
      if (pa != a) {
        a = pa;
        j = store.first[a];
        jend = store.first[a + 1];
      }
      while (j < jend && store.b[j] < pb) ++j;
      if (j < jend && store.b[j] == pb && store.contact(j)) from[k] = j;
    }
  }
  std::swap(store.a, pairs.a);
  std::swap(store.b, pairs.b);
  shape(store, np);
  remap(store.flag, store.spare_flag, from, n, threads);
  for (auto* v : {&store.agg.fn, &store.agg.fsx, &store.agg.fsy, &store.agg.fsz, &store.agg.nx, &store.agg.ny,
                  &store.agg.nz, &store.agg.distance, &store.binder.fn, &store.binder.uk, &store.binder.fsx,
                  &store.binder.fsy, &store.binder.fsz, &store.binder.ukx, &store.binder.uky, &store.binder.ukz,
                  &store.bond.stage, &store.bond.gap0, &store.bond.damage})
    remap(*v, store.spare, from, n, threads);
  store.damping = {};  // a record, not history: made anew on the next recording cycle
  LargeVector<ContactState> states;
  remap(store.law_state, states, from, n, threads);
  LargeVector<LawOutput> outs;
  remap(store.law_out, outs, from, n, threads);
  remap_columns(store.law_history, store.spare_history, from, n, store.history_width, threads);
  if (store.flag.empty()) store.flag.assign(n, 0);  // the first list
  if (store.agg.fn.empty()) store.agg.assign(n);
}

void rebuild(PairStore& store, const PairList& pairs, int np, bool generic, const Contacts& old) {
  bool binder = false, bond = false;
  for (const ContactState& s : old.state) {
    binder = binder || s.fn_bind != 0 || s.uk_n != 0 || s.fs_bind.squaredNorm() != 0 || s.uk_s.squaredNorm() != 0;
    bond = bond || s.bond.stage != law::kBondIntact;
  }
  store.history_width = static_cast<int>(old.history_names.size());
  if (old.history.size() != old.a.size() * old.history_names.size())
    throw std::invalid_argument("contact list: the history columns do not match the contacts in number");
  resize(store, pairs.size(), binder, bond, false, generic);
  std::copy(pairs.a.begin(), pairs.a.end(), store.a.begin());
  std::copy(pairs.b.begin(), pairs.b.end(), store.b.begin());
  shape(store, np);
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
      const int w = store.history_width;
      for (int c = 0; c < w; ++c) store.history(k)[c * kHistoryBlock] = old.history[j * w + c];
    }
}

void set_binder_history(PairStore& store, bool on) {
  if (on && store.binder.empty()) store.binder.assign(store.b.size());
  if (!on) store.binder.clear();
}

void set_bond_history(PairStore& store, bool on) {
  if (on && store.bond.empty()) store.bond.assign(store.b.size());
  if (!on) store.bond.clear();
}

void set_damping_record(PairStore& store, bool on) {
  if (on && store.damping.empty()) store.damping.assign(store.b.size(), Vec3::Zero());
  if (!on) store.damping = {};
}

}  // namespace asbal::dem
