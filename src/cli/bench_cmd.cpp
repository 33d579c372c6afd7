// asbal bench: engine throughput on dense periodic packings (docs/performance.md). Each measurement
// runs in its own process so that its peak memory is its own.
#include <unistd.h>

#include <memory>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "deck/file_util.hpp"
#include "dem/bench.hpp"

namespace asbal::cli {

namespace {

struct Args {
  std::vector<int> n{512, 10000, 100000};
  std::vector<std::string> mode{"all"};
  long cycles = 0, warmup = -1;
  int repeats = 2;
  std::vector<int> threads{1};
  std::string packing_dir = "packings", json;
  bool write_packing = false;
  double restitution = 0.5;
  int prony_terms = dem::BenchMaterial{}.prony_terms;
  double strain = 0;
  long interleave = 0;
  int rounds = 10;
};

nlohmann::json to_json(const dem::BenchResult& r) {
  return {{"n", r.n},
          {"mode", r.mode},
          {"threads", r.threads},
          {"cycles", r.cycles},
          {"seconds", r.seconds},
          {"best_seconds", r.best_seconds},
          {"particle_cycles_per_s", r.particle_cycles_per_s},
          {"cpu_seconds", r.cpu_seconds},
          {"particle_cycles_per_cpu_s", r.particle_cycles_per_cpu_s},
          {"contacts_per_particle", r.contacts_per_particle},
          {"coordination", r.coordination},
          {"listed_per_particle", r.listed_per_particle},
          {"rebuilds_per_1000_cycles", r.rebuilds_per_1000},
          {"solid_fraction", r.solid_fraction},
          {"peak_rss_bytes", r.peak_rss_bytes},
          {"peak_bytes_per_particle", r.peak_bytes_per_particle}};
}

void write_json(const std::string& path, const nlohmann::json& j) {
  if (!path.empty()) deck::write_file_atomic(path, j.dump(2) + "\n");
}

void ensure_packings(const Args& a) {
  for (int n : a.n)
    dem::run_in_child([&] {
      dem::bench_packing(n, a.packing_dir, true);
      return std::string();
    });
}

void strain_command(const Args& a) {
  nlohmann::json out = nlohmann::json::array();
  const long cycles = a.cycles > 0 ? a.cycles : 2000;
  for (int n : a.n) {
    const std::string s = dem::run_in_child([&] {
      const dem::Packing p = dem::bench_packing(n, a.packing_dir, false);
      dem::BenchMaterial mt;
      mt.restitution = a.restitution;
      mt.prony_terms = a.prony_terms;
      const dem::StrainCheck c = dem::strain_check(p, a.strain, cycles, mt, a.threads.front());
      return nlohmann::json{{"n", n},
                            {"strain", a.strain},
                            {"cycles", cycles},
                            {"restitution", a.restitution},
                            {"p0_asbal", c.p0_asbal},
                            {"p0_exact", c.p0_exact},
                            {"p1_asbal", c.p1_asbal},
                            {"p1_exact", c.p1_exact},
                            {"contacts_per_particle", c.contacts_per_particle}}
          .dump();
    });
    const auto j = nlohmann::json::parse(s);
    fmt::print("n {}  strain {:g} over {} cycles  pressure (Pa): before {:.6g} (exact branch {:.6g})  "
               "after {:.6g} (exact branch {:.6g})\n",
               n, a.strain, cycles, j["p0_asbal"].get<double>(), j["p0_exact"].get<double>(),
               j["p1_asbal"].get<double>(), j["p1_exact"].get<double>());
    out.push_back(j);
  }
  write_json(a.json, out);
}

void interleaved_command(const Args& a, const std::vector<dem::BenchMode>& modes) {
  nlohmann::json out = nlohmann::json::array();
  for (int n : a.n) {
    const long warmup = a.warmup >= 0 ? a.warmup : a.interleave;
    const std::string s = dem::run_in_child([&] {
      dem::BenchMaterial mt;
      mt.restitution = a.restitution;
      mt.prony_terms = a.prony_terms;
      const dem::InterleavedResult r =
          dem::run_interleaved(dem::bench_packing(n, a.packing_dir, false), modes, a.interleave, warmup, a.rounds,
                               a.threads, mt);
      nlohmann::json j{{"n", r.n}, {"block_cycles", r.block}, {"rounds", a.rounds}, {"runs", nlohmann::json::array()}};
      for (std::size_t i = 0; i < r.runs.size(); ++i)
        j["runs"].push_back({{"mode", r.runs[i].mode},
                             {"threads", r.runs[i].threads},
                             {"block_seconds", r.runs[i].seconds},
                             {"particle_cycles_per_s", r.rate(i)},
                             {"ratios_to_first", r.ratios(i)}});
      return j.dump();
    });
    const auto j = nlohmann::json::parse(s);
    fmt::print("N {}: {} rounds of {} cycles of each run in turn; rates relative to the first run\n", n, a.rounds,
               a.interleave);
    fmt::print("{:>10} {:>3} {:>12} {:>9} {:>9} {:>26}\n", "mode", "thr", "Mpart-cyc/s", "rate/1st", "cost/1st",
               "rate/1st by round: median min max");
    const double base = j["runs"][0]["particle_cycles_per_s"].get<double>();
    for (const auto& c : j["runs"]) {
      const auto q = c["ratios_to_first"].get<std::vector<double>>();
      const double median = q.size() % 2 ? q[q.size() / 2] : 0.5 * (q[q.size() / 2 - 1] + q[q.size() / 2]);
      const double rel = c["particle_cycles_per_s"].get<double>() / base;
      fmt::print("{:>10} {:>3} {:>12.3f} {:>9.3f} {:>9.3f} {:>14.3f} {:>5.3f} {:>5.3f}\n", c["mode"].get<std::string>(),
                 c["threads"].get<int>(), c["particle_cycles_per_s"].get<double>() / 1e6, rel, 1 / rel, median,
                 q.front(), q.back());
    }
    std::fflush(stdout);
    out.push_back(j);
  }
  write_json(a.json, {{"cpus", sysconf(_SC_NPROCESSORS_ONLN)}, {"dt", dem::BenchMaterial{}.dt}, {"interleaved", out}});
}

void bench_command(const Args& a) {
  std::vector<dem::BenchMode> modes;
  for (const std::string& m : a.mode)
    if (m == "all")
      modes.insert(modes.end(), {dem::BenchMode::Elastic, dem::BenchMode::Binder, dem::BenchMode::Asbal1995});
    else
      modes.push_back(dem::bench_mode(m));
  ensure_packings(a);
  if (a.write_packing) {
    for (int n : a.n) fmt::print("{}/packing_{}.csv and .data\n", a.packing_dir, n);
    return;
  }
  if (a.strain != 0) return strain_command(a);
  if (a.interleave > 0) return interleaved_command(a, modes);
  nlohmann::json results = nlohmann::json::array();
  fmt::print("{:>8} {:>10} {:>3} {:>7} {:>9} {:>12} {:>12} {:>9} {:>6} {:>6} {:>9} {:>7} {:>9}\n", "N", "mode", "thr", "cycles",
             "best s", "Mpart-cyc/s", "per CPU-s", "contacts", "coord", "phi", "B/part", "listed", "rebuilds/1000");
  for (int n : a.n)
    for (dem::BenchMode m : modes)
      for (int t : a.threads) {
        const long cycles = a.cycles > 0 ? a.cycles : std::max(10L, 10'000'000L / n);
        const long warmup = a.warmup >= 0 ? a.warmup : std::max(5L, cycles / 5);
        const std::string s = dem::run_in_child([&] {
          dem::BenchMaterial mt;
          mt.restitution = a.restitution;
          mt.prony_terms = a.prony_terms;
          return to_json(dem::run_bench(dem::bench_packing(n, a.packing_dir, false), m, cycles, warmup, a.repeats, t, mt)).dump();
        });
        const auto j = nlohmann::json::parse(s);
        fmt::print("{:>8} {:>10} {:>3} {:>7} {:>9.4f} {:>12.3f} {:>12.3f} {:>9.3f} {:>6.3f} {:>6.4f} {:>9.0f} {:>7.3f} {:>9.1f}\n", n,
                   j["mode"].get<std::string>(), t, cycles, j["best_seconds"].get<double>(),
                   j["particle_cycles_per_s"].get<double>() / 1e6,
                   j["particle_cycles_per_cpu_s"].get<double>() / 1e6, j["contacts_per_particle"].get<double>(),
                   j["coordination"].get<double>(), j["solid_fraction"].get<double>(),
                   j["peak_bytes_per_particle"].get<double>(), j["listed_per_particle"].get<double>(),
                   j["rebuilds_per_1000_cycles"].get<double>());
        std::fflush(stdout);
        results.push_back(j);
      }
  write_json(a.json, {{"cpus", sysconf(_SC_NPROCESSORS_ONLN)}, {"dt", dem::BenchMaterial{}.dt}, {"results", results}});
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto a = std::make_shared<Args>();
  auto* b = app.add_subcommand("bench",
                               "Engine throughput on dense periodic packings of 6 mm spheres (SI units, dt 2e-6 s): "
                               "particle-cycles per second, contacts and peak memory per particle");
  b->add_option("--n", a->n, "particle counts, comma-separated (default 512,10000,100000)")
      ->delimiter(',')
      ->check(CLI::Range(2, 100'000'000));
  b->add_option("--mode", a->mode,
                "elastic | binder | asbal1995 | prony | all (the first three), or several comma-separated (default "
                "all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"elastic", "binder", "asbal1995", "prony", "all"}));
  b->add_option("--prony-terms", a->prony_terms,
                fmt::format("terms of the prony mode's binder (default {})", dem::BenchMaterial{}.prony_terms))
      ->check(CLI::Range(1, dem::kMaxBinderTerms));
  b->add_option("--cycles", a->cycles, "cycles per timed run (default 1e7/N, at least 10)")->check(CLI::PositiveNumber);
  b->add_option("--warmup", a->warmup, "cycles before timing (default cycles/5)")->check(CLI::NonNegativeNumber);
  b->add_option("--repeats", a->repeats, "timed runs; the best counts (default 2)")->check(CLI::PositiveNumber);
  b->add_option("--threads", a->threads, "OpenMP thread counts, comma-separated (default 1)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  b->add_option("--packing-dir", a->packing_dir,
                "where packing_N.csv (and packing_N.data for LAMMPS) are read, or built and saved (default packings)");
  b->add_option("--json", a->json, "write the results as JSON to this file");
  b->add_flag("--write-packing", a->write_packing, "only build and save the packings");
  b->add_option("--restitution", a->restitution,
                "restitution of the equivalent viscous contact damping (default 0.5; 0: none)")
      ->check(CLI::Range(0.0, 1.0));
  b->add_option("--strain", a->strain,
                "instead of timing: isotropic strain of each edge (negative: compression) over --cycles "
                "(default 2000) in elastic mode; prints the mean pressure before and after");
  b->add_option("--interleave", a->interleave,
                "instead of a process per run: one engine per mode, their cycles in blocks of this many, "
                "each (mode, thread count) in turn (the machine's changing speed then falls on all alike); "
                "prints each run's rate relative to the first")
      ->check(CLI::PositiveNumber);
  b->add_option("--rounds", a->rounds, "with --interleave: blocks of each (mode, thread count) (default 10)")
      ->check(CLI::PositiveNumber);
  b->callback([a] { bench_command(*a); });
}

}  // namespace asbal::cli
