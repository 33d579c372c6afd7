// Particle-cycles per second of the engine on dense packings (512, 10,000 and 100,000 spheres).
// Packing protocol (seeded): Example 2's material (R 3 mm and 2.4 mm half and half, density 2230,
// kn 2.5e8, ks 1.25e8, binder 2e9 2e7 2e5 2e5, friction 0.7, cohesion 1e5 Pa, Lmin 0.4 mm),
// generated at solid fraction 0.30, compressed isotropically for 300 cycles to about 0.58, then
// 100 cycles at rest. The timed loop is one cycle at rest.
//   bench_engine --benchmark_filter='/512$'   (the small one)
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>
#include <memory>

#include "dem/engine.hpp"

namespace {

using asbal::dem::Engine;

std::unique_ptr<Engine> dense_packing(int n) {
  const double r1 = 3.0, r2 = 2.4;
  const double vs = 0.5 * n * (4.0 / 3.0) * M_PI * (r1 * r1 * r1 + r2 * r2 * r2);
  const double L = std::cbrt(vs / 0.30);
  auto e = std::make_unique<Engine>(L, L, L, 0, n, 2024);
  e->set_radius(1, r1);
  e->set_radius(2, r2);
  e->generate(n / 2, 1, 1);
  e->generate(n - n / 2, 2, 1);
  e->set_density(1, 2230);
  e->set_density(2, 2230);
  e->set_normal(1, 1, 2.5e8, {2e9, 2e7, 2e5, 2e5});
  e->set_shear(1, 1, 1.25e8, {2e9, 2e7, 2e5, 2e5});
  e->set_friction(1, 1, 0.7, 0);
  e->set_cohesion(1, 1, 0, 1e5, 0.4);
  e->set_damping(0.5, 0.25, true, false);
  e->set_fraction(0.05);
  const double strain = std::log(0.58 / 0.30) / 3.0;
  const double rate = -strain / (300 * e->time_step());
  e->set_grid(rate, rate, rate, 0, 0, 0);
  e->cycle(300);
  e->set_grid(0, 0, 0, 0, 0, 0);
  e->cycle(100);
  return e;
}

Engine& packing(int n) {
  static std::map<int, std::unique_ptr<Engine>> cache;
  auto& e = cache[n];
  if (!e) e = dense_packing(n);
  return *e;
}

void run_cycles(benchmark::State& state, int threads) {
  const int n = static_cast<int>(state.range(0));
  Engine& e = packing(n);
  e.set_threads(threads);
  for (auto _ : state) e.cycle(1);
  const auto m = e.measure();
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["contacts_per_particle"] = static_cast<double>(m.n_contacts) / n;
  state.counters["coord"] = m.coord;
  state.counters["solid_fraction"] = 1 - m.vma;
}

void BM_EngineCycle(benchmark::State& state) { run_cycles(state, 1); }
void BM_EngineCycle2Threads(benchmark::State& state) { run_cycles(state, 2); }

// Names end in the particle count: --benchmark_filter='/512$' selects the small one only.
BENCHMARK(BM_EngineCycle)->Arg(512)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EngineCycle2Threads)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
