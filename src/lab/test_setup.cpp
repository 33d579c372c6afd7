#include "lab/test_setup.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "deck/state_file.hpp"

namespace asbal::lab {

namespace {
bool has_binder(const dem::SurfacePair& p) {
  auto on = [](const rheology::Burgers& b) { return b.E1 > 0 && b.eta1 > 0 && b.E2 > 0 && b.eta2 > 0; };
  return on(p.bn) || on(p.bs) || p.pn.active() || p.ps.active();
}
}  // namespace

dem::Engine load_specimen(const std::string& sav, int threads, bool binder_tension) {
  const auto st = deck::read_state_file(sav);
  dem::Engine e(1, 1, 1, 1, 1, 1);
  e.deserialize(st.engine);
  e.set_threads(threads);
  e.set_binder_tension(binder_tension);
  return e;
}

bool specimen_volumetrics(const std::string& sav, double& vma, double& vfa) {
  const auto js = std::filesystem::path(sav).replace_extension(".json");
  std::ifstream in(js);
  if (!in) return false;
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("specimen")) return false;
  vma = j["specimen"].value("VMA_pct", 0.0), vfa = j["specimen"].value("VFA_pct", 0.0);
  return vma > 0 && vfa > 0;
}

deck::TemperatureBinder load_binder_for(const BinderAtTemperature& b, const std::vector<double>& temperatures_C) {
  if (!(std::isfinite(b.mastic) && b.mastic > 0 && b.mastic <= 1e3))
    throw std::invalid_argument(fmt::format("--mastic {:g}: expected a stiffening factor in (0, 1000]", b.mastic));
  deck::TemperatureBinder tb;
  try {
    tb = deck::load_binder_model(b.model_file);
  } catch (const std::exception& x) {
    throw std::invalid_argument(fmt::format("--binder-model: {}", x.what()));
  }
  if (!tb.prony())
    throw std::invalid_argument(fmt::format("--binder-model {}: expected a Prony binder model (asbal rheology binder-model)",
                                            b.model_file));
  tb.mastic = b.mastic;
  const auto [lo, hi] = tb.model.shift.range();
  for (double T : temperatures_C) {
    deck::check_temperature(T, "--temperature");
    bool ok = true;
    try {
      ok = std::isfinite(tb.log_shift(T));
    } catch (const std::invalid_argument&) {
      ok = false;
    }
    if (!ok)
      throw std::invalid_argument(fmt::format("--temperature {:g} C: outside the shift law of --binder-model {} ({}; "
                                              "defined {:g} to {:g} C)",
                                              T, b.model_file, tb.model.shift.describe(), lo, hi));
  }
  return tb;
}

std::string set_binder_at(dem::Engine& e, const deck::TemperatureBinder& b, double T_C) {
  const rheology::PronySeries s = b.prony_at(T_C);
  const dem::PronyBinder pn = deck::prony_binder(s, b.contact_factor(false, true));
  const dem::PronyBinder ps = deck::prony_binder(s, b.contact_factor(true, true));
  e.set_constants_mode(dem::ConstantsMode::FromBinderFilm);
  int pairs = 0;
  for (int i = 1; i <= dem::kTypes; ++i)
    for (int j = i; j <= dem::kTypes; ++j)
      if (has_binder(e.surface_pair(i, j))) e.set_binder_prony(i, j, pn, ps), ++pairs;
  if (pairs == 0) throw std::invalid_argument("the specimen has no binder (no surface pair with binder constants)");
  return fmt::format("binder of {} at {:g} C: {} Prony terms, times x 10^{:.4f}, moduli x {:g} (mastic), {} pair(s)",
                     b.file, T_C, pn.n, b.log_shift(T_C), b.mastic, pairs);
}

LateralServo::LateralServo(const LateralServoOptions& o, double stiffness_Pa) : o_(o), M_(stiffness_Pa) {
  if (!(std::isfinite(M_) && M_ > 0))
    throw std::invalid_argument(fmt::format("lateral servo: stiffness {:g} Pa: expected a positive stiffness", M_));
  if (!(o.kp >= 0 && o.kp <= 2 && o.ki > 0 && o.ki <= 1))
    throw std::invalid_argument(fmt::format("lateral servo: gains kp {:g}, ki {:g}: expected 0 <= kp <= 2, 0 < ki <= 1",
                                            o.kp, o.ki));
}

std::pair<double, double> LateralServo::rates(const dem::Measurement& m, double dt) {
  const double err[2] = {m.s11 - o_.target_Pa, m.s22 - o_.target_Pa};
  for (int i = 0; i < 2; ++i) {
    const double de = started_ ? err[i] - e_prev_[i] : 0.0;
    d_[i] -= (o_.kp * de + o_.ki * err[i]) / M_;
    e_prev_[i] = err[i];
  }
  started_ = true;
  return {d_[0] / dt, d_[1] / dt};
}

double lateral_stiffness(dem::Engine& e, double strain) {
  const dem::EngineState saved = e.capture();
  const double dt = e.time_step();
  auto response = [&](double de) {
    e.restore(saved);
    e.set_grid(0, 0, de / dt, 0, 0, 0);
    e.cycle(1);
    e.set_grid(0, 0, 0, 0, 0, 0);
    e.cycle(1);
    return e.measure();
  };
  const auto a = response(strain), b = response(0);
  e.restore(saved);
  // C33 + C13 from one axial step: both laterals moving together meet C11 + C12, the same by symmetry.
  return ((a.s33 - b.s33) + 0.5 * ((a.s11 - b.s11) + (a.s22 - b.s22))) / strain;
}

}  // namespace asbal::lab
