// The whole state as bytes (native byte order): SAVE/RESTART wrap this in a checked file.
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

namespace {

// Format 05: the contact history by named columns (ContactState's, then the law's own or the
// built-in law's Prony branches), with the law's name and history version, the pairs' Prony
// binders, the bonds (BOND) and the time-step rule (TIMESTEP). Format 04 (the same without the
// rule) is read with the 1995 rule; formats 02 (fixed history, no names) and 03 (no Prony binders,
// no bonds) are refused by name.
constexpr char kMagic[8] = {'A', 'S', 'B', 'D', 'E', 'M', '0', '5'};
constexpr char kMagic04[8] = {'A', 'S', 'B', 'D', 'E', 'M', '0', '4'};
constexpr char kMagic02[8] = {'A', 'S', 'B', 'D', 'E', 'M', '0', '2'};
constexpr char kMagic03[8] = {'A', 'S', 'B', 'D', 'E', 'M', '0', '3'};

struct Writer {
  std::vector<std::uint8_t>& out;
  void raw(const void* p, std::size_t n) {
    const auto* b = static_cast<const std::uint8_t*>(p);
    out.insert(out.end(), b, b + n);
  }
  template <class T>
  void put(const T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      raw(&v, sizeof v);
    } else if constexpr (std::is_same_v<T, Vec3>) {
      raw(v.data(), 3 * sizeof(double));
    } else if constexpr (std::is_same_v<T, std::string>) {
      put(static_cast<std::uint64_t>(v.size()));
      raw(v.data(), v.size());
    } else {
      static_assert(sizeof(T) == 0, "no writer");
    }
  }
  template <class T, class A>
  void vec(const std::vector<T, A>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    for (const T& x : v) put(x);
  }
};

struct Reader {
  const std::vector<std::uint8_t>& in;
  std::size_t pos = 0;
  void raw(void* p, std::size_t n) {
    if (in.size() - pos < n) throw std::runtime_error("engine state: the data end too early (truncated?)");
    std::memcpy(p, in.data() + pos, n);
    pos += n;
  }
  template <class T>
  void get(T& v) {
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      raw(&v, sizeof v);
    } else if constexpr (std::is_same_v<T, Vec3>) {
      raw(v.data(), 3 * sizeof(double));
    } else if constexpr (std::is_same_v<T, std::string>) {
      std::uint64_t n = 0;
      get(n);
      if (n > in.size() - pos) throw std::runtime_error("engine state: a string runs past the end");
      v.assign(reinterpret_cast<const char*>(in.data() + pos), n);
      pos += n;
    } else {
      static_assert(sizeof(T) == 0, "no reader");
    }
  }
  template <class T, class A>
  void vec(std::vector<T, A>& v) {
    std::uint64_t n = 0;
    get(n);
    if (n > in.size() - pos) throw std::runtime_error("engine state: an array runs past the end");
    v.resize(n);
    for (T& x : v) get(x);
  }
};

// One function lists the fields for both directions, so writer and reader cannot drift apart.
template <class IO, class S, class F>
void fields(IO& io, S& s, F&& item, int format = 5) {
  auto& st = s.set;
  for (auto& z : st.sizes) {
    item(io, z.radius); item(io, z.density); item(io, z.hertz); item(io, z.shear_modulus); item(io, z.poisson);
  }
  for (auto& row : st.pairs)
    for (auto& q : row) {
      item(io, q.kn); item(io, q.ks);
      for (auto* b : {&q.bn, &q.bs}) { item(io, b->E1); item(io, b->eta1); item(io, b->E2); item(io, b->eta2); }
      for (auto* b : {&q.pn, &q.ps}) {
        item(io, b->n); item(io, b->k_inf);
        for (int j = 0; j < kMaxBinderTerms; ++j) { item(io, b->k[j]); item(io, b->tau[j]); }
      }
      item(io, q.mu_p); item(io, q.mu_a); item(io, q.coh_p); item(io, q.coh_a); item(io, q.lmin);
    }
  item(io, st.damp_frac); item(io, st.damp_freq); item(io, st.damp_mass); item(io, st.damp_stiff);
  item(io, st.fraction); item(io, st.gravity); item(io, st.gain); item(io, st.edmax); item(io, st.servo_mode);
  item(io, st.two_d); item(io, st.integration); item(io, st.constants_mode); item(io, st.binder_tension);
  item(io, st.bond_strength); item(io, st.bond_softening);
  if (format >= 5) item(io, st.time_step_rule);
  item(io, st.law_name); item(io, st.overlap_limit); item(io, st.capacity); item(io, st.nbox);
  item(io, s.cell); item(io, s.shear_step);
  for (auto& r : s.rate) item(io, r);
  for (auto& r : s.grid_rate) item(io, r);
  for (auto& r : s.applied_rate) item(io, r);
  for (auto& r : s.strain) item(io, r);
  for (int k = 0; k < 9; ++k) item(io, s.stress.data()[k]);
  item(io, s.cycle); item(io, s.time); item(io, s.last_dt);
}

