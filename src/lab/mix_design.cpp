#include "lab/mix_design.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::lab {

namespace {
void need(bool ok, const char* what, double v, const char* expected) {
  if (!ok) throw std::invalid_argument(fmt::format("{} = {}: expected {}", what, v, expected));
}

// Hveem's surface-area factors (m²/kg of aggregate per 100 % passing), the constant being the
// largest sieve's.
constexpr double kLargest = 0.41;
constexpr std::array<std::array<double, 2>, 7> kFactors{{
    {4.75, 0.41}, {2.36, 0.82}, {1.18, 1.64}, {0.6, 2.87}, {0.3, 6.14}, {0.15, 12.29}, {0.075, 32.77}}};
}  // namespace

void validate(const MixDesign& m) {
  need(std::isfinite(m.binder_pct) && m.binder_pct > 0 && m.binder_pct <= 15, "binder content Pb (% of mix)",
       m.binder_pct, "a value in (0, 15]");
  need(std::isfinite(m.Gsb) && m.Gsb > 1 && m.Gsb < 5, "aggregate bulk specific gravity Gsb", m.Gsb, "a value in (1, 5)");
  need(std::isfinite(m.Gb) && m.Gb > 0.8 && m.Gb < 1.5, "binder specific gravity Gb", m.Gb, "a value in (0.8, 1.5)");
  const double Ps = 100 - m.binder_pct;
  need(std::isfinite(m.absorbed_pct) && m.absorbed_pct >= 0 && m.absorbed_pct * Ps / 100 < m.binder_pct,
       "absorbed binder Pba (% of aggregate)", m.absorbed_pct, "a value >= 0 that leaves effective binder");
  need(std::isfinite(m.air_voids_pct) && m.air_voids_pct > 0 && m.air_voids_pct < 30, "air voids Va (%)",
       m.air_voids_pct, "a value in (0, 30)");
  need(std::isfinite(m.cut_mm) && m.cut_mm > 0, "cut size (mm)", m.cut_mm, "a positive size");
}

Volumetrics volumetrics(const MixDesign& m) {
  validate(m);
  Volumetrics v;
  v.Ps = 100 - m.binder_pct;
  v.Gse = m.Gsb / (1 - m.absorbed_pct * m.Gsb / (100 * m.Gb));
  v.Gmm = 100 / (v.Ps / v.Gse + m.binder_pct / m.Gb);
  v.Va = m.air_voids_pct;
  v.Gmb = v.Gmm * (1 - v.Va / 100);
  v.VMA = 100 - v.Gmb * v.Ps / m.Gsb;
  v.VFA = 100 * (v.VMA - v.Va) / v.VMA;
  v.Pbe = m.binder_pct - m.absorbed_pct * v.Ps / 100;
  v.surface_area_m2_per_kg = kLargest;
  for (const auto& [d, f] : kFactors) v.surface_area_m2_per_kg += f * m.gradation.passing(d) / 100;
  // Effective binder per kg of aggregate: Pbe/Ps kg, Pbe/(Ps Gb) litres; 1 L/m² = 1000 µm.
  v.film_thickness_um = 1000 * v.Pbe / (v.Ps * m.Gb * v.surface_area_m2_per_kg);
  v.coarse_pct = 100 - m.gradation.passing(m.cut_mm);
  if (!(v.coarse_pct > 0))
    throw std::invalid_argument(fmt::format("{}: no aggregate is coarser than the cut size {} mm", m.gradation.source, m.cut_mm));
  v.sphere_fraction = v.Gmb * (v.Ps / 100) * (v.coarse_pct / 100) / m.Gsb;
  v.model_vma = 1 - v.sphere_fraction;
  const double binder = v.Gmb * (m.binder_pct / 100) / m.Gb;
  v.mastic_binder_fraction = binder / v.model_vma;
  return v;
}

std::vector<SizeClass> size_classes(const MixDesign& m, const Volumetrics& v, double cell_mm3) {
  if (!(cell_mm3 > 0 && std::isfinite(cell_mm3)))
    throw std::invalid_argument(fmt::format("cell volume {} mm³: expected a positive volume", cell_mm3));
  std::vector<SizeClass> out;
  const auto& s = m.gradation.sieves;
  for (std::size_t i = s.size(); i-- > 1;) {
    const double hi = s[i].size_mm, lo = std::max(s[i - 1].size_mm, m.cut_mm);
    if (hi <= m.cut_mm) break;
    const double mass_pct = m.gradation.passing(hi) - m.gradation.passing(lo);
    if (mass_pct <= 0) continue;
    SizeClass c{lo, hi, std::sqrt(lo * hi), v.sphere_fraction * mass_pct / v.coarse_pct, 0};
    const double one = std::numbers::pi / 6 * c.diameter_mm * c.diameter_mm * c.diameter_mm;
    const double n = std::round(c.volume_fraction * cell_mm3 / one);
    if (n > 1e9) throw std::invalid_argument(fmt::format("{:.3g} spheres of {} mm: more than 10^9", n, c.diameter_mm));
    c.count = static_cast<long>(n);
    out.push_back(c);
  }
  return out;
}

double cell_edge_for(const MixDesign& m, const Volumetrics& v, long n) {
  if (n < 1) throw std::invalid_argument(fmt::format("particle count {}: expected at least 1", n));
  double per_mm3 = 0;
  for (const auto& c : size_classes(m, v, 1.0))
    per_mm3 += c.volume_fraction / (std::numbers::pi / 6 * c.diameter_mm * c.diameter_mm * c.diameter_mm);
  return std::cbrt(static_cast<double>(n) / per_mm3);
}

}  // namespace asbal::lab
