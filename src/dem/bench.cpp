#include "dem/bench.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <stdexcept>

#include <fmt/format.h>

namespace asbal::dem {

BenchMode bench_mode(const std::string& name) {
  if (name == "elastic") return BenchMode::Elastic;
  if (name == "binder") return BenchMode::Binder;
  if (name == "asbal1995") return BenchMode::Asbal1995;
  if (name == "prony") return BenchMode::Prony;
  throw std::invalid_argument(
      fmt::format("unknown bench mode '{}' (expected elastic, binder, asbal1995 or prony)", name));
}

std::string bench_mode_name(BenchMode m) {
  switch (m) {
    case BenchMode::Elastic: return "elastic";
    case BenchMode::Binder: return "binder";
    case BenchMode::Asbal1995: return "asbal1995";
    case BenchMode::Prony: return "prony";
  }
  return "?";
}

double lammps_gamma_n(double kn, double mass, double e) {
  if (!(e > 0)) return 0;
  const double meff = mass / 2;
  const double le = std::log(e);
  const double zeta = -le / std::sqrt(M_PI * M_PI + le * le);
  return 2 * zeta * std::sqrt(kn / meff);
}

Engine bench_engine(const Packing& p, BenchMode mode, const BenchMaterial& mt) {
  Engine e = engine_from_packing(p, mt.density);
  const bool binder = mode != BenchMode::Elastic;
  const Burgers bn = binder ? Burgers{mt.Km, mt.Cm, mt.Kk, mt.Ck} : Burgers{};
  const Burgers bs = binder ? Burgers{mt.Km / 2, mt.Cm / 2, mt.Kk / 2, mt.Ck / 2} : Burgers{};
  e.set_normal(1, 1, mt.kn, bn);
  e.set_shear(1, 1, mt.ks, bs);
  e.set_friction(1, 1, mt.friction, 0);
  e.set_cohesion(1, 1, 0, 0, binder ? mt.lmin : 0);
  e.set_binder_integration(mode == BenchMode::Asbal1995 ? BinderIntegration::Asbal1995 : BinderIntegration::Exact);
  if (mode == BenchMode::Prony) {
    const PronyBinder pn = bench_prony(mt);
    e.set_binder_prony(1, 1, pn, scaled(pn, 0.5));
  }
  double rmin = p.radius[0];
  for (double r : p.radius) rmin = std::min(rmin, r);
  const double mmin = mt.density * (4.0 / 3.0) * M_PI * rmin * rmin * rmin;
  e.set_fraction(mt.dt / (2 * std::sqrt(mmin / mt.kn)));  // Δt = f·2·sqrt(m_min/k_max) = dt
  // β = meff·γn/kn = frac/(π·freq) with frac = 0.5.
  const double beta = (mmin / 2) * lammps_gamma_n(mt.kn, mmin, mt.restitution) / mt.kn;
  if (beta > 0) e.set_damping(0.5, 0.5 / (M_PI * beta), false, true);
  return e;
}

PronyBinder bench_prony(const BenchMaterial& mt) {
  PronyBinder p;
  p.n = mt.prony_terms;
  for (int j = 0; j < p.n; ++j) {
    p.k[j] = mt.Km / p.n;
    p.tau[j] = mt.tau_min * std::pow(mt.tau_max / mt.tau_min, p.n > 1 ? j / (p.n - 1.0) : 0.0);
  }
  return p;
}

namespace {
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

double peak_rss_bytes() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) * 1024.0;
}