template <class IO, class P>
void particle_fields(IO& io, P& p) {
  io.vec(p.pos); io.vec(p.vel); io.vec(p.spin); io.vec(p.force); io.vec(p.torque);
  io.vec(p.radius); io.vec(p.mass); io.vec(p.inertia); io.vec(p.size_type); io.vec(p.surf_type);
  io.vec(p.fixed); io.vec(p.disp_since_save); io.vec(p.rot_since_save); io.vec(p.rotation);
}

template <class IO, class C>
void contact_fields(IO& io, C& c) {
  io.vec(c.a); io.vec(c.b); io.vec(c.normal); io.vec(c.branch); io.vec(c.gap); io.vec(c.fn); io.vec(c.fs);
  io.vec(c.force_on_b); io.vec(c.type); io.vec(c.sliding);
}

// The contact law's history, field by field (no padding bytes in the stream), under these names.
static_assert(sizeof(ContactState) == 152, "ContactState changed: list its fields in history() below");
const std::vector<std::string> kStateColumns = {"fn_agg", "fs_agg", "fn_bind", "uk_n", "fs_bind", "uk_s", "last_normal",
                                                "last_type", "bond_stage", "bond_gap0", "bond_damage"};
template <class IO, class H, class F>
void history(IO& io, H& h, F&& item) {
  item(io, h.fn_agg); item(io, h.fs_agg); item(io, h.fn_bind); item(io, h.uk_n); item(io, h.fs_bind);
  item(io, h.uk_s); item(io, h.last_normal); item(io, h.last_type);
  item(io, h.bond.stage); item(io, h.bond.gap0); item(io, h.bond.damage);
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return "(" + s + ")";
}

}  // namespace

std::vector<std::uint8_t> Engine::serialize() const {
  const EngineState s = capture();
  std::vector<std::uint8_t> out;
  Writer w{out};
  w.raw(kMagic, sizeof kMagic);
  fields(w, s, [](Writer& io, const auto& v) { io.put(v); });
  std::ostringstream rng;
  rng << s.rng;
  w.put(rng.str());
  particle_fields(w, s.p);
  contact_fields(w, s.c);
  w.vec(kStateColumns);
  w.put(static_cast<std::uint64_t>(s.c.state.size()));
  for (const ContactState& cs : s.c.state) history(w, cs, [](Writer& io, const auto& v) { io.put(v); });
  w.put(impl_->law->name());
  w.put(static_cast<std::int32_t>(impl_->law->history_version()));
  w.vec(s.c.history_names);
  w.vec(s.c.history);
  return out;
}

