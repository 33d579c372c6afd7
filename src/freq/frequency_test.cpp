#include "freq/frequency_test.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>

#include "freq/split_network.hpp"

namespace asbal::freq {

FrequencyTestResult frequency_test(dem::Engine& e, const FrequencyTest& t) {
  if (t.temperatures_C.empty() || t.frequencies_Hz.empty())
    throw std::invalid_argument("frequency test: give at least one temperature and one frequency");
  for (double f : t.frequencies_Hz)
    if (!(f > 0) || !std::isfinite(f)) throw std::invalid_argument(fmt::format("frequency test: frequency {} Hz is not > 0", f));
  const auto t0 = std::chrono::steady_clock::now();
  const dem::Linearisation lin = e.linearise(1.0);  // the split does not depend on ω
  const SplitNetwork net = split_network(lin, t.initial_stress);
  FrequencyTestResult out;
  out.contacts = static_cast<int>(net.contacts.size());
  out.seconds_linearise = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<SweepPoint> pts;
  for (double T : t.temperatures_C) {
    const double la = t.shift.log_shift(T, t.Tref_C);  // throws outside the law's range
    for (double f : t.frequencies_Hz) {
      const double w = 2 * std::numbers::pi * f;
      SweepPoint p{w, {}};
      for (const auto& b : lin.binders) p.z.push_back(b.complex_modulus(w * std::pow(10.0, la)));
      pts.push_back(p);
      FrequencyPoint fp;
      fp.T_C = T, fp.f_Hz = f, fp.log_shift = la;
      out.points.push_back(fp);
    }
  }
  out.sweep = sweep(net, pts, t.sweep);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    FrequencyPoint& p = out.points[i];
    const Voigt& C = out.sweep.C[i];
    cplx E;
    if (t.lateral == Lateral::Free) {
      const Uniaxial u = uniaxial(C);
      E = u.E, p.nu = u.nu;
    } else {
      E = C(2, 2);
    }
    p.E_star_Pa = std::abs(E);
    p.phase_deg = std::arg(E) * 180 / std::numbers::pi;
    p.residual = out.sweep.residual[i];
    p.direct = out.sweep.direct[i];
  }
  return out;
}

}  // namespace asbal::freq