BenchResult run_bench(Packing p, BenchMode mode, long cycles, long warmup, int repeats, int threads,
                      const BenchMaterial& mt) {
  Engine e = bench_engine(p, mode, mt);
  const int n = p.size();
  p = Packing{};
  e.set_threads(threads);
  if (warmup > 0) e.cycle(warmup);
  BenchResult r;
  r.n = n;
  r.mode = bench_mode_name(mode);
  r.threads = threads;
  r.cycles = cycles;
  double best_cpu = 0;
  const long rebuilds0 = e.neighbour_stats().rebuilds;
  for (int k = 0; k < std::max(1, repeats); ++k) {
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    e.cycle(cycles);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double c = cpu_seconds() - c0;
    r.seconds.push_back(s);
    r.cpu_seconds.push_back(c);
    r.best_seconds = k == 0 ? s : std::min(r.best_seconds, s);
    best_cpu = k == 0 ? c : std::min(best_cpu, c);
  }
  r.particle_cycles_per_cpu_s = best_cpu > 0 ? static_cast<double>(r.n) * static_cast<double>(cycles) / best_cpu : 0;
  const Measurement m = e.measure();
  r.particle_cycles_per_s = r.best_seconds > 0 ? static_cast<double>(r.n) * static_cast<double>(cycles) / r.best_seconds : 0;
  r.contacts_per_particle = static_cast<double>(m.n_contacts) / r.n;
  r.coordination = m.coord;
  const Engine::NeighbourStats ns = e.neighbour_stats();
  r.listed_per_particle = static_cast<double>(ns.listed_pairs) / r.n;
  r.rebuilds_per_1000 = 1000.0 * static_cast<double>(ns.rebuilds - rebuilds0) /
                        static_cast<double>(cycles * std::max(1, repeats));
  r.solid_fraction = 1 - m.vma;
  r.peak_rss_bytes = peak_rss_bytes();
  r.peak_bytes_per_particle = r.peak_rss_bytes / r.n;
  return r;
}

double InterleavedResult::rate(std::size_t i) const {
  double total = 0;
  for (double t : runs[i].seconds) total += t;
  const double cycles = static_cast<double>(block) * static_cast<double>(runs[i].seconds.size());
  return total > 0 ? static_cast<double>(n) * cycles / total : 0;
}

std::vector<double> InterleavedResult::ratios(std::size_t i) const {
  std::vector<double> r;
  for (std::size_t k = 0; k < runs[i].seconds.size(); ++k) r.push_back(runs[0].seconds[k] / runs[i].seconds[k]);
  std::sort(r.begin(), r.end());
  return r;
}

