// Mix-design volumetrics (the relations of AASHTO R 35 / Asphalt Institute MS-2) and what they mean for
// a particle model in which spheres stand for the aggregate above a cut size and the finer aggregate
// with the binder forms the mastic.
//
// Specific gravities are dimensionless; contents in percent: Pb by mass of mix, Pba by mass of aggregate,
// Va, VMA, VFA by volume of compacted mix (VFA: of the VMA).
#pragma once

#include <string>
#include <vector>

#include "lab/gradation.hpp"

namespace asbal::lab {

struct MixDesign {
  Gradation gradation;
  double binder_pct = 5.0;     // Pb, % by mass of mix, in (0, 15]
  double Gsb = 2.65;           // bulk specific gravity of the aggregate
  double Gb = 1.03;            // specific gravity of the binder
  double absorbed_pct = 0.5;   // Pba, % by mass of aggregate, in [0, Pb·100/Ps)
  double air_voids_pct = 4.0;  // target Va, in (0, 30)
  double cut_mm = 2.36;        // aggregate finer than this is lumped into the mastic
};

// Throws std::invalid_argument naming the quantity, its value and the range expected.
void validate(const MixDesign& m);

struct Volumetrics {
  double Ps = 0;           // aggregate, % by mass of mix
  double Gse = 0;          // effective specific gravity of the aggregate (from Pba)
  double Gmm = 0;          // theoretical maximum specific gravity of the mix
  double Gmb = 0;          // bulk specific gravity of the compacted mix at the target Va
  double Va = 0, VMA = 0, VFA = 0;
  double Pbe = 0;          // effective binder, % by mass of mix
  double surface_area_m2_per_kg = 0;  // of the aggregate, Hveem's surface-area factors
  double film_thickness_um = 0;       // effective binder volume / aggregate surface area
  // The model: spheres for the aggregate coarser than the cut.
  double coarse_pct = 0;              // % of the aggregate's mass retained on the cut sieve
  double sphere_fraction = 0;         // volume of the spheres / volume of the mix
  double model_vma = 0;               // 1 − sphere_fraction: the engine's `vma` of the specimen
  double mastic_binder_fraction = 0;  // binder volume / mastic volume (mastic: fines + binder + air)
};

Volumetrics volumetrics(const MixDesign& m);

// One sieve interval of the spheres: diameters in [lo, hi) mm, represented by one diameter (the
// geometric mean of the interval), its share of the sphere volume, and the count in a cell.
struct SizeClass {
  double lo_mm = 0, hi_mm = 0, diameter_mm = 0;
  double volume_fraction = 0;  // of the mix volume
  long count = 0;
};

// The sphere sizes and counts that put the mix's coarse aggregate into a cell of `cell_mm3` (mm³);
// intervals whose count rounds to zero are kept with count 0. Throws when no aggregate is above the cut.
std::vector<SizeClass> size_classes(const MixDesign& m, const Volumetrics& v, double cell_mm3);
// The cube edge (mm) that holds about `n` spheres of the mix.
double cell_edge_for(const MixDesign& m, const Volumetrics& v, long n);

}  // namespace asbal::lab
