// The time step (docs/model.md §6).
#include <cmath>

#include "dem/engine_impl.hpp"

namespace asbal::dem {

double Engine::Impl::dt() const {
  const Settings& st = s.set;
  std::array<bool, kTypes> present{};
  for (auto z : s.p.size_type) present[z - 1] = true;
  const bool any = s.p.size() > 0;
  double mmin = 0;
  for (int z = 0; z < kTypes; ++z) {
    const SizeType& t = st.sizes[z];
    if ((any && !present[z]) || t.radius <= 0 || t.density <= 0) continue;
    const double m = t.density * (4.0 / 3.0) * M_PI * t.radius * t.radius * t.radius;
    if (mmin == 0 || m < mmin) mmin = m;
  }
  double kmax = 0;
  for (const auto& row : st.pairs)
    for (const auto& sp : row) kmax = std::max(kmax, sp.kn);
  if (mmin <= 0 || kmax <= 0) return 0;
  return st.fraction * 2.0 * std::sqrt(mmin / kmax);
}

}  // namespace asbal::dem
