// The frequency-domain linear response (freq::linear_response: assembly, one complex sparse LU, six
// solves, the stress sums) of a simple cubic network of k³ spheres with spring + Burgers contacts,
// coordination 6. Prints the unknowns.   bench_freq --benchmark_filter='/512$'   (the small one)
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "freq/linear_network.hpp"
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
}  // namespace

BENCHMARK_MAIN();
