// The binder, cohesion and radii at a temperature (asbal._core.temperature): the computation behind the
// deck's BMODEL, ISOTHERMS, COHLAW, EXPANSION and TEMPERATURE (src/deck/temperature.hpp), for scripts
// that set an Engine themselves. Pa, Pa·s, s, °C.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "deck/temperature.hpp"

namespace asbal::python {

namespace {

namespace d = asbal::deck;

py::dict prony_dict(const dem::PronyBinder& p) {
  py::dict o;
  o["n"] = p.n;
  o["k"] = std::vector<double>(p.k.begin(), p.k.begin() + p.n);
  o["tau"] = std::vector<double>(p.tau.begin(), p.tau.begin() + p.n);
  o["k_inf"] = p.k_inf;
  return o;
}

}  // namespace

void bind_temperature(py::module_& parent) {
  py::module_ m = parent.def_submodule("temperature", "The binder, its cohesion and the radii at a temperature "
                                                      "(docs/model.md §10; the deck's TEMPERATURE).");
  m.attr("min_C") = d::kMinTemperatureC;
  m.attr("max_C") = d::kMaxTemperatureC;

  m.def("dissertation_burgers", &d::dissertation_burgers, py::arg("sweep"), py::arg("T_C"),
        "The dissertation's route (Appendix H): the isotherm at T fitted by the 2PM exact at its first two "
        "frequencies (PACE's convention) as a Burgers element (Pa, Pa·s). ValueError without an isotherm at T.");

  py::class_<d::TemperatureBinder>(m, "Binder",
                                   "A binder that follows temperature: a binder model file (BMODEL) or measured "
                                   "isotherms (ISOTHERMS).")
      .def_static("model", &d::load_binder_model, py::arg("path"), "Read a binder model (JSON) as BMODEL does.")
      .def_static("isotherms", &d::load_isotherms, py::arg("path"), "Read a frequency sweep (CSV) as ISOTHERMS does.")
      .def_readonly("file", &d::TemperatureBinder::file)
      .def_readwrite("mastic", &d::TemperatureBinder::mastic, "every modulus × mastic (MASTIC=)")
      .def_readwrite("digits", &d::TemperatureBinder::digits, "> 0: constants rounded to so many digits (DIGITS=)")
      .def_property_readonly("is_prony", &d::TemperatureBinder::prony, "a Prony model (else a Burgers element)")
      .def_property_readonly("reference_C", [](const d::TemperatureBinder& b) { return b.model.reference_C; })
      .def("log_shift", &d::TemperatureBinder::log_shift, py::arg("T_C"),
           "log10 a(T)/a(Tref) of the model's shift law (0 for isotherms); ValueError outside its range")
      .def("burgers_at", &d::TemperatureBinder::burgers_at, py::arg("T_C"),
           "the Burgers element at T (Pa, Pa·s): the isotherm's 2PM fit, or the model's dashpots × a(T)")
      .def("prony_at", [](const d::TemperatureBinder& b, double T) {
        if (!b.prony()) throw py::value_error(fmt::format("{}: not a Prony model", b.file));
        return b.prony_at(T);
      }, py::arg("T_C"), "the Prony series at T: every time × a(T)/a(Tref), strengths × mastic (Pa, s)");

  m.def("prony_binder", [](const rheology::PronySeries& s, double factor) { return prony_dict(d::prony_binder(s, factor)); },
        py::arg("series"), py::arg("factor") = 1.0,
        "The series as the engine's Prony element takes it: a dict n, k (strengths × factor), tau, k_inf.");

  py::class_<d::CohesionLaw>(m, "CohesionLaw", "acoh(T) = acoh_ref · 10^(−(T − Tref)/degrees_per_decade) (COHLAW).")
      .def(py::init([](double acoh, double Tref, double decade) {
             d::CohesionLaw l{acoh, Tref, decade};
             l.validate();
             return l;
           }),
           py::arg("acoh_ref_Pa"), py::arg("Tref_C") = 25.0, py::arg("degrees_per_decade") = 10.0)
      .def("at", &d::CohesionLaw::at, py::arg("T_C"), "the binder cohesion at T (Pa)");

  py::class_<d::ExpansionLaw>(m, "ExpansionLaw", "r(T) = r_ref · (1 + alpha (T − Tref)) (EXPANSION).")
      .def(py::init([](double alpha, double Tref, int decimals) {
             d::ExpansionLaw l{alpha, Tref, decimals};
             l.validate();
             return l;
           }),
           py::arg("alpha_per_C"), py::arg("Tref_C") = 25.0, py::arg("decimals") = -1)
      .def("factor", &d::ExpansionLaw::factor, py::arg("T_C"), "1 + alpha (T − Tref)")
      .def("radius", &d::ExpansionLaw::radius, py::arg("r_ref"), py::arg("T_C"), "the radius at T");
}

}  // namespace asbal::python
