// The engine's life and reads: START, CYCLE, PROBE, PLOT SAVE, RESET, the measurement, the state.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "deck/commands.hpp"
#include "deck/interpreter.hpp"

namespace asbal::python {

void PyEngine::check_no_views(const char* what) const {
  if (live_views > 0)
    throw std::runtime_error(fmt::format(
        "{}: the particle arrays would move, and {} view(s) of them are alive: delete the views first "
        "(or take copies: particles(copy=True))", what, live_views));
}

namespace {

dem::ProbeComponent probe_component(const std::string& given) {
  const auto& a = deck::spec_of(deck::CommandId::Probe).forms.at(0).args.at(0);
  const deck::KeywordMatch m = deck::match_keyword(given, a.keywords);
  if (m.index < 0)
    throw py::value_error(fmt::format("PROBE: argument 'strain': expected one of "
                                      "E11|E22|E33|E12|E23|E31|E1M2|E2M3|E3M1, got '{}'", given));
  return static_cast<dem::ProbeComponent>(m.index);  // the keyword list is in ProbeComponent order
}

}  // namespace

void bind_engine(py::module_& m, py::class_<PyEngine>& c) {
  using E = PyEngine;
  m.attr("DEFAULT_SEED") = deck::kDefaultSeed;
  c.def(py::init([](double x, double y, double z, long nbox, long nball, std::uint64_t seed) {
          if (nbox < 0 || nball < 0)
            throw py::value_error(fmt::format("START: argument '{}': expected a count (an integer >= 0), got '{}'",
                                              nbox < 0 ? "nbox" : "nball", nbox < 0 ? nbox : nball));
          return new PyEngine{dem::Engine(x, y, z, static_cast<int>(nbox), static_cast<int>(nball), seed)};
        }),
        py::arg("xmax"), py::arg("ymax"), py::arg("zmax"), py::arg("nbox"), py::arg("nball"),
        py::arg("seed") = deck::kDefaultSeed, "START xmax ymax zmax nbox nball (the deck's default seed 1995).");

  c.def("cycle",
        [](E& e, long n, std::optional<double> s0, std::optional<double> s11, std::optional<double> s22,
           std::optional<double> s33, std::optional<double> s1ms2) {
          if (n < 0) throw py::value_error(fmt::format("CYCLE: argument 'n': expected a count (an integer >= 0), got '{}'", n));
          dem::ServoTargets t{s0, s11, s22, s33, s1ms2};
          py::gil_scoped_release unlocked;
          e.engine.cycle(n, t);
        },
        py::arg("n"), py::kw_only(), py::arg("s0") = py::none(), py::arg("s11") = py::none(),
        py::arg("s22") = py::none(), py::arg("s33") = py::none(), py::arg("s1ms2") = py::none(), R"doc(
CYCLE n [S0=v] [S11=v] [S22=v] [S33=v] [S1MS2=v]: n cycles, the servo holding the given stresses
(stress unit of the deck, tension positive). The GIL is released while the cycles run. A numerical
guard raises NumericalError (.cycle, .particle, .contact; particle and contact 0-based or None).)doc");
  c.def("probe",
        [](E& e, const std::string& component, double increment, long cycles) {
          const dem::ProbeComponent k = probe_component(component);
          py::gil_scoped_release unlocked;
          return e.engine.probe(k, increment, cycles);
        },
        py::arg("strain"), py::arg("increment") = 1e-4, py::arg("cycles") = 500,
        "PROBE E11|E22|E33|E12|E1M2|E2M3|E3M1: the modulus dσ/dε (stress unit) of a small strain increment; the "
        "state is restored afterwards.");
  c.def("plot_save", [](E& e) { e.engine.plot_save(); }, "PLOT SAVE: the reference for displacements and rotations.");
  c.def("reset", [](E& e) { e.engine.reset_rotations(); }, "RESET: the particles' rotations to zero.");
  c.def("zero_strains", [](E& e) { e.engine.zero_strains(); }, "The strain reference := now (the cell is kept).");

  c.def("measure", [](const E& e) { return measurement_dict(e.engine.measure()); }, R"doc(
The measurement at the end of the last cycle as a dict, keyed as the columns of a run's CSV (see
csv_columns() for units): cycle, time, lx ly lz, e11 e22 e33 ev ed, s11 ... s31, s0, q, sp1..sp3,
vma, coord, n_type1, n_type2, sliding, ke, dt, n_contacts, n_force, n_sliding, s1ms2, ed11 ... ed12,
max_disp, max_rot, max_overlap; plus shear_step.)doc");
  c.def("time_step", [](const E& e) { return e.engine.time_step(); }, "Δt (s) of the next cycle.");
  c.def("time_step_check", [](const E& e) {
      const dem::Engine::TimeStepCheck t = e.engine.time_step_check();
      py::dict d;
      d["dt"] = t.dt;
      d["k_max"] = t.k_max;
      d["k_total"] = t.k_total;
      d["fraction"] = t.fraction;
      d["effective_fraction"] = t.effective_fraction;
      d["safe_fraction"] = t.safe_fraction;
      d["unsafe"] = t.unsafe;
      return d;
    }, "The step against every binder's stiffness (docs/model.md §6): dt (s), k_max (the rule's stiffness), "
       "k_total (every binder's instantaneous stiffness counted), fraction, effective_fraction = fraction "
       "sqrt(k_total/k_max), safe_fraction and unsafe (effective_fraction above it; `asbal run` warns).");
  c.def_property_readonly("particle_count", [](const E& e) { return e.engine.particle_count(); });
  c.def_property_readonly("capacity", [](const E& e) { return e.engine.capacity(); }, "nball of START");
  c.def_property_readonly("contact_count", [](const E& e) { return e.engine.contact_count(); });
  c.def_property_readonly("cycle_count", [](const E& e) { return e.engine.cycle_count(); });
  c.def_property_readonly("time", [](const E& e) { return e.engine.time(); }, "simulated time (s)");
  c.def_property_readonly("cell", [](const E& e) {
    const dem::Vec3 l = e.engine.cell();
    return py::make_tuple(l.x(), l.y(), l.z());
  }, "the cell edges (lx, ly, lz)");

