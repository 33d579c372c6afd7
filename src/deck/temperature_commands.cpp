#include "deck/temperature_commands.hpp"

#include <filesystem>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace asbal::deck {

namespace {

namespace fs = std::filesystem;

bool has_binder(const dem::SurfacePair& p) {
  auto on = [](const rheology::Burgers& b) { return b.E1 > 0 && b.eta1 > 0 && b.E2 > 0 && b.eta2 > 0; };
  return on(p.bn) || on(p.bs) || p.pn.active() || p.ps.active();
}

std::pair<int, int> pair_of(const Command& c, std::size_t k) {
  const int i = static_cast<int>(c.integer(k)), j = static_cast<int>(c.integer(k + 1));
  return {std::min(i, j), std::max(i, j)};
}

// What TEMPERATURE sets on one pair's binder, computed before anything is set.
struct BinderUpdate {
  std::pair<int, int> pair;
  bool prony = false;
  dem::PronyBinder pn, ps;
  rheology::Burgers bn{}, bs{};
  std::string note;
};

rheology::Burgers times(const rheology::Burgers& b, double f) { return {b.E1 * f, b.eta1 * f, b.E2 * f, b.eta2 * f}; }

BinderUpdate binder_update(const TemperatureBinder& b, std::pair<int, int> pair, double T, bool film) {
  BinderUpdate u;
  u.pair = pair;
  const double fn = b.contact_factor(false, film), fs = b.contact_factor(true, film);
  if (b.prony()) {
    const rheology::PronySeries s = b.prony_at(T);
    u.prony = true;
    u.pn = prony_binder(s, fn);
    u.ps = prony_binder(s, fs);
    u.note = fmt::format("pair {} {}: Prony binder, {} terms, times x 10^{:.6g}", pair.first, pair.second, u.pn.n,
                         b.log_shift(T));
  } else {
    const rheology::Burgers m = b.burgers_at(T);
    u.bn = times(m, fn);
    u.bs = times(m, fs);
    u.note = fmt::format("pair {} {}: Burgers binder E1 {:.6g} L1 {:.6g} E2 {:.6g} L2 {:.6g} (Pa, Pa s){}", pair.first,
                         pair.second, m.E1, m.eta1, m.E2, m.eta2,
                         b.kind == TemperatureBinder::Kind::isotherms ? ", the isotherm's 2PM fit (Appendix H)" : "");
  }
  return u;
}

}  // namespace

std::string TemperatureSettings::load(const dem::Engine& e, const Command& c, const std::string& deck_dir) {
  fs::path file(c.words.at(0));
  if (file.is_relative()) file = fs::path(deck_dir) / file;
  auto b = std::make_shared<TemperatureBinder>(c.id == CommandId::Isotherms ? load_isotherms(file.string())
                                                                            : load_binder_model(file.string()));
  if (const double* v = c.setting("LN")) b->length_n = *v;
  if (const double* v = c.setting("LS")) b->length_s = *v;
  if (const double* v = c.setting("MASTIC")) b->mastic = *v;
  if (const double* v = c.setting("DIGITS")) b->digits = static_cast<int>(*v);
  if (b->length_n.has_value() != b->length_s.has_value())
    throw std::invalid_argument("expected both LN and LS (the lengths of the normal and the shear binder) or neither");
  std::vector<Pair> pairs;
  if (c.num.size() >= 2) {
    pairs.push_back(pair_of(c, 0));
  } else {
    for (int i = 1; i <= dem::kTypes; ++i)
      for (int j = i; j <= dem::kTypes; ++j)
        if (has_binder(e.surface_pair(i, j))) pairs.emplace_back(i, j);
    if (pairs.empty())
      throw std::invalid_argument("no surface pair has a binder yet (NORMAL/SHEAR binder constants): expected "
                                  "NORMAL and SHEAR first, or the pair as isurf jsurf");
  }
  std::string which;
  for (const Pair& p : pairs) {
    binders_[p] = b;
    which += fmt::format(" {} {},", p.first, p.second);
  }
  which.pop_back();
  return fmt::format("{}: {} for the pair(s){}", file.string(),
                     b->kind == TemperatureBinder::Kind::isotherms ? "measured isotherms (the dissertation's route)"
                     : b->prony() ? fmt::format("Prony series of {} terms at {:g} C", b->model.prony.terms.size(),
                                                b->model.reference_C)
                                  : fmt::format("Burgers element at {:g} C", b->model.reference_C),
                     which);
}