InterleavedResult run_interleaved(Packing p, const std::vector<BenchMode>& modes, long block, long warmup,
                                  int rounds, const std::vector<int>& threads, const BenchMaterial& mt) {
  if (modes.empty() || threads.empty() || block < 1 || rounds < 1)
    throw std::invalid_argument("interleaved bench: needs modes, thread counts, block >= 1 and rounds >= 1");
  std::vector<Engine> engines;
  for (BenchMode m : modes) engines.push_back(bench_engine(p, m, mt));
  InterleavedResult r;
  r.n = p.size();
  p = Packing{};
  r.block = block;
  for (BenchMode m : modes)
    for (int t : threads) r.runs.push_back({bench_mode_name(m), t, {}});
  const auto engine_of = [&](std::size_t i) -> Engine& { return engines[i / threads.size()]; };
  for (std::size_t i = 0; i < r.runs.size(); ++i) {
    engine_of(i).set_threads(r.runs[i].threads);
    engine_of(i).cycle(std::max(1L, warmup));
  }
  for (int k = 0; k < rounds; ++k)
    for (std::size_t j = 0; j < r.runs.size(); ++j) {
      const std::size_t i = k % 2 == 0 ? j : r.runs.size() - 1 - j;
      Engine& e = engine_of(i);
      e.set_threads(r.runs[i].threads);
      const auto t0 = std::chrono::steady_clock::now();
      e.cycle(block);
      r.runs[i].seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
  return r;
}

PackingProtocol bench_protocol(int n) {
  PackingProtocol q;
  q.n = n;
  return q;
}

Packing bench_packing(int n, const std::string& dir, bool verbose) {
  const std::string csv = dir.empty() ? "" : fmt::format("{}/packing_{}.csv", dir, n);
  if (!csv.empty() && std::filesystem::exists(csv)) {
    Packing p = read_packing_csv(csv);
    double rmax = 0;
    for (double r : p.radius) rmax = std::max(rmax, r);
    const Packing before = p;
    sort_spatially(p, 2 * rmax);  // already so for packings saved by this program
    if (!(p == before)) {          // an older file: saved again in order (LAMMPS reads the same spheres)
      write_packing_csv(p, csv);
      write_lammps_data(p, BenchMaterial{}.density, fmt::format("{}/packing_{}.data", dir, n));
    }
    return p;
  }
  const auto t0 = std::chrono::steady_clock::now();
  Packing p;
  if (n >= kTileAbove && n % 8 == 0) {
    p = tile_packing(bench_packing(n / 8, dir, verbose), 2);
    sort_spatially(p, 2 * p.radius.front());
  } else {
    p = build_packing(bench_protocol(n), [&](const std::string& stage, const Measurement& m) {
      if (verbose)
        fmt::print(stderr, "packing {}: {} cycle {} solid fraction {:.4f} S0 {:.4g} Pa coordination {:.3f}\n", n,
                   stage, m.cycle, 1 - m.vma, m.s0, m.coord);
    });
  }
  if (verbose)
    fmt::print(stderr, "packing {}: built in {:.1f} s\n", n,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  if (!csv.empty()) {
    std::filesystem::create_directories(dir);
    write_packing_csv(p, csv);
    write_lammps_data(p, BenchMaterial{}.density, fmt::format("{}/packing_{}.data", dir, n));
  }
  return p;
}

std::string run_in_child(const std::function<std::string()>& f) {
  int fd[2];
  if (pipe(fd) != 0) throw std::runtime_error("bench: pipe failed");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("bench: fork failed");
  if (pid == 0) {
    close(fd[0]);
    std::string out;
    int code = 0;
    try {
      out = "ok\n" + f();
    } catch (const std::exception& ex) {
      out = std::string("error\n") + ex.what();
      code = 1;
    }
    for (std::size_t done = 0; done < out.size();) {
      const ssize_t w = write(fd[1], out.data() + done, out.size() - done);
      if (w <= 0) break;
      done += static_cast<std::size_t>(w);
    }
    close(fd[1]);
    std::fflush(stdout);
    std::fflush(stderr);
    _exit(code);
  }
  close(fd[1]);
  std::string got;
  char buf[4096];
  for (ssize_t r; (r = read(fd[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(r));
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got.starts_with("ok\n") && WIFEXITED(status) && WEXITSTATUS(status) == 0) return got.substr(3);
  if (got.starts_with("error\n")) throw std::runtime_error(got.substr(6));
  throw std::runtime_error(fmt::format("bench: the measuring process died (status {})", status));
}

namespace {
double exact_pressure(const Engine& e) {
  double w = 0;
  for (const ContactView& c : e.contacts()) w += c.force_on_b.dot(c.branch);
  const Vec3 L = e.cell();
  return w / (3 * L.x() * L.y() * L.z());
}
}  // namespace

StrainCheck strain_check(const Packing& p, double strain, long cycles, const BenchMaterial& mt, int threads) {
  if (cycles < 1 || !(strain > -1)) throw std::invalid_argument("strain check: needs cycles >= 1 and strain > -1");
  Engine e = bench_engine(p, BenchMode::Elastic, mt);
  e.set_threads(threads);
  const double rate = std::expm1(std::log1p(strain) / static_cast<double>(cycles)) / e.time_step();
  StrainCheck r;
  // The stress of a cycle is that of the positions before its motion step: cycle 1 gives the
  // packing's, and one cycle at rest after the strained ones gives the strained positions'.
  e.set_grid(rate, rate, rate, 0, 0, 0);
  e.cycle(1);
  r.p0_asbal = -e.measure().s0;
  r.p0_exact = exact_pressure(e);
  e.cycle(cycles - 1);
  e.set_grid(0, 0, 0, 0, 0, 0);
  e.cycle(1);
  r.p1_asbal = -e.measure().s0;
  r.p1_exact = exact_pressure(e);
  r.contacts_per_particle = static_cast<double>(e.contact_count()) / p.size();
  return r;
}

}  // namespace asbal::dem
