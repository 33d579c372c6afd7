// asbal specimen: a virtual specimen from a mix design (src/lab/), compacted to its air voids and saved
// as a state file that a deck's RESTART continues from.
#include <unistd.h>

#include <filesystem>
#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/rheology_binder.hpp"
#include "deck/state_file.hpp"
#include "lab/specimen.hpp"

namespace asbal::cli {

namespace {
struct SpecimenArgs {
  std::string gradation, out = "out/specimen", name = "specimen";
  lab::MixDesign mix;
  lab::SpecimenOptions opt;
  bool quiet = false;
};

nlohmann::ordered_json summary(const SpecimenArgs& a, const lab::SpecimenReport& r, int s_count) {
  const auto& d = r.design;
  auto sizes = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < r.classes.size(); ++i)
    sizes.push_back({{"size_type", i + 1}, {"sieve_lo_mm", r.classes[i].lo_mm}, {"sieve_hi_mm", r.classes[i].hi_mm},
                     {"diameter_mm", r.classes[i].diameter_mm}, {"count", r.classes[i].count}});
  return {{"gradation", a.gradation},
          {"design", {{"Pb_pct", a.mix.binder_pct}, {"Gsb", a.mix.Gsb}, {"Gb", a.mix.Gb}, {"Pba_pct", a.mix.absorbed_pct},
                      {"Va_pct", a.mix.air_voids_pct}, {"cut_mm", a.mix.cut_mm}, {"Gse", d.Gse}, {"Gmm", d.Gmm},
                      {"Gmb", d.Gmb}, {"VMA_pct", d.VMA}, {"VFA_pct", d.VFA}, {"Pbe_pct", d.Pbe},
                      {"surface_area_m2_per_kg", d.surface_area_m2_per_kg}, {"film_thickness_um", d.film_thickness_um},
                      {"sphere_fraction", d.sphere_fraction}, {"model_vma", d.model_vma}}},
          {"specimen", {{"particles", s_count}, {"seed", a.opt.seed},
                        {"cell_mm", {r.final.lx, r.final.ly, r.final.lz}}, {"Va_pct", r.Va}, {"VMA_pct", r.VMA},
                        {"VFA_pct", r.VFA}, {"model_vma", r.final.vma}, {"lmin_mm", r.lmin_mm},
                        {"mastic_coating_mm", r.mastic_coating_mm}, {"coordination", r.final.coord},
                        {"type1_contacts", r.final.n_type1}, {"type2_contacts", r.final.n_type2},
                        {"type1_coordination", 2.0 * static_cast<double>(r.final.n_type1) / s_count},
                        {"skeleton", a.opt.skeleton}, {"sphere_fraction", r.sphere_fraction},
                        {"lumped_fines", r.lumped_fines},
                        {"residual_s0_Pa", r.final.s0}, {"compaction_cycles", r.compaction_cycles},
                        {"rest_cycles", r.rest_cycles}, {"sizes", sizes}}},
          {"units", {{"length", "mm"}, {"stress", "Pa"}, {"contents", "percent by mass (Pb of mix, Pba of aggregate)"},
                     {"voids", "percent of the compacted mix (model_vma: fraction of the cell)"}}}};
}

void run_specimen(SpecimenArgs a) {
  a.mix.gradation = lab::read_gradation_file(a.gradation);
  lab::validate(a.mix);
  const bool tty = !a.quiet && ::isatty(2);
  if (tty)
    a.opt.progress = [](const std::string& stage, const dem::Measurement& m) {
      if (m.cycle % 1000 == 0) fmt::print(stderr, "\r{} cycle {} vma {:.4f} s0 {:.3g} Pa   ", stage, m.cycle, m.vma, m.s0);
    };
  auto s = lab::build_specimen(a.mix, a.opt);
  if (tty) fmt::print(stderr, "\n");
  std::filesystem::create_directories(a.out);
  const auto base = std::filesystem::path(a.out) / a.name;
  nlohmann::json settings{{"title", fmt::format("specimen from {}", a.gradation)}, {"log", false}, {"nbox", 27},
                          {"series", 0}, {"paraview", 0}, {"window", nlohmann::json::array({nullptr, nullptr, nullptr, nullptr, nullptr, nullptr})}};
  deck::write_state_file(base.string() + ".sav", {s.engine.serialize(), settings.dump()});
  const auto j = summary(a, s.report, s.engine.particle_count());
  write_file_atomic(base.string() + ".json", j.dump(2) + "\n");
  const auto& r = s.report;
  fmt::print("specimen of {} spheres from {} (above {} mm), cell {:.2f} x {:.2f} x {:.2f} mm\n",
             s.engine.particle_count(), a.gradation, a.mix.cut_mm, r.final.lx, r.final.ly, r.final.lz);
  fmt::print("design: Gmm {:.4f}, Gmb {:.4f}, VMA {:.2f} %, VFA {:.1f} %, Pbe {:.2f} %, film {:.2f} um\n", r.design.Gmm,
             r.design.Gmb, r.design.VMA, r.design.VFA, r.design.Pbe, r.design.film_thickness_um);
  fmt::print("specimen: Va {:.2f} %, VMA {:.2f} %, VFA {:.1f} % (model VMA {:.4f}, target {:.4f}); Lmin {:.3f} mm\n", r.Va,
             r.VMA, r.VFA, r.final.vma, r.target_model_vma, r.lmin_mm);
  fmt::print("coordination {:.2f} (Type I {:.2f}), Type I {} / Type II {} contacts, residual S0 {:.4g} Pa; {} + {} cycles\n",
             r.final.coord, 2.0 * static_cast<double>(r.final.n_type1) / s.engine.particle_count(), r.final.n_type1,
             r.final.n_type2, r.final.s0, r.compaction_cycles, r.rest_cycles);
  if (a.opt.skeleton)
    fmt::print("skeleton: the spheres fill {:.4f} of the cell (the design's coarse aggregate {:.4f}): they hold {:.1f} % "
               "of the fines' volume\n", r.sphere_fraction, r.design.sphere_fraction, 100 * r.lumped_fines);
  for (std::size_t i = 0; i < r.classes.size(); ++i)
    fmt::print("  size {}: {} spheres of {:.3f} mm ({}-{} mm)\n", i + 1, r.classes[i].count, r.classes[i].diameter_mm,
               r.classes[i].lo_mm, r.classes[i].hi_mm);
  fmt::print("wrote {}.sav (RESTART it from a deck), {}.json\n", base.string(), base.string());
}
}  // namespace

