// CONTACT of the flowchart, the search half: the Verlet list is rebuilt when a particle may have
// come within contact range of one not listed with it, and the contacts' history moves over.
#include <algorithm>
#include <utility>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

void Engine::Impl::update_neighbours() {
  const bool due = !store_current || !neighbours_valid || 2 * moved_bound + strain_bound * list_range >= skin;
  if (!due) return;
  const CellGeom g = geom();
  const double range = contact_range(s.p, lmin);
  double rmax = 0;
  for (double r : s.p.radius) rmax = std::max(rmax, r);
  // skin: a tenth of the largest radius (the fastest in the dense benchmark packings), less if the
  // cell is small (the range + skin must stay below L/2)
  skin = std::min(0.1 * rmax, 0.999 * (0.5 * g.L.minCoeff() - range));
  if (!(skin > 0)) skin = 0;
  // the search split as the last pair loop (it follows the threads' speeds), if that had these threads
  const std::vector<int>& split = balance.last();
  const bool same_threads = static_cast<int>(split.size()) - 1 == pair_threads();
  find_contact_pairs(s.p, lmin, g, threads, grid, listed, skin, store_current ? store.b.size() : 0,
                     same_threads ? &split : nullptr);
  if (store_current) {
    rebuild(store, listed, s.p.size(), threads);
  } else {
    rebuild(store, listed, s.p.size(), !direct_law(), s.c);
    s.c = Contacts{};
    listed = PairList{};  // grown by doubling (its size unknown beforehand): too large to keep
    store_current = true;
  }
  list_range = range + skin;
  neighbours_valid = true;
  moved_bound = 0;
  moved_since_build.assign(s.p.size(), Vec3::Zero());
  strain_bound = 0;
  ++rebuilds;
}

}  // namespace asbal::dem
