// Contact detection: a cell list (boxes at least one contact range wide) over the periodic,
// shear-stepped cell. The pair list it returns is sorted by (a, b) and does not depend on the
// number of threads.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/cell.hpp"
#include "dem/state.hpp"

namespace asbal::dem {

// A pair is a contact while L ≤ Lmin + kGapTolerance·(Ra + Rb).
inline constexpr double kGapTolerance = 1e-9;

using LminTable = std::array<std::array<double, kTypes>, kTypes>;

inline bool within_contact_range(double distance, double ra, double rb, double lmin) {
  return distance - (ra + rb) <= lmin + kGapTolerance * (ra + rb);
}

struct PairList {
  LargeVector<int> a, b;
  std::size_t size() const { return a.size(); }
};

struct BinGrid {
  std::array<int, 3> n{1, 1, 1};
  Vec3 width = Vec3::Ones(), inv_width = Vec3::Ones();
  double step = 0;  // the cell's shear step brought into [0, lx)
  LargeVector<int> start;  // CSR: particles of bin k are items[start[k] .. start[k+1])
  LargeVector<int> items;
  // scratch of fill() and of the searches: each particle's bin, the pairs each thread but the first
  // found (given back once joined to the list)
  LargeVector<int> bin_of_item;
  std::vector<PairList> thread_pairs;

  int bin_of(const Vec3& x) const;
  // Boxes no narrower than range, at most about max_bins of them, for the cell g (which the searches
  // below are then given).
  void shape(const CellGeom& g, double range, long max_bins);
  void fill(const LargeVector<Vec3>& pos);

  // Calls f(first, last, offset) for every run of bins first .. last − 1 (consecutive along x, one
  // image) that together hold every bin image that can have a particle within `range` of x (range ≤
  // width): offset is what takes the run's particles to that image (periods and the shear step).
  // Their particles are items[start[first] .. start[last]). With fewer than 3 bins along an axis a
  // bin comes up once per image.
  template <class F>
  void for_each_run_near(const CellGeom& g, const Vec3& x, double range, F&& f) const;
  // Calls f(bin) once for every bin that can hold a particle within `range` of x.
  template <class F>
  void for_each_bin_near(const CellGeom& g, const Vec3& x, double range, F&& f) const;
};

// Every pair within contact range (gap ≤ Lmin of the pair's surface types + tolerance) plus `skin`;
// `expected`: about how many there will be (room is made for them at once). Thread t lists the
// pairs of particles [split[t], split[t + 1]) if a split is given (it must end at the particle
// count), of an even share of them otherwise.
// Throws std::runtime_error if an edge of the cell is not more than twice the largest range.
void find_contact_pairs(const Particles& p, const LminTable& lmin, const CellGeom& g, int threads,
                        BinGrid& grid, PairList& out, double skin = 0, std::size_t expected = 0,
                        const std::vector<int>* split = nullptr);

// The largest contact range 2·Rmax + Lmin,max (with tolerance).
double contact_range(const Particles& p, const LminTable& lmin);

// --- template definition ---

template <class F>
void BinGrid::for_each_run_near(const CellGeom& g, const Vec3& x, double range, F&& f) const {
  const auto split = [](int i, int m, int& period) {  // i = period·m + the returned index in [0, m)
    period = 0;
    while (i < 0) i += m, --period;
    while (i >= m) i -= m, ++period;
    return i;
  };
  // (bounds by the inverse widths: their rounding moves a bound by far less than the margin the range
  // has over every reach, so no box that can hold a particle within reach is left out)
  const int y0 = static_cast<int>(std::floor((x.y() - range) * inv_width.y()));
  const int y1 = static_cast<int>(std::floor((x.y() + range) * inv_width.y()));
  const int z0 = static_cast<int>(std::floor((x.z() - range) * inv_width.z()));
  const int z1 = static_cast<int>(std::floor((x.z() + range) * inv_width.z()));
  for (int iy = y0; iy <= y1; ++iy) {
    int ky = 0;  // rows beyond the y faces are seen through the shear step
    const int ry = split(iy, n[1], ky);
    const double shift = -ky * step;
    const int x0 = static_cast<int>(std::floor((x.x() - range + shift) * inv_width.x()));
    const int x1 = static_cast<int>(std::floor((x.x() + range + shift) * inv_width.x()));
    for (int iz = z0; iz <= z1; ++iz) {
      int kz = 0, kx = 0;
      const int rz = split(iz, n[2], kz);
      const int row = (rz * n[1] + ry) * n[0];
      const double oy = ky * g.L.y(), oz = kz * g.L.z(), ox = ky * step;
      for (int left = x1 - x0 + 1, rx = split(x0, n[0], kx); left > 0; rx = 0, ++kx) {
        const int len = std::min(left, n[0] - rx);  // up to the x face
        f(row + rx, row + rx + len, Vec3(kx * g.L.x() + ox, oy, oz));
        left -= len;
      }
    }
  }
}

template <class F>
void BinGrid::for_each_bin_near(const CellGeom& g, const Vec3& x, double range, F&& f) const {
  std::array<int, 64> bins{};
  int nb = 0;
  for_each_run_near(g, x, range, [&](int first, int last, const Vec3&) {
    for (int bin = first; bin < last && nb < 64; ++bin) bins[nb++] = bin;
  });
  if (n[0] < 3 || n[1] < 3 || n[2] < 3) {  // few boxes: the same box can come up twice
    std::sort(bins.begin(), bins.begin() + nb);
    nb = static_cast<int>(std::unique(bins.begin(), bins.begin() + nb) - bins.begin());
  }
  for (int k = 0; k < nb; ++k) f(bins[k]);
}

}  // namespace asbal::dem