void add_specimen_command(CLI::App& app) {
  auto a = std::make_shared<SpecimenArgs>();
  auto* s = app.add_subcommand("specimen",
                               "Build a virtual specimen from a mix design: the aggregate above the cut size as spheres, "
                               "compacted by the servo to the design's air voids, saved as a state file");
  s->add_option("gradation", a->gradation, "gradation file: CSV sieve_mm,percent_passing or JSON {\"sieves\": [...]}")
      ->required();
  s->add_option("--binder-content", a->mix.binder_pct, "Pb, binder content (% by mass of mix), (0, 15]")->capture_default_str();
  s->add_option("--Gsb", a->mix.Gsb, "bulk specific gravity of the aggregate")->capture_default_str();
  s->add_option("--Gb", a->mix.Gb, "specific gravity of the binder")->capture_default_str();
  s->add_option("--absorbed", a->mix.absorbed_pct, "Pba, absorbed binder (% by mass of aggregate)")->capture_default_str();
  s->add_option("--air-voids", a->mix.air_voids_pct, "target air voids Va (%)")->capture_default_str();
  s->add_option("--cut", a->mix.cut_mm, "size (mm) below which aggregate is lumped into the mastic")->capture_default_str();
  s->add_option("-n,--particles", a->opt.particles, "about this many spheres")
      ->check(CLI::Range(1L, lab::kMaxSpecimenParticles))->capture_default_str();
  s->add_option("--seed", a->opt.seed, "seed of the placement")->capture_default_str();
  s->add_option("--lmin", a->opt.lmin_mm, "Lmin (mm); 0: twice the mastic coating on the spheres")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  s->add_option("--kn", a->opt.kn, "aggregate normal contact stiffness kn (Pa mm), Type I")->check(CLI::PositiveNumber)->capture_default_str();
  s->add_option("--ks", a->opt.ks, "aggregate shear contact stiffness ks (Pa mm), Type I")->check(CLI::PositiveNumber)->capture_default_str();
  s->add_option("--friction", a->opt.friction, "aggregate friction coefficient after compaction (Type I)")
      ->check(CLI::NonNegativeNumber)->capture_default_str();
  s->add_option("--pressure", a->opt.pressure_Pa, "compaction mean stress (Pa)")->check(CLI::PositiveNumber)->capture_default_str();
  auto* skeleton = s->add_flag("--skeleton", a->opt.skeleton,
              "compact at --pressure until the spheres jam (a stone skeleton) instead of to the design's volume; "
              "the spheres then also hold the share of the fines that fills the difference");
  s->add_option("--rest-stress", a->opt.rest_stress_Pa,
                "with --skeleton: mean stress (Pa, compression positive) servo-held during the rest")
      ->check(CLI::Range(0.0, 1e9))->needs(skeleton)->capture_default_str();
  s->add_option("--max-cycles", a->opt.max_cycles, "compaction budget (cycles)")->check(CLI::Range(1L, 100'000'000L))->capture_default_str();
  s->add_option("--strain-per-cycle", a->opt.strain_per_cycle, "the servo's rate limit as a strain per cycle")
      ->check(CLI::Range(1e-7, 1e-3))->capture_default_str();
  s->add_option("--rest-cycles", a->opt.rest_cycles, "cycles of rest after the target")->check(CLI::Range(0L, 10'000'000L))->capture_default_str();
  s->add_option("--threads", a->opt.threads, "engine threads (the result does not depend on them)")->check(CLI::Range(1, 256));
  s->add_option("--out", a->out, "output directory")->capture_default_str();
  s->add_option("--name", a->name, "file name stem of NAME.sav and NAME.json")->capture_default_str();
  s->add_flag("--quiet", a->quiet, "no progress line (it is shown only on a terminal)");
  s->footer("Units: mm, s, Pa (the dissertation's decks). Volumetrics as AASHTO R 35: Gmm from Pb, Gse (from Pba), Gb; "
            "Gmb = Gmm (1 - Va); VMA = 100 - Gmb Ps/Gsb; VFA = 100 (VMA - Va)/VMA; film thickness by Hveem's surface-area "
            "factors.\nThe model VMA is the cell not filled by the spheres: the mastic (fines, binder) and the air.");
  s->callback([a] { run_specimen(*a); });
}

}  // namespace asbal::cli