void Engine::deserialize(const std::vector<std::uint8_t>& bytes) {
  EngineState s;
  Reader r{bytes};
  char magic[8];
  r.raw(magic, sizeof magic);
  if (std::memcmp(magic, kMagic02, sizeof magic) == 0)
    throw std::runtime_error(
        "engine state: format 02 (a fixed contact history without column names), written before this build; "
        "it reads format 04 or 05 (named history columns, the law's name and version, as format 03 had them, the "
        "pairs' Prony binders and the bonds): write the state again");
  if (std::memcmp(magic, kMagic03, sizeof magic) == 0)
    throw std::runtime_error(
        "engine state: format 03 (no Prony binders, no bonds), written before this build; it reads format 04 or 05 (the "
        "pairs' Prony binders and their branches in the history columns, the bonds): write the state again");
  const bool format04 = std::memcmp(magic, kMagic04, sizeof magic) == 0;
  if (!format04 && std::memcmp(magic, kMagic, sizeof magic) != 0)
    throw std::runtime_error("engine state: not an asbal engine state (bad magic or version)");
  fields(r, s, [](Reader& io, auto& v) { io.get(v); }, format04 ? 4 : 5);
  if (s.set.time_step_rule != TimeStepRule::Asbal1995 && s.set.time_step_rule != TimeStepRule::Total)
    throw std::runtime_error(fmt::format("engine state: time-step rule {} (expected 0 or 1)",
                                         static_cast<int>(s.set.time_step_rule)));
  for (const auto& row : s.set.pairs)
    for (const SurfacePair& q : row)
      for (const PronyBinder* b : {&q.pn, &q.ps})
        if (b->n < 0 || b->n > kMaxBinderTerms)
          throw std::runtime_error(fmt::format("engine state: a Prony binder of {} terms (expected 0..{})", b->n,
                                               kMaxBinderTerms));
  std::string rng;
  r.get(rng);
  std::istringstream is(rng);
  is >> s.rng;
  if (!is) throw std::runtime_error("engine state: the random generator state is malformed");
  particle_fields(r, s.p);
  contact_fields(r, s.c);
  std::vector<std::string> columns;
  r.vec(columns);
  if (columns != kStateColumns)
    throw std::runtime_error("engine state: the contact state has columns " + joined(columns) + ", this build " +
                             joined(kStateColumns));
  std::uint64_t n = 0;
  r.get(n);
  if (n != s.c.a.size()) throw std::runtime_error("engine state: contact arrays disagree in length");
  s.c.state.resize(n);
  for (ContactState& cs : s.c.state) history(r, cs, [](Reader& io, auto& v) { io.get(v); });
  std::string law_name;
  std::int32_t version = 0;
  r.get(law_name);
  r.get(version);
  r.vec(s.c.history_names);
  r.vec(s.c.history);
  if (s.c.history.size() != n * s.c.history_names.size())
    throw std::runtime_error("engine state: the law's history columns disagree with the contacts in length");
  // the law that will continue these contacts (restore() picks it by name) must keep the same history
  const std::shared_ptr<const ContactLaw> law =
      law_name == impl_->law->name() ? impl_->law : std::shared_ptr<const ContactLaw>(make_contact_law(law_name));
  // (the built-in law's columns are its Prony branches, as many as the pair types in use need)
  const std::vector<std::string> expected =
      law_name == "asbal" ? prony_column_names(static_cast<int>(s.c.history_names.size())) : law->history_columns();
  // (the built-in law's version 1 differs only in the Prony columns' layout)
  const bool same_version = version == law->history_version() ||
                            (law_name == "asbal" && version == 1 && s.c.history_names.empty());
  if (!same_version || s.c.history_names != expected)
    throw std::runtime_error(fmt::format(
        "engine state: contact law '{}' history version {} with columns {}; this build's '{}' is version {} with "
        "columns {}",
        law_name, version, joined(s.c.history_names), law_name, law->history_version(), joined(expected)));
  if (law_name != s.set.law_name)
    throw std::runtime_error("engine state: the contacts' law '" + law_name + "' is not the settings' law '" +
                             s.set.law_name + "'");
  if (r.pos != bytes.size()) throw std::runtime_error("engine state: trailing bytes after the state");
  const auto np = s.p.pos.size();
  for (std::size_t len : {s.p.vel.size(), s.p.radius.size(), s.p.fixed.size(), s.p.rotation.size()})
    if (len != np) throw std::runtime_error("engine state: particle arrays disagree in length");
  restore(s);
}

}  // namespace asbal::dem