  c.def("serialize", [](const E& e) {
    const auto b = e.engine.serialize();
    return py::bytes(reinterpret_cast<const char*>(b.data()), b.size());
  }, "The whole state as bytes (a bitwise continuation: Engine.deserialize gives the same future).");
  c.def_static("deserialize", [](const py::bytes& b) {
    const std::string s = b;
    auto* e = new PyEngine{dem::Engine(1.0, 1.0, 1.0, 1, 1, deck::kDefaultSeed)};
    try {
      e->engine.deserialize(std::vector<std::uint8_t>(s.begin(), s.end()));
    } catch (...) {
      delete e;
      throw;
    }
    return e;
  }, py::arg("data"), py::return_value_policy::take_ownership, "A new Engine from serialize()'s bytes.");
  c.def("copy", [](const E& e) { return new PyEngine{e.engine}; }, py::return_value_policy::take_ownership,
        "An independent copy of the engine (its whole state).");
  c.def("__copy__", [](const E& e) { return new PyEngine{e.engine}; }, py::return_value_policy::take_ownership);
  c.def("__deepcopy__", [](const E& e, py::dict) { return new PyEngine{e.engine}; }, py::arg("memo"),
        py::return_value_policy::take_ownership);
  c.def("__repr__", [](const E& e) {
    const dem::Vec3 l = e.engine.cell();
    return fmt::format("<asbal.Engine {} particles in {:g} x {:g} x {:g}, cycle {}>", e.engine.particle_count(), l.x(),
                       l.y(), l.z(), e.engine.cycle_count());
  });
}

}  // namespace asbal::python
