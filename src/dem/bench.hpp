// The throughput benchmark of `asbal bench` (docs/performance.md): packings of equal 6 mm spheres
// (SI units) timed in three contact modes at the time step 2e-6 s of the LAMMPS comparison.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "dem/engine.hpp"
#include "dem/packing.hpp"

namespace asbal::dem {

// elastic: linear springs kn = 2.5e5 N/m, ks = kn/2, friction 0.7, no binder (the mode LAMMPS's
//   gran/hooke/history can run);
// binder: the same plus the exact Burgers binder in Type I and Type II contacts, Lmin = 0.4 mm;
// asbal1995: as binder with the ASFORD listing's stateless binder increment;
// prony: as binder with a 12-term Prony binder instead of the Burgers element (BenchMaterial).
// Every mode has the stiffness-proportional damping that equals LAMMPS's viscous contact damping
// meff·γn·vn (and meff·γn/2·vt) for restitution 0.5 between two equal spheres: β = meff·γn/kn.
enum class BenchMode { Elastic, Binder, Asbal1995, Prony };

BenchMode bench_mode(const std::string& name);  // throws std::invalid_argument naming the modes
std::string bench_mode_name(BenchMode m);

struct BenchMaterial {
  double density = 2230;          // kg/m³
  double kn = 2.5e5, ks = 1.25e5; // N/m
  double friction = 0.7;
  double restitution = 0.5;       // 0: no contact damping
  double dt = 2e-6;               // s
  double lmin = 4e-4;             // m (binder modes)
  // Burgers contact constants of the binder (N/m, N·s/m), normal; shear is half of each.
  double Km = 5e4, Cm = 50, Kk = 2.5e4, Ck = 250;
  // Prony mode: prony_terms equal strengths summing to Km (normal; shear half), times spaced evenly
  // in log from tau_min to tau_max (s)
  int prony_terms = 12;
  double tau_min = 1e-5, tau_max = 10;
};

// The bench's Prony binder, normal (shear: half of each strength).
PronyBinder bench_prony(const BenchMaterial& mat = {});

// LAMMPS's γn (1/s) for the restitution between two spheres of mass m (meff = m/2).
double lammps_gamma_n(double kn, double mass, double restitution);

// The engine of a packing set up for a mode, time step exactly material.dt (up to rounding).
Engine bench_engine(const Packing& p, BenchMode mode, const BenchMaterial& mat = {});

struct BenchResult {
  int n = 0;
  std::string mode;
  int threads = 1;
  long cycles = 0;                  // per timed run
  double best_seconds = 0;          // best of the timed runs
  std::vector<double> seconds;      // every timed run
  std::vector<double> cpu_seconds;  // process CPU time of every timed run (all threads)
  double particle_cycles_per_s = 0; // n·cycles / best_seconds
  // n·cycles / (least CPU seconds of a run): on a machine shared with other work, the rate of the CPU
  // time the run actually got (equals the wall-clock rate on an idle machine with one thread).
  double particle_cycles_per_cpu_s = 0;
  double contacts_per_particle = 0; // contacts in the list (Type I and II) / n, after the runs
  double coordination = 0;          // 2·force-carrying contacts / n
  double listed_per_particle = 0;   // pairs in the Verlet list / n, after the runs
  double rebuilds_per_1000 = 0;     // Verlet list rebuilds per 1000 timed cycles
  double solid_fraction = 0;
  double peak_rss_bytes = 0;        // getrusage ru_maxrss of the process
  double peak_bytes_per_particle = 0;
};

// Loads `p` into a fresh engine (and frees it: the peak memory is the engine's), runs `warmup` cycles,
// then `repeats` timed runs of `cycles`.
BenchResult run_bench(Packing p, BenchMode mode, long cycles, long warmup, int repeats, int threads,
                      const BenchMaterial& mat = {});

// One engine per mode, all their cycles in blocks of `block`, each block at the next (mode, thread
// count) in turn (in reverse order every other round), `rounds` times over: on a machine whose speed
// changes from one second to the next, modes and thread counts are compared under the same
// conditions. Each (mode, count) first runs `warmup` cycles (the threads' split of the work settles).
struct InterleavedResult {
  struct Run {
    std::string mode;
    int threads = 1;
    std::vector<double> seconds;  // each round's block, wall clock
  };
  int n = 0;
  long block = 0;
  std::vector<Run> runs;      // modes × thread counts, the thread count varying fastest
  double rate(std::size_t i) const;  // particle-cycles per second of run i over all rounds
  // the rounds' rate ratios of run i to run 0 (seconds[0][r] / seconds[i][r]), sorted
  std::vector<double> ratios(std::size_t i) const;
};
InterleavedResult run_interleaved(Packing p, const std::vector<BenchMode>& modes, long block, long warmup,
                                  int rounds, const std::vector<int>& threads, const BenchMaterial& mat = {});

// The packing protocol of the benchmark for n spheres (packing.hpp defaults, seed fixed).
PackingProtocol bench_protocol(int n);

// packing_<n>.csv in dir if it exists, else built by bench_protocol(n) and saved there (with
// packing_<n>.data for LAMMPS). An empty dir builds without saving. From kTileAbove spheres on, a
// count divisible by 8 is the n/8 packing tiled 2×2×2 (the protocol on 10⁶ spheres would take half an
// hour on two cores; the tiled packing has the same contacts per sphere, only a shorter period).
inline constexpr int kTileAbove = 500'000;
Packing bench_packing(int n, const std::string& dir, bool verbose);

double peak_rss_bytes();  // getrusage(RUSAGE_SELF).ru_maxrss in bytes

// Runs f in a forked child process and returns what it returned, so that each measurement has its
// own peak memory. The caller must not have started OpenMP threads (threads do not survive fork).
// An exception in the child is rethrown here as std::runtime_error with its message.
std::string run_in_child(const std::function<std::string()>& f);

// The isotropic strain check of the LAMMPS comparison: the packing in elastic mode (restitution of
// `mat`), strain rate ė on all three axes for `cycles` cycles chosen so that each edge ends at
// (1 + strain) times its start. Pressures are compression positive (Pa): from ASBAL's branch
// approximation (Ra + Rb)·n (−S0 of measure()) and from the true branch vectors (LAMMPS's virial).
struct StrainCheck {
  double p0_asbal = 0, p0_exact = 0;   // at the first cycle
  double p1_asbal = 0, p1_exact = 0;   // after the strain
  double contacts_per_particle = 0;
};
StrainCheck strain_check(const Packing& p, double strain, long cycles, const BenchMaterial& mat, int threads);

}  // namespace asbal::dem
