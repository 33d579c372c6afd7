#include "dem/thread_balance.hpp"

#include <algorithm>
#include <numeric>

namespace asbal::dem {

void ThreadBalance::revise() {
  const int nt = static_cast<int>(share_.size());
  std::vector<double> rate(nt);
  for (int t = 0; t < nt; ++t) {
    if (!(busy_[t] > 0) || pairs_[t] == 0) return;  // nothing measured: keep the split
    rate[t] = static_cast<double>(pairs_[t]) / busy_[t];
  }
  const double total = std::accumulate(rate.begin(), rate.end(), 0.0);
  // halfway to the measured rates (Σ stays 1), no thread below half an even share
  for (int t = 0; t < nt; ++t) share_[t] = 0.5 * share_[t] + 0.5 * rate[t] / total;
  const double floor = 0.5 / nt;
  for (int t = 0; t < nt; ++t)
    if (share_[t] < floor) {
      *std::max_element(share_.begin(), share_.end()) -= floor - share_[t];
      share_[t] = floor;
    }
}

const std::vector<int>& ThreadBalance::bounds(int nt, const int* first, int np, int block, long list) {
  if (static_cast<int>(share_.size()) != nt) {  // (the split last used with nt threads, if any)
    if (!share_.empty()) kept_[static_cast<int>(share_.size())] = share_;
    const auto it = kept_.find(nt);
    if (it != kept_.end()) share_ = it->second;
    else share_.assign(nt, 1.0 / nt);
    busy_.assign(nt, 0.0);
    pairs_.assign(nt, 0);
    list_ = -1;
  }
  if (list != list_ || static_cast<int>(bound_.size()) != nt + 1 || bound_.back() != np) {
    if (list_ >= 0) revise();
    std::fill(busy_.begin(), busy_.end(), 0.0);
    std::fill(pairs_.begin(), pairs_.end(), 0L);
    const int nblocks = (np + block - 1) / block;
    bound_.assign(nt + 1, np);
    bound_[0] = 0;
    double cum = 0;
    for (int t = 1, blk = 0; t < nt; ++t) {
      cum += share_[t - 1];
      const double want = cum * first[np];
      while (blk < nblocks && first[std::min(np, blk * block)] < want) ++blk;
      bound_[t] = std::max(bound_[t - 1], std::min(np, blk * block));
    }
    list_ = list;
  }
  for (int t = 0; t < nt; ++t) pairs_[t] += first[bound_[t + 1]] - first[bound_[t]];
  return bound_;
}

}  // namespace asbal::dem
