// The frequency-domain linear response of a simple cubic network of k³ spheres with spring + Burgers
// contacts, coordination 6: BM_LinearResponse — one frequency by the direct complex solve
// (freq::linear_response: assembly, one complex sparse LU, six solves, the stress sums);
// BM_SweepT342 — the 30 points of the T 342 grid by the reduced-basis sweep (freq::sweep).
// BM_SweepSpecimen — the T 342 grid on a saved specimen, ASBAL_FREQ_SPECIMEN=NAME.sav (skipped without),
// ASBAL_FREQ_SOLVER=direct|iterative|auto (default auto: direct up to 20,000 unknowns).
// Prints the unknowns, basis, factorisations (iterative: preconditioners), conjugate-gradient
// iterations, real solves and the process's peak resident memory (MB).   bench_freq --benchmark_filter='/512$'   (the small ones)
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include <cstdlib>
#include <string>

#include <sys/resource.h>

#include "deck/state_file.hpp"
#include "freq/frequency_test.hpp"
#include "freq/linear_network.hpp"
#include "freq/split_network.hpp"
#include "freq/sweep.hpp"
#include "rheology/elements.hpp"

namespace {
using namespace asbal;

freq::Network lattice(int k) {
  const double R = 1.0, a = 2.05;
  const rheology::Burgers b{1e6, 2e4, 5e5, 1e5};
  const freq::cplx kn = 1e7 + b.complex_modulus(2 * std::numbers::pi * 10), kt = 0.5 * kn;
  freq::Network net;
  net.particles = k * k * k;
  net.volume = std::pow(k * a, 3);
  auto id = [k](int x, int y, int z) { return ((z % k) * k + y % k) * k + x % k; };
  for (int z = 0; z < k; ++z)
    for (int y = 0; y < k; ++y)
      for (int x = 0; x < k; ++x)
        for (int d = 0; d < 3; ++d) {
          freq::LinearContact c;
          c.a = id(x, y, z), c.b = id(x + (d == 0), y + (d == 1), z + (d == 2));
          c.n = dem::Vec3(d == 0, d == 1, d == 2), c.branch = a * c.n, c.Ra = c.Rb = R, c.kn = kn, c.kt = kt;
          net.contacts.push_back(c);
        }
  return net;
}

void BM_LinearResponse(benchmark::State& state) {
  const int k = static_cast<int>(std::lround(std::cbrt(static_cast<double>(state.range(0)))));
  const auto net = lattice(k);
  int dofs = 0;
  for (auto _ : state) {
    const auto r = freq::linear_response(net);
    dofs = r.dofs;
    benchmark::DoNotOptimize(r.C);
  }
  state.counters["unknowns"] = dofs;
  state.counters["particles/s"] = benchmark::Counter(static_cast<double>(net.particles), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_LinearResponse)->Arg(512)->Arg(1728)->Unit(benchmark::kMillisecond);

void report(benchmark::State& state, const freq::SweepResult& r) {
  state.counters["unknowns"] = r.dofs;
  state.counters["basis"] = r.basis;
  state.counters["factorisations"] = r.factorisations;
  state.counters["direct"] = r.direct_solves;
  state.counters["factor_s"] = r.seconds_factor;
  state.counters["iterations"] = static_cast<double>(r.iterations);
  state.counters["solves"] = r.solves;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  state.counters["peak_MB"] = static_cast<double>(u.ru_maxrss) / 1024.0;
}

void BM_SweepT342(benchmark::State& state) {
  const int k = static_cast<int>(std::lround(std::cbrt(static_cast<double>(state.range(0)))));
  const rheology::Burgers unit{1.0, 0.1, 0.01, 1e-4};
  freq::SplitNetwork net;
  const auto lat = lattice(k);
  net.particles = lat.particles, net.volume = lat.volume, net.models = 1;
  for (const auto& c : lat.contacts) {  // aggregate springs on a third of the contacts: the response is not affine
    const double kn0 = c.a % 3 == 0 ? 1e7 : 0;
    net.contacts.push_back({c.a, c.b, c.n, c.branch, c.Ra, c.Rb, kn0, 0.5 * kn0, 0, 1e6, 5e5, 0, 0});
  }
  std::vector<freq::SweepPoint> pts;
  for (double log_a : {4.0, 2.0, 0.0, -2.0, -4.0})
    for (double f : {25.0, 10.0, 5.0, 1.0, 0.5, 0.1}) {
      const double w = 2 * std::numbers::pi * f;
      pts.push_back({w, {unit.complex_modulus(w * std::pow(10.0, log_a))}});
    }
  freq::SweepResult r;
  for (auto _ : state) {
    r = freq::sweep(net, pts);
    benchmark::DoNotOptimize(r.C);
  }
  report(state, r);
}
BENCHMARK(BM_SweepT342)->Arg(512)->Arg(4096)->Unit(benchmark::kMillisecond);

void BM_SweepSpecimen(benchmark::State& state) {
  const char* path = std::getenv("ASBAL_FREQ_SPECIMEN");
  if (!path) {
    state.SkipWithError("set ASBAL_FREQ_SPECIMEN=NAME.sav");
    return;
  }
  dem::Engine e(1, 1, 1, 1, 1, 1);
  e.deserialize(deck::read_state_file(path).engine);
  e.set_binder_tension(true);
  freq::FrequencyTest t;
  const char* solver = std::getenv("ASBAL_FREQ_SOLVER");
  const std::string how = solver ? solver : "auto";
  t.sweep.solver = how == "direct" ? freq::SweepSolver::Direct : how == "iterative" ? freq::SweepSolver::Iterative : freq::SweepSolver::Auto;
  freq::FrequencyTestResult r;
  for (auto _ : state) {
    r = freq::frequency_test(e, t);
    benchmark::DoNotOptimize(r.points);
  }
  report(state, r.sweep);
  state.counters["particles"] = e.particle_count();
  state.counters["linearise_s"] = r.seconds_linearise;
}
BENCHMARK(BM_SweepSpecimen)->Unit(benchmark::kSecond)->Iterations(1);
}  // namespace

BENCHMARK_MAIN();
