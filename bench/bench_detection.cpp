// The Verlet list search (find_contact_pairs) on the dense benchmark packing of `asbal bench`
// (512 spheres by its protocol, tiled k×k×k and sorted spatially), with the engine's skin of a
// tenth of the radius, as one rebuild does it. Prints the pairs found per sphere.
//   bench_detection --benchmark_filter='/512$'   (the small one)
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "dem/bench.hpp"
#include "dem/contact_detection.hpp"
#include "dem/packing.hpp"

namespace {

using namespace asbal::dem;

const Packing& packing(int n) {
  static std::map<int, Packing> cache;
  Packing& p = cache[n];
  if (p.size() == 0) {
    static const Packing base = bench_packing(512, "", false);
    const int k = static_cast<int>(std::lround(std::cbrt(n / 512.0)));
    p = tile_packing(base, k);
    sort_spatially(p, 2 * p.radius.front());
  }
  return p;
}

void BM_FindContactPairs(benchmark::State& state) {
  const Packing& pk = packing(static_cast<int>(state.range(0)));
  Particles p;
  p.pos.assign(pk.pos.begin(), pk.pos.end());
  p.radius.assign(pk.radius.begin(), pk.radius.end());
  p.surf_type.assign(pk.pos.size(), 1);
  LminTable lmin{};
  CellGeom g;
  g.L = pk.cell;
  BinGrid grid;
  PairList out;
  const double skin = 0.1 * pk.radius.front();
  for (auto _ : state) {
    find_contact_pairs(p, lmin, g, 1, grid, out, skin, out.size());
    benchmark::DoNotOptimize(out.b.data());
  }
  state.SetItemsProcessed(state.iterations() * p.size());
  state.counters["pairs_per_particle"] = static_cast<double>(out.size()) / p.size();
}

BENCHMARK(BM_FindContactPairs)->Arg(512)->Arg(13824)->Arg(110592)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
