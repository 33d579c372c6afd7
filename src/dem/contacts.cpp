// The contacts of the last cycle as the outputs see them: from the pair store after a cycle, from
// the contact list of a restored state before the first.
#include <stdexcept>

#include <fmt/format.h>

#include "dem/engine_impl.hpp"
#include "dem/law/pair_forces.hpp"

namespace asbal::dem {

// −1 where the pair has no binder bridge that can break, else the bond's stage.
int Engine::Impl::bond_view(int a, int b, const law::Bond& h) const {
  if (!(s.set.bond_strength > 0)) return -1;
  const SurfacePair& sp = s.set.pairs[s.p.surf_type[a] - 1][s.p.surf_type[b] - 1];
  const bool binder = BinderConstants{sp.bn.E1, sp.bn.eta1, sp.bn.E2, sp.bn.eta2}.active() ||
                      BinderConstants{sp.bs.E1, sp.bs.eta1, sp.bs.E2, sp.bs.eta2}.active() || sp.pn.active() ||
                      sp.ps.active();
  return binder ? static_cast<int>(h.stage) : -1;
}

// The same sums the pair loop formed: fn and fs of the law's result, force_on_b with damping.
ContactView Engine::Impl::store_view(int a, int k) const {
  const AggregateHistory h = store.agg.get(k);
  ContactView v;
  v.a = a;
  v.b = store.b[k];
  v.normal = h.normal;
  v.branch = h.distance * h.normal;
  v.gap = h.distance - (s.p.radius[v.a] + s.p.radius[v.b]);
  v.type = store.type(k);
  v.sliding = (store.flag[k] & kSliding) != 0;
  v.bond = bond_view(v.a, v.b, !store.law_state.empty() ? store.law_state[k].bond
                               : !store.bond.empty()    ? store.bond.get(k)
                                                        : law::Bond{});
  if (!store.law_out.empty()) {
    v.fn = store.law_out[k].fn;
    v.fs = store.law_out[k].fs;
    v.force_on_b = store.law_out[k].force_on_b;
    return v;
  }
  const bool binder = !store.binder.empty();
  v.fn = binder ? h.fn + store.binder.fn[k] : h.fn;
  v.fs = binder ? Vec3(h.fs + Vec3(store.binder.fsx[k], store.binder.fsy[k], store.binder.fsz[k])) : h.fs;
  const law::PairForce f = law::pair_force(v.fn, v.normal.x(), v.normal.y(), v.normal.z(), v.fs.x(), v.fs.y(), v.fs.z(),
                                           false, law::Damping());
  v.force_on_b = Vec3(f.fbx, f.fby, f.fbz);
  if (!store.damping.empty() && v.type == ContactType::TypeI) v.force_on_b += store.damping[k];
  return v;
}

ContactView Engine::Impl::list_view(int i) const {
  const Contacts& c = s.c;
  ContactView v;
  v.a = c.a[i];
  v.b = c.b[i];
  v.normal = c.normal[i];
  v.branch = c.branch[i];
  v.gap = c.gap[i];
  v.fn = c.fn[i];
  v.fs = c.fs[i];
  v.force_on_b = c.force_on_b[i];
  v.type = static_cast<ContactType>(c.type[i]);
  v.sliding = c.sliding[i] != 0;
  v.bond = bond_view(v.a, v.b, i < static_cast<int>(c.state.size()) ? c.state[i].bond : law::Bond{});
  return v;
}

void Engine::Impl::index_contacts() const {
  if (contact_index_valid) return;
  contact_pair.clear();
  for (int k = 0; k < store.size(); ++k)
    if (store.contact(k)) contact_pair.push_back(k);
  contact_index_valid = true;
}

int Engine::Impl::contact_count() const {
  if (!store_current) return s.c.size();
  index_contacts();
  return static_cast<int>(contact_pair.size());
}

ContactView Engine::Impl::contact(int i) const {
  if (!store_current) {
    if (i < 0 || i >= s.c.size()) throw std::out_of_range(fmt::format("contact {} does not exist", i));
    return list_view(i);
  }
  index_contacts();
  if (i < 0 || i >= static_cast<int>(contact_pair.size()))
    throw std::out_of_range(fmt::format("contact {} does not exist", i));
  return store_view(store.a[contact_pair[i]], contact_pair[i]);
}

Contacts Engine::Impl::contact_list() const {
  if (!store_current) return s.c;
  Contacts c;
  for_each_contact([&](const ContactView& v) {
    c.a.push_back(v.a);
    c.b.push_back(v.b);
    c.normal.push_back(v.normal);
    c.branch.push_back(v.branch);
    c.gap.push_back(v.gap);
    c.fn.push_back(v.fn);
    c.fs.push_back(v.fs);
    c.force_on_b.push_back(v.force_on_b);
    c.type.push_back(static_cast<std::int8_t>(v.type));
    c.sliding.push_back(v.sliding ? 1 : 0);
  });
  c.state.reserve(c.a.size());
  for (int a = 0; a < store.particles(); ++a)
    for (int k = store.first[a]; k < store.first[a + 1]; ++k)
      if (store.contact(k)) c.state.push_back(store.state(k));
  const long w = store.history_width;
  if (w > 0) {
    c.history_names = store.law_state.empty() ? prony_column_names(static_cast<int>(w)) : law->history_columns();
    for (int k = 0; k < store.size(); ++k)
      if (store.contact(k))
        for (long j = 0; j < w; ++j) c.history.push_back(store.history(k)[j * kHistoryBlock]);
  }
  return c;
}

void Engine::Impl::release_store() {
  if (store_current) s.c = contact_list();
  store = PairStore{};
  store_current = false;
  neighbours_valid = false;
  contact_index_valid = false;
}

}  // namespace asbal::dem
