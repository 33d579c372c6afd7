// The deck's commands as Engine methods: the same names, the arguments in the deck's order, and the
// deck's checks, driven by the deck's own command table (deck/commands.cpp), so that a wrong value
// is refused with the words of `asbal run` ("RADIUS: argument 'isize': expected a size type 1-5, got
// '7'"). Every call on the engine's setters is in this file.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <span>
#include <vector>

#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "deck/commands.hpp"

namespace asbal::python {

namespace {

using deck::ArgKind;
using deck::CommandId;
using deck::Keyword;

// A Prony element from a dict k, tau[, k_inf] (asbal.temperature.prony_binder's form; n is implied).
dem::PronyBinder prony_of(const py::dict& d, const char* direction) {
  dem::PronyBinder p;
  if (d.empty()) return p;
  const auto k = d.contains("k") ? d["k"].cast<std::vector<double>>() : std::vector<double>{};
  const auto tau = d.contains("tau") ? d["tau"].cast<std::vector<double>>() : std::vector<double>{};
  if (k.size() != tau.size())
    throw py::value_error(fmt::format("PRONY ({}): k has {} terms and tau {}; expected the same count", direction,
                                      k.size(), tau.size()));
  if (k.size() > static_cast<std::size_t>(dem::kMaxBinderTerms))
    throw py::value_error(fmt::format("PRONY ({}): {} terms; expected at most {}", direction, k.size(),
                                      dem::kMaxBinderTerms));
  p.n = static_cast<int>(k.size());
  std::copy(k.begin(), k.end(), p.k.begin());
  std::copy(tau.begin(), tau.end(), p.tau.begin());
  if (d.contains("k_inf")) p.k_inf = d["k_inf"].cast<double>();
  return p;
}

// Checks values against the deck's argument kinds of the command's form; throws ValueError.
void check(CommandId id, std::initializer_list<double> values, std::size_t form = 0, long nball = 0) {
  const deck::CommandSpec& spec = deck::spec_of(id);
  const auto& args = spec.forms.at(form).args;
  std::size_t k = 0;
  for (double v : values) {
    const deck::ArgSpec& a = args.at(k++);
    const bool integral = std::isfinite(v) && v == std::floor(v);
    std::string what;
    switch (a.kind) {
      case ArgKind::Real:
        if (!std::isfinite(v)) what = "a number";
        break;
      case ArgKind::Count:
        if (!integral || v < 0) what = "a count (an integer >= 0)";
        break;
      case ArgKind::Int:
        if (!integral) what = "an integer";
        break;
      case ArgKind::SizeType:
        if (!integral || v < 1 || v > 5) what = "a size type 1-5";
        break;
      case ArgKind::SurfType:
        if (!integral || v < 1 || v > 5) what = "a surface type 1-5";
        break;
      case ArgKind::Flag:
        if (v != 0 && v != 1) what = "0 or 1";
        break;
      case ArgKind::Address:
      case ArgKind::AddressOrAll:
        if (!integral || v < 1) what = "a particle address (an integer >= 1)";
        else if (nball > 0 && v > static_cast<double>(nball)) what = fmt::format("a particle address 1-{} (nball of START)", nball);
        break;
      default:
        break;
    }
    if (!what.empty())
      throw py::value_error(fmt::format("{}: argument '{}': expected {}, got '{:g}'", spec.name, a.name, what, v));
  }
}

// A keyword of the deck, matched as the deck matches it (lexer.hpp); empty when none matches.
std::string match(std::span<const Keyword> keywords, const std::string& given) {
  const deck::KeywordMatch m = deck::match_keyword(given, keywords);
  return m.index >= 0 ? std::string(keywords[static_cast<std::size_t>(m.index)].name) : std::string();
}

// The keyword argument of a command (BINDER EXACT, TENSION ON, ...); throws ValueError naming the choices.
std::string keyword(CommandId id, const std::string& given) {
  const deck::CommandSpec& spec = deck::spec_of(id);
  const deck::ArgSpec& a = spec.forms.at(0).args.at(0);
  std::string name = match(a.keywords, given);
  if (!name.empty()) return name;
  std::string names;
  for (const auto& kw : a.keywords) names += (names.empty() ? "" : "|") + std::string(kw.name);
  throw py::value_error(fmt::format("{}: argument '{}': expected one of {}, got '{}'", spec.name, a.name, names, given));
}

bool keyword_all(const std::string& given) {
  return match(deck::spec_of(CommandId::Fix).forms.at(0).args.at(6).keywords, given) == "ALL";
}

std::array<bool, 6> flags6(CommandId id, const std::array<int, 6>& f) {
  check(id, {double(f[0]), double(f[1]), double(f[2]), double(f[3]), double(f[4]), double(f[5])});
  std::array<bool, 6> b{};
  for (std::size_t k = 0; k < 6; ++k) b[k] = f[k] != 0;
  return b;
}

}  // namespace

void bind_engine_setters(py::class_<PyEngine>& c) {
  using E = PyEngine;
  using C = CommandId;
  c.def("radius", [](E& e, double r, int isize) {
      check(C::Radius, {r, double(isize)});
      e.engine.set_radius(isize, r);
    }, py::arg("r"), py::arg("isize"), "RADIUS r isize: the radius of size type isize (1..5), length unit.");
  c.def("density", [](E& e, double d, int isize) {
      check(C::Density, {d, double(isize)});
      e.engine.set_density(isize, d);
    }, py::arg("d"), py::arg("isize"), "DENSITY d isize: the (mass-scaled) density of size type isize.");
  c.def("generate", [](E& e, long n, int isize, int isurf) {
      check(C::Generate, {double(n), double(isize), double(isurf)});
      e.check_no_views("GENERATE");
      e.engine.generate(static_cast<int>(n), isize, isurf);
    }, py::arg("n"), py::arg("isize"), py::arg("isurf"),
    "GENERATE n isize isurf: n particles at uniform random, non-overlapping places (give larger sizes first).");
  c.def("generate_seed", [](E& e, long n) {
      check(C::Generate, {0.0, double(n)}, 1);
      e.engine.discard_random(n);
    }, py::arg("n"), "GENERATE SEED n: discards n draws of the random generator.");
  c.def("create", [](E& e, double x, double y, double z, int isize, int isurf) {
      check(C::Create, {x, y, z, double(isize), double(isurf)});
      e.check_no_views("CREATE");
      return e.engine.create({x, y, z}, isize, isurf);
    }, py::arg("x"), py::arg("y"), py::arg("z"), py::arg("isize"), py::arg("isurf"),
    "CREATE x y z isize isurf: one particle; returns its index (0-based; the deck's address is index + 1).");
  c.def("normal", [](E& e, double akn, int i, int j, double e1, double l1, double e2, double l2) {
      check(C::Normal, {akn, double(i), double(j), e1, l1, e2, l2});
      e.engine.set_normal(i, j, akn, {e1, l1, e2, l2});
    }, py::arg("akn"), py::arg("isurf"), py::arg("jsurf"), py::arg("askn1"), py::arg("lamn1"), py::arg("askn2"),
    py::arg("lamn2"), "NORMAL: aggregate normal stiffness akn and the binder's Burgers constants (E1 eta1 E2 eta2) "
    "for surface types isurf, jsurf.");
  c.def("shear", [](E& e, double aks, int i, int j, double e1, double l1, double e2, double l2) {
      check(C::Shear, {aks, double(i), double(j), e1, l1, e2, l2});
      e.engine.set_shear(i, j, aks, {e1, l1, e2, l2});
    }, py::arg("aks"), py::arg("isurf"), py::arg("jsurf"), py::arg("aks1"), py::arg("lams1"), py::arg("aks2"),
    py::arg("lams2"), "SHEAR: aggregate shear stiffness and the binder's shear Burgers constants.");
  c.def("friction", [](E& e, double amu, int i, int j, double asmu) {
      check(C::Friction, {amu, double(i), double(j), asmu});
      e.engine.set_friction(i, j, amu, asmu);
    }, py::arg("amu"), py::arg("isurf"), py::arg("jsurf"), py::arg("asmu"),
    "FRICTION amu isurf jsurf asmu: particle and asphalt friction coefficients.");
  c.def("cohesion", [](E& e, double coh, int i, int j, double acoh, std::optional<double> dmin) {
      check(C::Cohesion, {coh, double(i), double(j), acoh, dmin.value_or(0.0)});
      // dmin omitted (as Example 2's first COHESION): Lmin keeps its value, as in the deck
      const double lmin = dmin ? *dmin : e.engine.surface_pair(i, j).lmin;
      e.engine.set_cohesion(i, j, coh, acoh, lmin);
    }, py::arg("coh"), py::arg("itype"), py::arg("jtype"), py::arg("acoh"), py::arg("dmin") = py::none(),
    "COHESION coh itype jtype acoh [dmin]: particle and asphalt cohesion, and Lmin (kept when omitted).");
  c.def("hertz", [](E& e, double g, double nu, int isize) {
      check(C::Hertz, {g, nu, double(isize)});
      e.engine.set_hertz(isize, g, nu);
    }, py::arg("gmod"), py::arg("poiss"), py::arg("isize"), "HERTZ gmod poiss isize: Hertz–Mindlin aggregate contacts.");
  c.def("damping", [](E& e, double frac, double freq, long imass, long istiff) {
      check(C::Damping, {frac, freq, double(imass), double(istiff)});
      e.engine.set_damping(frac, freq, imass == 0, istiff == 0);
    }, py::arg("frac"), py::arg("freq"), py::arg("imass"), py::arg("istiff"),
    "DAMPING frac freq imass istiff: Rayleigh damping; imass = 0 / istiff = 0 switch the mass- / "
    "stiffness-proportional part on (as the deck).");
  c.def("fraction", [](E& e, double f) {
      check(C::Fraction, {f});
      e.engine.set_fraction(f);
    }, py::arg("f"), "FRACTION f: the time step as a fraction of the critical one.");
  c.def("gravity", [](E& e, double gx, double gy, double gz) {
      check(C::Gravity, {gx, gy, gz});
      e.engine.set_gravity({gx, gy, gz});
    }, py::arg("gx"), py::arg("gy"), py::arg("gz"), "GRAVITY gx gy gz (length/s^2).");
  c.def("grid", [](E& e, double a, double b, double cc, double d, double f, double g) {
      check(C::Grid, {a, b, cc, d, f, g});
      e.engine.set_grid(a, b, cc, d, f, g);
    }, py::arg("ed11"), py::arg("ed22"), py::arg("ed33"), py::arg("ed12"), py::arg("ed23"), py::arg("ed31"),
    "GRID: the cell's strain rates (1/s; ed12 the tensor component).");
  c.def("gain", [](E& e, double g, double edmax) {
      check(C::Gain, {g, edmax});
      e.engine.set_gain(g, edmax);
    }, py::arg("g"), py::arg("edmax"), "GAIN g edmax: the stress servo's gain and largest strain rate.");
  c.def("mode", [](E& e, int mode) {
      check(C::Mode, {double(mode)});
      e.engine.set_servo_mode(mode ? dem::ServoMode::Direct : dem::ServoMode::Incremental);
    }, py::arg("mode"), "MODE 0|1: the servo mode.");
  c.def("fix", [](E& e, int ix, int iy, int iz, int irx, int iry, int irz, py::object iadd) {
      auto f = flags6(C::Fix, {ix, iy, iz, irx, iry, irz});
      if (py::isinstance<py::str>(iadd)) {
        if (keyword_all(iadd.cast<std::string>())) return e.engine.fix_all(f);
        throw py::value_error(fmt::format("FIX: argument 'iadd': expected a particle address (an integer >= 1) or ALL, got '{}'",
                                          iadd.cast<std::string>()));
      }
      const long addr = iadd.cast<long>();
      check(C::Fix, {0, 0, 0, 0, 0, 0, double(addr)}, 0, e.engine.capacity());
      if (addr > e.engine.particle_count())
        throw py::value_error(fmt::format("particle address {} does not exist ({} particles)", addr, e.engine.particle_count()));
      e.engine.fix(static_cast<int>(addr - 1), f);
    }, py::arg("ix"), py::arg("iy"), py::arg("iz"), py::arg("irx"), py::arg("iry"), py::arg("irz"), py::arg("iadd"),
    "FIX ix iy iz irx iry irz iadd|ALL: hold velocity / spin components (1 = held) of particle address iadd "
    "(1-based, as the deck) or of every particle (\"ALL\").");
  c.def("zero", [](E& e) { e.engine.zero_velocities(); }, "ZERO: the particles' translational velocities to zero.");
  c.def("two_d", [](E& e) { e.engine.set_2d(true); }, "2-D: motion in the x-y plane only.");
  c.def("binder", [](E& e, const std::string& how) {
      e.engine.set_binder_integration(keyword(C::Binder, how) == "EXACT" ? dem::BinderIntegration::Exact
                                                                         : dem::BinderIntegration::Asbal1995);
    }, py::arg("integration"), "BINDER EXACT|ASBAL1995: how the binder element is integrated.");
  c.def("constants", [](E& e, const std::string& how) {
      e.engine.set_constants_mode(keyword(C::Constants, how) == "FILM" ? dem::ConstantsMode::FromBinderFilm
                                                                      : dem::ConstantsMode::AsGiven);
    }, py::arg("mode"), "CONSTANTS AS-GIVEN|FILM: binder contact constants as given or from the binder film.");
  c.def("timestep", [](E& e, const std::string& rule) {
      e.engine.set_time_step_rule(keyword(C::Timestep, rule) == "TOTAL" ? dem::TimeStepRule::Total
                                                                        : dem::TimeStepRule::Asbal1995);
    }, py::arg("rule"), "TIMESTEP ASBAL1995|TOTAL: k_max of the time step counts a Burgers binder given "
    "AS-GIVEN too (TOTAL), or not (ASBAL1995, the 1995 rule and the default).");
  c.def("tension", [](E& e, py::object on) {
      const bool b = py::isinstance<py::str>(on) ? keyword(C::Tension, on.cast<std::string>()) == "ON" : on.cast<bool>();
      e.engine.set_binder_tension(b);
    }, py::arg("on"), "TENSION ON|OFF (or True/False): binder contacts carry tension.");
  c.def("bond", [](E& e, double strength, double softening) {
      check(C::Bond, {strength, softening});
      if (strength > 0 && !e.engine.settings().binder_tension)
        throw std::invalid_argument("BOND: a tensile strength needs binder tension; call tension(True) first");
      e.engine.set_bond(strength, softening);
    }, py::arg("strength"), py::arg("softening"),
    "BOND strength softening: binder bridges break at strength (Pa, on the binder area) after softening "
    "over `softening` (mm); needs tension(True).");
  c.def("binder_prony", [](E& e, int i, int j, const py::dict& normal, const py::dict& shear) {
      e.engine.set_binder_prony(i, j, prony_of(normal, "normal"), prony_of(shear, "shear"));
    }, py::arg("isurf"), py::arg("jsurf"), py::arg("normal"), py::arg("shear"),
    "A Prony binder in place of the pair's Burgers element (what TEMPERATURE sets from a Prony BMODEL): "
    "each direction a dict k (strengths), tau (relaxation times, s), k_inf (equilibrium spring, default 0) "
    "as asbal.temperature.prony_binder gives it; strengths in Pa with CONSTANTS FILM, force/length "
    "otherwise; an empty dict is no element in that direction. At most 32 terms.");
  c.def("seed", [](E& e, long n) {
      check(C::Seed, {double(n)});
      e.check_no_views("SEED");
      e.engine.set_seed(static_cast<std::uint64_t>(n));
    }, py::arg("n"), "SEED n: re-seed the random generator (GENERATE's places).");
  c.def("set_threads", [](E& e, int n) { e.engine.set_threads(n); }, py::arg("n"),
        "OpenMP threads of the engine (results do not depend on it).");
  c.def("set_contact_law", [](E& e, const std::string& name) { e.engine.set_contact_law(name); }, py::arg("name"),
        "The contact law by name (default \"asbal\").");
  c.def("set_overlap_limit", [](E& e, double f) { e.engine.set_overlap_limit(f); }, py::arg("fraction_of_radius"),
        "The guard on overlap depth, as a fraction of the smaller radius (default 0.5).");
  c.def("set_velocity", [](E& e, int i, const std::array<double, 3>& v, const std::array<double, 3>& w) {
      e.engine.set_velocity(i, {v[0], v[1], v[2]}, {w[0], w[1], w[2]});
    }, py::arg("index"), py::arg("velocity"), py::arg("spin"),
    "The fluctuating velocity and spin of particle index (0-based).");
}

}  // namespace asbal::python
