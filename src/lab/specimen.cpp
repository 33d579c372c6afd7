#include "lab/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::lab {

namespace {
double sphere_volume(double d) { return std::numbers::pi / 6 * d * d * d; }

// The specimen's air voids, VMA and VFA at cell volume V: spheres Vs, the design's mastic solids
// (fines and binder) in proportion to Vs, everything else air.
void volumetrics_at(const Volumetrics& d, double Vs, double V, SpecimenReport& r) {
  const double solids_per_sphere = (d.model_vma - d.Va / 100) / d.sphere_fraction;
  const double fines_per_sphere = (1 - d.VMA / 100 - d.sphere_fraction) / d.sphere_fraction;
  r.Va = 100 * (1 - Vs * (1 + solids_per_sphere) / V);
  r.VMA = 100 * (1 - Vs * (1 + fines_per_sphere) / V);
  r.VFA = 100 * (r.VMA - r.Va) / r.VMA;
}
}  // namespace

Specimen build_specimen(const MixDesign& mix, const SpecimenOptions& opt) {
  const Volumetrics design = volumetrics(mix);
  if (design.sphere_fraction > kMaxSphereFraction)
    throw std::invalid_argument(fmt::format(
        "{}: at Va {} % the spheres (aggregate above {} mm) would fill {:.3f} of the volume, more than random "
        "packing reaches ({}); lower the cut size or raise the air voids", mix.gradation.source, mix.air_voids_pct,
        mix.cut_mm, design.sphere_fraction, kMaxSphereFraction));
  if (opt.particles < 1 || opt.particles > kMaxSpecimenParticles)
    throw std::invalid_argument(fmt::format("particles {}: expected 1 to {}", opt.particles, kMaxSpecimenParticles));
  if (!(opt.placement_fraction > 0 && opt.placement_fraction < design.sphere_fraction && opt.placement_fraction <= 0.35))
    throw std::invalid_argument(fmt::format("placement fraction {}: expected (0, min(0.35, {:.3f}))",
                                            opt.placement_fraction, design.sphere_fraction));

  SpecimenReport rep;
  rep.design = design;
  const double edge_final = cell_edge_for(mix, design, opt.particles);
  rep.classes = size_classes(mix, design, edge_final * edge_final * edge_final);
  rep.classes.erase(std::remove_if(rep.classes.begin(), rep.classes.end(), [](const SizeClass& c) { return c.count == 0; }),
                    rep.classes.end());
  if (rep.classes.size() > static_cast<std::size_t>(dem::kTypes))
    throw std::invalid_argument(fmt::format("{}: {} sieve intervals above {} mm, the engine has {} size types",
                                            mix.gradation.source, rep.classes.size(), mix.cut_mm, dem::kTypes));
  double Vs = 0, area = 0;
  long n = 0;
  for (const auto& c : rep.classes) {
    Vs += static_cast<double>(c.count) * sphere_volume(c.diameter_mm);
    area += static_cast<double>(c.count) * std::numbers::pi * c.diameter_mm * c.diameter_mm;
    n += c.count;
  }
  // Mastic around the spheres at the design: the cell volume less the spheres, over their surface.
  const double V_design = Vs / design.sphere_fraction;
  rep.mastic_coating_mm = (V_design - Vs) / area;
  rep.lmin_mm = opt.lmin_mm > 0 ? opt.lmin_mm : 2 * rep.mastic_coating_mm;
  rep.target_model_vma = design.model_vma;

  const double edge0 = std::cbrt(Vs / opt.placement_fraction);
  const double dmax = rep.classes.front().diameter_mm;
  if (edge0 < 2 * (dmax + rep.lmin_mm) * 1.5 || std::cbrt(V_design) < 2 * (dmax + rep.lmin_mm))
    throw std::invalid_argument(fmt::format(
        "{} particles make a cell of {:.3g} mm, less than twice the largest contact range ({:.3g} mm): ask for more",
        opt.particles, std::cbrt(V_design), 2 * (dmax + rep.lmin_mm)));

  dem::Engine e(edge0, edge0, edge0, 27, static_cast<int>(n), opt.seed);
  e.set_threads(opt.threads);
  for (std::size_t i = 0; i < rep.classes.size(); ++i) {
    const int t = static_cast<int>(i) + 1;
    e.set_radius(t, rep.classes[i].diameter_mm / 2);
    e.set_density(t, opt.density);
  }
  for (std::size_t i = 0; i < rep.classes.size(); ++i)
    e.generate(static_cast<int>(rep.classes[i].count), static_cast<int>(i) + 1, 1);
  e.set_normal(1, 1, opt.kn, opt.binder_n);
  e.set_shear(1, 1, opt.ks, opt.binder_s);
  e.set_friction(1, 1, opt.compaction_friction, opt.binder_friction);
  e.set_cohesion(1, 1, opt.cohesion, opt.binder_cohesion, rep.lmin_mm);
  e.set_damping(0.5, 0.25, true, false);
  e.set_fraction(opt.fraction);
  e.set_time_step_rule(dem::TimeStepRule::Total);  // a new specimen: every binder sets the step (§6)

  // Compaction: the servo holds S0 = −p (velocity mode), the rate clipped to strain_per_cycle.
  const double dt = e.time_step();
  const double edmax = opt.strain_per_cycle / dt;
  e.set_servo_mode(dem::ServoMode::Direct);
  e.set_gain(edmax / opt.pressure_Pa, edmax);
  dem::ServoTargets s0;
  s0.s0 = -opt.pressure_Pa;
  auto model_vma = [&] {
    const auto L = e.cell();
    return 1 - Vs / (L.x() * L.y() * L.z());
  };
  double best = model_vma();
  long since_progress = 0;
  // Skeleton mode: jammed once the mean stress holds the pressure and the sphere fraction gains less
  // than kJamGain in 20 checks.
  constexpr double kJamGain = 2e-4;
  std::vector<double> recent;
  auto jammed = [&] {
    recent.push_back(model_vma());
    if (recent.size() > 21) recent.erase(recent.begin());
    return recent.size() == 21 && recent.front() - recent.back() < kJamGain &&
           std::abs(e.measure().s0 + opt.pressure_Pa) < 0.02 * opt.pressure_Pa;
  };
  while (opt.skeleton ? !jammed() : model_vma() > rep.target_model_vma) {
    if (rep.compaction_cycles >= opt.max_cycles)
      throw std::runtime_error(
          opt.skeleton ? fmt::format("compaction: the spheres have not jammed under {} kPa after {} cycles (model VMA "
                                     "{:.4f}, mean stress {:.4g} Pa; raise the cycle budget)",
                                     opt.pressure_Pa / 1e3, rep.compaction_cycles, model_vma(), e.measure().s0)
                       : fmt::format("compaction: model VMA {:.4f} after {} cycles, target {:.4f} (raise the cycle "
                                     "budget or the pressure)", model_vma(), rep.compaction_cycles, rep.target_model_vma));
    // Near the target, steps short enough not to pass it by more than one cycle's strain.
    const double remaining = std::log((1 - model_vma()) / (1 - rep.target_model_vma)) * -1;
    const long n_next = opt.skeleton ? opt.check_every
                                     : std::clamp(static_cast<long>(remaining / (3 * opt.strain_per_cycle)), 1L, opt.check_every);
    e.cycle(n_next, s0);
    rep.compaction_cycles += n_next;
    if (opt.progress) opt.progress("compaction", e.measure());
    if (model_vma() < best - 1e-6) {
      best = model_vma(), since_progress = 0;
    } else if (!opt.skeleton && (since_progress += n_next) >= 20 * opt.check_every) {
      throw std::runtime_error(fmt::format(
          "compaction stalls at model VMA {:.4f} (target {:.4f}) under {} kPa: the gradation does not reach Va {} % "
          "here", model_vma(), rep.target_model_vma, opt.pressure_Pa / 1e3, mix.air_voids_pct));
    }
  }
  // Rest with the friction restored: at the reached volume, or (skeleton) at the rest stress.
  e.set_grid(0, 0, 0, 0, 0, 0);
  e.set_friction(1, 1, opt.friction, opt.binder_friction);
  dem::ServoTargets rest;
  rest.s0 = -opt.rest_stress_Pa;
  for (long done = 0; done < opt.rest_cycles; done += opt.check_every) {
    if (opt.skeleton)
      e.cycle(std::min(opt.check_every, opt.rest_cycles - done), rest);
    else
      e.cycle(std::min(opt.check_every, opt.rest_cycles - done));
    if (opt.progress) opt.progress("rest", e.measure());
  }
  e.set_grid(0, 0, 0, 0, 0, 0);
  rep.rest_cycles = opt.rest_cycles;
  e.zero_strains();
  rep.final = e.measure();
  const auto L = e.cell();
  const double V = L.x() * L.y() * L.z();
  rep.sphere_fraction = Vs / V;
  if (!opt.skeleton) {
    volumetrics_at(design, Vs, V, rep);
  } else {
    // The spheres hold the coarse aggregate and part of the fines; the mastic and air are the design's.
    const double fines = 1 - design.VMA / 100 - design.sphere_fraction;
    rep.lumped_fines = (rep.sphere_fraction - design.sphere_fraction) / fines;
    if (!(rep.lumped_fines >= 0 && rep.lumped_fines <= 1))
      throw std::runtime_error(fmt::format(
          "skeleton: the spheres jam at {:.4f} of the cell, the design's coarse aggregate and fines fill {:.4f} and "
          "{:.4f}: the fines cannot make up the difference", rep.sphere_fraction, design.sphere_fraction, fines));
    rep.Va = design.Va, rep.VMA = design.VMA, rep.VFA = design.VFA;
  }
  return {std::move(e), rep};
}

}  // namespace asbal::lab
