#include "dem/contact_detection.hpp"

#include <omp.h>

#include <stdexcept>

#include <fmt/format.h>

namespace asbal::dem {

int BinGrid::bin_of(const Vec3& x) const {
  std::array<int, 3> i{};
  for (int k = 0; k < 3; ++k) i[k] = std::clamp(static_cast<int>(x[k] / width[k]), 0, n[k] - 1);
  return (i[2] * n[1] + i[1]) * n[0] + i[0];
}

void BinGrid::shape(const CellGeom& g, double range, long max_bins) {
  for (int k = 0; k < 3; ++k) {
    const double m = std::floor(g.L[k] / range);
    n[k] = static_cast<int>(std::clamp(m, 1.0, 1024.0));
  }
  while (static_cast<long>(n[0]) * n[1] * n[2] > std::max(27L, max_bins)) {
    const int k = static_cast<int>(std::max_element(n.begin(), n.end()) - n.begin());
    n[k] = std::max(1, n[k] / 2);
  }
  for (int k = 0; k < 3; ++k) width[k] = g.L[k] / n[k], inv_width[k] = 1 / width[k];
  step = g.step - std::floor(g.step / g.L.x()) * g.L.x();
}

void BinGrid::fill(const LargeVector<Vec3>& pos) {
  const int nbins = n[0] * n[1] * n[2];
  start.assign(nbins + 1, 0);
  items.resize(pos.size());
  bin_of_item.resize(pos.size());
  for (std::size_t i = 0; i < pos.size(); ++i) {
    bin_of_item[i] = bin_of(pos[i]);
    ++start[bin_of_item[i] + 1];
  }
  for (int k = 0; k < nbins; ++k) start[k + 1] += start[k];
  for (std::size_t i = 0; i < pos.size(); ++i) items[start[bin_of_item[i]]++] = static_cast<int>(i);
  for (int k = nbins; k > 0; --k) start[k] = start[k - 1];  // each start[k] had become start[k + 1]
  start[0] = 0;
}

double contact_range(const Particles& p, const LminTable& lmin) {
  double rmax = 0, lmax = 0;
  for (double r : p.radius) rmax = std::max(rmax, r);
  for (const auto& row : lmin)
    for (double l : row) lmax = std::max(lmax, l);
  return (2 * rmax + lmax) * (1 + 4 * kGapTolerance);
}

void find_contact_pairs(const Particles& p, const LminTable& lmin, const CellGeom& g, int threads,
                        BinGrid& grid, PairList& out, double skin, std::size_t expected,
                        const std::vector<int>* split) {
  const int np = p.size();
  out.a.clear();
  out.b.clear();
  if (np < 2) return;
  const double range = contact_range(p, lmin) + skin;
  for (int k = 0; k < 3; ++k)
    if (!(g.L[k] > 2 * range))
      throw std::runtime_error(fmt::format(
          "periodic cell edge {} = {:g} is not more than twice the contact range {:g} "
          "(2·largest radius + Lmin): the cell is too small for its particles",
          "xyz"[k], g.L[k], range));
  grid.shape(g, range, 2L * np);
  grid.fill(p.pos);

  std::vector<int> even;
  if (!split || split->size() < 2 || split->back() != np) {
    const int nt = std::max(1, threads);
    for (int t = 0; t <= nt; ++t) even.push_back(static_cast<int>(static_cast<long>(np) * t / nt));
    split = &even;
  }
  const int nt = static_cast<int>(split->size()) - 1;
  grid.thread_pairs.resize(nt);
#pragma omp parallel num_threads(nt)
  for (int t = omp_get_thread_num(); t < nt; t += omp_get_num_threads()) {
    const int lo = (*split)[t], hi = (*split)[t + 1];
    PairList& mine = t == 0 ? out : grid.thread_pairs[t];  // (thread 0's pairs are the list's start)
    mine.a.clear();
    mine.b.clear();
    mine.a.reserve(expected / nt + expected / (32 * nt));
    mine.b.reserve(expected / nt + expected / (32 * nt));
    std::vector<int> found;
    const bool images = skin > 0 && grid.n[0] >= 3 && grid.n[1] >= 3 && grid.n[2] >= 3;
    for (int a = lo; a < hi; ++a) {
      const Vec3& xa = p.pos[a];
      const double ra = p.radius[a];
      const int sa = p.surf_type[a] - 1;
      if (images) {  // the list is the conservative one (skin): each bin's image (once: ≥ 3 bins per
                     // axis), no nearest-image search
        std::size_t nfound = 0;
        grid.for_each_run_near(g, xa, range, [&](int first, int last, const Vec3& offset) {
          // a run whose every particle precedes a has none to list (boxes list theirs in ascending
          // order: their last is their largest). In a spatially sorted packing that is most of the
          // runs on one side of a, always the same ones: the test is one the processor guesses.
          int top = -1;
          for (int bin = first; bin < last; ++bin) {
            const int end = grid.start[bin + 1];
            top = std::max(top, end > 0 ? grid.items[end - 1] : -1);  // (an empty box: a bound still)
          }
          if (top <= a) return;
          const Vec3 base = offset - xa;
          const int k0 = grid.start[first], k1 = grid.start[last];
          if (found.size() < nfound + static_cast<std::size_t>(k1 - k0))
            found.resize(2 * (nfound + static_cast<std::size_t>(k1 - k0)));
          for (int k = k0; k < k1; ++k) {
            const int b = grid.items[k];
            const Vec3 d = p.pos[b] + base;
            const double rsum = ra + p.radius[b];
            const double reach = rsum + lmin[sa][p.surf_type[b] - 1] + kGapTolerance * rsum + skin;
            found[nfound] = b;  // kept if above a and within reach (no branch on it)
            nfound += ((b > a) & (d.squaredNorm() <= reach * reach)) ? 1 : 0;
          }
        });
        std::sort(found.begin(), found.begin() + static_cast<long>(nfound));
        for (std::size_t j = 0; j < nfound; ++j) {
          mine.a.push_back(a);
          mine.b.push_back(found[j]);
        }
        continue;
      }
      found.clear();
      grid.for_each_bin_near(g, xa, range, [&](int bin) {
        // a bin lists its particles in ascending order: those above a are at its end
        for (int k = grid.start[bin + 1] - 1; k >= grid.start[bin] && grid.items[k] > a; --k) {
          const int b = grid.items[k];
          const Vec3 d = g.min_image(p.pos[b] - xa);
          const double l = lmin[sa][p.surf_type[b] - 1];
          const double reach = ra + p.radius[b] + l + kGapTolerance * (ra + p.radius[b]);
          if (skin > 0) {
            if (d.squaredNorm() <= (reach + skin) * (reach + skin)) found.push_back(b);
            continue;
          }
          if (d.squaredNorm() > reach * reach * (1 + 1e-12)) continue;
          if (within_contact_range(d.norm(), ra, p.radius[b], l)) found.push_back(b);
        }
      });
      std::sort(found.begin(), found.end());
      for (int b : found) {
        mine.a.push_back(a);
        mine.b.push_back(b);
      }
    }
  }
  for (int t = 1; t < nt; ++t) {
    PairList& q = grid.thread_pairs[t];
    out.a.insert(out.a.end(), q.a.begin(), q.a.end());
    out.b.insert(out.b.end(), q.b.begin(), q.b.end());
    q = PairList{};  // (kept, it would hold the peak memory of 10⁶ spheres on two threads above 1 GiB)
  }
}

}  // namespace asbal::dem