void TemperatureSettings::cohesion_law(const Command& c) {
  CohesionLaw law{c.real(0), c.real(3), c.real(4)};
  law.validate();
  cohesion_[pair_of(c, 1)] = law;
}

void TemperatureSettings::expansion(const Command& c) {
  ExpansionLaw law{c.real(0), c.real(1)};
  if (const double* v = c.setting("DECIMALS")) law.decimals = static_cast<int>(*v);
  law.validate();
  expansion_ = law;
}

std::string TemperatureSettings::apply(dem::Engine& e, const Command& c) const {
  const double T = c.real(0);
  check_temperature(T, "T");
  const bool all = c.words.empty();
  const bool want_binder = all || c.has_word("BINDER"), want_cohesion = all || c.has_word("COHESION"),
             want_radii = all || c.has_word("RADII");
  if (want_binder && binders_.empty())
    throw std::invalid_argument("no binder model: expected BMODEL or ISOTHERMS before TEMPERATURE (or TEMPERATURE T "
                                "COHESION / RADII alone)");
  if (c.has_word("COHESION") && cohesion_.empty()) throw std::invalid_argument("COHESION: expected COHLAW before it");
  if (c.has_word("RADII") && !expansion_) throw std::invalid_argument("RADII: expected EXPANSION before it");
  const bool film = e.settings().constants_mode == dem::ConstantsMode::FromBinderFilm;
  std::vector<BinderUpdate> binders;
  if (want_binder)
    for (const auto& [pair, b] : binders_) {
      try {
        binders.push_back(binder_update(*b, pair, T, film));
      } catch (const std::exception& x) {
        throw std::invalid_argument(fmt::format("{} (pair {} {}): {}", b->file, pair.first, pair.second, x.what()));
      }
    }
  std::vector<std::pair<Pair, double>> cohesion;
  if (want_cohesion)
    for (const auto& [pair, law] : cohesion_) cohesion.emplace_back(pair, law.at(T));
  std::string log = fmt::format("TEMPERATURE {:g} C:", T);
  for (const BinderUpdate& u : binders) {
    const auto [i, j] = u.pair;
    const dem::SurfacePair& p = e.surface_pair(i, j);
    if (u.prony) {
      e.set_binder_prony(i, j, u.pn, u.ps);
    } else {
      e.set_binder_prony(i, j, {}, {});  // a Burgers binder: no Prony series in the way
      e.set_normal(i, j, p.kn, u.bn);
      e.set_shear(i, j, p.ks, u.bs);
    }
    log += " " + u.note + ";";
  }
  for (const auto& [pair, acoh] : cohesion) {
    const dem::SurfacePair& p = e.surface_pair(pair.first, pair.second);
    e.set_cohesion(pair.first, pair.second, p.coh_p, acoh, p.lmin);
    log += fmt::format(" pair {} {}: binder cohesion {:.6g} Pa;", pair.first, pair.second, acoh);
  }
  if (want_radii && expansion_) {
    for (int k = 1; k <= dem::kTypes; ++k) {
      const double r = r_ref_[static_cast<std::size_t>(k - 1)];
      if (r > 0) e.set_radius(k, expansion_->radius(r, T));
    }
    log += fmt::format(" radii x {:.9g} (RADIUS at {:g} C);", expansion_->factor(T), expansion_->Tref_C);
  }
  log.pop_back();
  return log;
}

}  // namespace asbal::deck
