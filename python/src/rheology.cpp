// The rheology toolkit (asbal._core.rheology): elements, the strain-rate schedule, shift laws, master
// curves and the Prony / two-Maxwell / Burgers fits. SI units: Pa, Pa·s, s, Hz, rad/s, °C.
// asbal/rheology.py turns the tabular results into pandas DataFrames.
#include <sstream>

#include <fmt/format.h>
#include <pybind11/complex.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "rheology/aab1.hpp"
#include "rheology/conversion.hpp"
#include "rheology/elements.hpp"
#include "rheology/master_curve.hpp"
#include "rheology/prony.hpp"
#include "rheology/schedule.hpp"
#include "rheology/shift.hpp"

namespace asbal::python {

namespace r = asbal::rheology;

namespace {

template <class T>
void element_common(py::class_<T>& c) {
  c.def("relaxation_time", &T::relaxation_time, "η/E (s)");
  c.def("creep_compliance", &T::creep_compliance, py::arg("t"), "J(t) (1/Pa)");
  c.def("relaxation_modulus", &T::relaxation_modulus, py::arg("t"), "E(t) (Pa)");
  c.def("complex_modulus", &T::complex_modulus, py::arg("omega"), "E*(ω) (Pa), ω in rad/s");
  c.def("validate", &T::validate, "raises ValueError unless every parameter is positive and finite");
}

std::vector<r::ModulusPoint> points(const std::vector<double>& omega, const std::vector<double>& storage,
                                    const std::vector<double>& loss) {
  if (omega.size() != storage.size() || omega.size() != loss.size())
    throw py::value_error(fmt::format("omega, storage and loss must have the same length (got {}, {}, {})", omega.size(),
                                      storage.size(), loss.size()));
  std::vector<r::ModulusPoint> p;
  for (std::size_t i = 0; i < omega.size(); ++i) p.push_back({omega[i], storage[i], loss[i]});
  return p;
}

py::list terms_of(const r::PronySeries& s) {
  py::list l;
  for (const auto& t : s.terms) l.append(py::make_tuple(t.strength_Pa, t.time_s));
  return l;
}

}  // namespace

void bind_rheology(py::module_& parent) {
  py::module_ m = parent.def_submodule("rheology", "Viscoelastic elements and binder characterisation (SI units).");

  py::class_<r::Maxwell> mx(m, "Maxwell", "Spring E (Pa) and dashpot eta (Pa·s) in series.");
  mx.def(py::init<double, double>(), py::arg("E"), py::arg("eta"))
      .def_readwrite("E", &r::Maxwell::E).def_readwrite("eta", &r::Maxwell::eta)
      .def("stress_at", &r::Maxwell::stress_at, py::arg("t"), py::arg("sigma0"), py::arg("rate"),
           "σ(t) under a constant strain rate (1/s) from σ(0) = sigma0");
  element_common(mx);
  py::class_<r::Kelvin> kv(m, "Kelvin", "Spring E (Pa) parallel to dashpot eta (Pa·s).");
  kv.def(py::init<double, double>(), py::arg("E"), py::arg("eta"))
      .def_readwrite("E", &r::Kelvin::E).def_readwrite("eta", &r::Kelvin::eta)
      .def("stress_at", &r::Kelvin::stress_at, py::arg("t"), py::arg("strain0"), py::arg("rate"),
           "σ(t) under a constant strain rate from strain ε(0) = strain0");
  element_common(kv);
  py::class_<r::Burgers> bg(m, "Burgers", "Maxwell (E1, eta1) in series with Kelvin (E2, eta2); Pa and Pa·s.");
  bg.def(py::init<double, double, double, double>(), py::arg("E1"), py::arg("eta1"), py::arg("E2"), py::arg("eta2"))
      .def_readwrite("E1", &r::Burgers::E1).def_readwrite("eta1", &r::Burgers::eta1)
      .def_readwrite("E2", &r::Burgers::E2).def_readwrite("eta2", &r::Burgers::eta2)
      .def("stress_at", py::overload_cast<double, double, double>(&r::Burgers::stress_at, py::const_), py::arg("t"),
           py::arg("sigma0"), py::arg("rate"), "σ(t) under a constant strain rate from σ(0) = sigma0 at rest")
      .def("creep_compliance", &r::Burgers::creep_compliance, py::arg("t"), "J(t) (1/Pa)")
      .def("relaxation_modulus", &r::Burgers::relaxation_modulus, py::arg("t"), "E(t) (Pa)")
      .def("complex_modulus", &r::Burgers::complex_modulus, py::arg("omega"), "E*(ω) (Pa), ω in rad/s")
      .def("validate", &r::Burgers::validate)
      .def("__repr__", [](const r::Burgers& b) {
        return fmt::format("Burgers(E1={:g}, eta1={:g}, E2={:g}, eta2={:g})", b.E1, b.eta1, b.E2, b.eta2);
      });

  m.def("dynamic_modulus", [](std::complex<double> e) {
    const r::DynamicModulus d = r::dynamic_modulus(e);
    py::dict o;
    o["storage"] = d.storage;
    o["loss"] = d.loss;
    o["magnitude"] = d.magnitude;
    o["phase_deg"] = d.phase_deg;
    return o;
  }, py::arg("e_star"), "E* split as the dissertation tabulates it: storage, loss, magnitude (Pa), phase_deg.");

  m.def("respond", [](const std::variant<r::Maxwell, r::Kelvin, r::Burgers>& el, double dt, const std::string& how,
                      const std::optional<std::string>& schedule_file, double sigma0) {
    const r::Evaluation ev = how == "closed-form" ? r::Evaluation::ClosedForm
                             : how == "stepping"  ? r::Evaluation::Stepping
                             : how == "dissertation"
                                 ? r::Evaluation::Dissertation
                                 : throw py::value_error(fmt::format(
                                       "respond: how: expected closed-form|stepping|dissertation, got '{}'", how));
    const r::Schedule s = schedule_file ? r::read_schedule(*schedule_file) : r::dissertation_schedule();
    std::vector<py::tuple> rows;
    for (const auto& x : r::respond(el, s, dt, ev, sigma0)) rows.push_back(py::make_tuple(x.t, x.strain, x.rate, x.stress));
    return rows;
  }, py::arg("element"), py::arg("dt") = 1.0, py::arg("how") = "closed-form", py::arg("schedule") = py::none(),
     py::arg("sigma0") = 0.0, "An element under a strain-rate schedule (a CSV file, default the dissertation's 300 s "
     "one): rows (t s, strain, rate 1/s, stress Pa).");

  py::class_<r::ShiftLaw>(m, "ShiftLaw", "WLF at and above Td, Arrhenius below (temperatures in °C).")
      .def(py::init([](double Td, double C1, double C2, double Ea, double R) { return r::ShiftLaw{Td, C1, C2, Ea, R, r::ShiftKind::wlf_arrhenius, {}}; }),
           py::arg("Td_C") = -11.6, py::arg("C1") = 19.0, py::arg("C2") = 92.0, py::arg("Ea_J_per_mol") = 261.0e3,
           py::arg("R_J_per_molK") = 8.314)
      .def_readwrite("Td_C", &r::ShiftLaw::Td_C).def_readwrite("C1", &r::ShiftLaw::C1)
      .def_readwrite("C2", &r::ShiftLaw::C2).def_readwrite("Ea_J_per_mol", &r::ShiftLaw::Ea_J_per_mol)
      .def("log_shift", &r::ShiftLaw::log_shift, py::arg("T_C"), py::arg("Tref_C"), "log10 a(T)/a(Tref)")
      .def("log_shift_from_Td", &r::ShiftLaw::log_shift_from_Td, py::arg("T_C"), "log10 a(T)/a(Td)")
      .def("law_at", [](const r::ShiftLaw& l, double T) { return std::string(l.law_at(T)); }, py::arg("T_C"));

  py::class_<r::MasterCurve>(m, "MasterCurve", "|G*(ω)| = Gg [1 + (ωc/ω)^v]^(−w/v), δ = 90° w / [1 + (ω/ωc)^v]; "
                                               "Gg in Pa, ω reduced angular frequency (rad/s).")
      .def_static("christensen_anderson", &r::MasterCurve::christensen_anderson, py::arg("Gg_Pa"),
                  py::arg("omega_c_rad_s"), py::arg("R"))
      .def_static("cam", &r::MasterCurve::cam, py::arg("Gg_Pa"), py::arg("omega_c_rad_s"), py::arg("v"), py::arg("w"))
      .def_readonly("Gg_Pa", &r::MasterCurve::Gg_Pa).def_readonly("omega_c_rad_s", &r::MasterCurve::omega_c_rad_s)
      .def_readonly("v", &r::MasterCurve::v).def_readonly("w", &r::MasterCurve::w)
      .def("R", &r::MasterCurve::R)
      .def("G_star", &r::MasterCurve::G_star, py::arg("omega_rad_s"), "|G*| (Pa)")
      .def("phase_deg", &r::MasterCurve::phase_deg, py::arg("omega_rad_s"), "δ (degrees)");

  py::class_<r::SweepData>(m, "SweepData", "A binder frequency sweep: isotherms of (f Hz, |G*| Pa, δ deg).")
      .def_static("read", &r::read_sweep_file, py::arg("path"),
                  "Read a sweep CSV (temperature_C, frequency_Hz, G_star_psi or G_star_Pa, phase_deg).")
      .def_static("from_rows", [](const std::vector<std::array<double, 4>>& rows, const std::string& source) {
        std::ostringstream s;
        s << "temperature_C,frequency_Hz,G_star_Pa,phase_deg\n";
        s.precision(17);
        for (const auto& x : rows) s << x[0] << ',' << x[1] << ',' << x[2] << ',' << x[3] << '\n';
        std::istringstream in(s.str());
        return r::read_sweep(in, source);
      }, py::arg("rows"), py::arg("source") = "rows", "From rows (temperature_C, frequency_Hz, G_star_Pa, phase_deg).")
      .def_readonly("source", &r::SweepData::source)
      .def("rows", [](const r::SweepData& d) {
        std::vector<py::tuple> v;
        for (const auto& iso : d.isotherms)
          for (const auto& p : iso.points) v.push_back(py::make_tuple(iso.temperature_C, p.frequency_Hz, p.G_star_Pa, p.phase_deg));
        return v;
      }, "rows (temperature_C, frequency_Hz, G_star_Pa, phase_deg)")
      .def("temperatures", [](const r::SweepData& d) {
        std::vector<double> t;
        for (const auto& iso : d.isotherms) t.push_back(iso.temperature_C);
        return t;
      })
      .def("extensional", [](const r::SweepData& d, double T) {
        std::vector<py::tuple> v;
        for (const auto& p : d.at(T).extensional()) v.push_back(py::make_tuple(p.omega_rad_s, p.storage_Pa, p.loss_Pa));
        return v;
      }, py::arg("T_C"), "E' and E'' (E* = 3 G*) of the isotherm at T: rows (omega rad/s, storage Pa, loss Pa)");

  m.def("build_master_curve", [](const r::SweepData& d, const r::ShiftLaw& law, double Tref) {
    std::vector<py::tuple> v;
    for (const auto& p : r::build_master_curve(d, law, Tref))
      v.push_back(py::make_tuple(p.temperature_C, p.frequency_Hz, p.reduced_omega_rad_s, p.G_star_Pa, p.phase_deg));
    return v;
  }, py::arg("data"), py::arg("law"), py::arg("Tref_C"),
     "Every point shifted to Tref: rows (temperature_C, frequency_Hz, reduced_omega_rad_s, G_star_Pa, phase_deg).");

  m.def("fit_master_curve", [](const r::SweepData& d, const r::ShiftLaw& law, double Tref, const std::string& kind,
                               bool free_shifts) {
    r::MasterCurveKind k = kind == "cam" ? r::MasterCurveKind::cam
                           : kind == "ca" || kind == "christensen-anderson"
                               ? r::MasterCurveKind::christensen_anderson
                               : throw py::value_error(fmt::format("fit_master_curve: kind: expected ca|cam, got '{}'", kind));
    r::MasterCurveFit f;
    {
      py::gil_scoped_release unlocked;
      f = r::fit_master_curve(d, law, Tref, k, free_shifts);
    }
    py::dict o;
    o["kind"] = std::string(r::to_string(f.kind));
    o["curve"] = f.curve;
    o["Tref_C"] = f.Tref_C;
    o["temperatures_C"] = f.temperatures_C;
    o["log_shifts"] = f.log_shifts;
    o["rms_log10_G"] = f.rms_log10_G;
    o["rms_phase_deg"] = f.rms_phase_deg;
    o["evaluations"] = f.evaluations;
    return o;
  }, py::arg("data"), py::arg("law"), py::arg("Tref_C"), py::arg("kind") = "cam", py::arg("free_shifts") = false,
     "Fit a CA or CAM master curve (least squares on log |G*| and log δ): a dict with curve, log_shifts per "
     "temperature, rms_log10_G, rms_phase_deg.");

  m.def("sample_extensional", [](const r::MasterCurve& c, const r::ShiftLaw& law, double Tref, double T,
                                 const std::vector<double>& f) {
    std::vector<py::tuple> v;
    for (const auto& p : r::sample_extensional(c, law, Tref, T, f)) v.push_back(py::make_tuple(p.omega_rad_s, p.storage_Pa, p.loss_Pa));
    return v;
  }, py::arg("curve"), py::arg("law"), py::arg("Tref_C"), py::arg("T_C"), py::arg("frequencies_Hz"),
     "E', E'' (E* = 3 G*) read off a master curve at T: rows (omega rad/s, storage Pa, loss Pa).");

  py::class_<r::PronySeries>(m, "PronySeries", "E*(ω) = Σ g_k iωτ_k/(1 + iωτ_k); terms (strength Pa, time s).")
      .def(py::init([](const std::vector<std::pair<double, double>>& terms) {
        r::PronySeries s;
        for (const auto& [g, t] : terms) s.terms.push_back({g, t});
        return s;
      }), py::arg("terms"))
      .def_property_readonly("terms", &terms_of)
      .def("complex_modulus", &r::PronySeries::complex_modulus, py::arg("omega_rad_s"));

  m.def("fit_prony", [](const std::vector<double>& omega, const std::vector<double>& storage,
                        const std::vector<double>& loss, int n_terms) {
    const auto p = points(omega, storage, loss);
    r::PronyFit f;
    {
      py::gil_scoped_release unlocked;
      f = r::fit_prony_lsq(p, n_terms);
    }
    py::dict o;
    o["series"] = f.series;
    o["rms_relative"] = f.rms_relative;
    o["evaluations"] = f.evaluations;
    return o;
  }, py::arg("omega_rad_s"), py::arg("storage_Pa"), py::arg("loss_Pa"), py::arg("n_terms") = 2,
     "Least-squares Prony fit to E', E'': a dict with series, rms_relative, evaluations.");
  m.def("fit_prony_exact2", [](const std::vector<double>& omega, const std::vector<double>& storage,
                               const std::vector<double>& loss) { return r::fit_prony_exact2(points(omega, storage, loss)); },
        py::arg("omega_rad_s"), py::arg("storage_Pa"), py::arg("loss_Pa"),
        "PACE's 2PM fit, exact at the first two points.");

  py::class_<r::TwoParallelMaxwell>(m, "TwoParallelMaxwell", "Maxwell units (Ei, Vi), (Eii, Vii) in parallel (Pa, Pa·s).")
      .def(py::init<double, double, double, double>(), py::arg("Ei"), py::arg("Vi"), py::arg("Eii"), py::arg("Vii"))
      .def_readwrite("Ei", &r::TwoParallelMaxwell::Ei).def_readwrite("Vi", &r::TwoParallelMaxwell::Vi)
      .def_readwrite("Eii", &r::TwoParallelMaxwell::Eii).def_readwrite("Vii", &r::TwoParallelMaxwell::Vii)
      .def("complex_modulus", &r::TwoParallelMaxwell::complex_modulus, py::arg("omega_rad_s"));

  m.def("to_burgers", &r::to_burgers, py::arg("two_maxwell"), "2PM -> Burgers (exact: the same E* at every ω).");
  m.def("to_two_parallel_maxwell", py::overload_cast<const r::Burgers&>(&r::to_two_parallel_maxwell),
        py::arg("burgers"), "Burgers -> 2PM.");
  m.def("prony_to_two_parallel_maxwell", [](const r::PronySeries& s, const std::string& convention) {
    return r::to_two_parallel_maxwell(s, r::parse_convention(convention));
  }, py::arg("series"), py::arg("convention") = "strength", "A two-term series as 2PM (convention strength|pace).");

  py::module_ aab1 = m.def_submodule("aab1", "SHRP core binder AAB-1, the binder of Chapter 4.");
  aab1.def("shift_law", &r::aab1::shift_law);
  aab1.def("printed_master_curve", &r::aab1::printed_master_curve);
  aab1.def("sweep", &r::aab1::appendix_g_sweep, "Appendix G's observed shear data (as data/aab1_frequency_sweep.csv).");
  aab1.attr("reference_C") = r::aab1::reference_C;
}

}  // namespace asbal::python
