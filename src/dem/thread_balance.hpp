// The pair loop's split of the particles among its threads: whole blocks of kBlock particles, each
// thread's share of the listed pairs in proportion to the rate it has shown (the cores of a machine,
// virtual ones above all, need not run alike). The split changes only when the Verlet list is
// rebuilt, and the results do not depend on it (deferred_sums.hpp).
#pragma once

#include <map>
#include <vector>

namespace asbal::dem {

class ThreadBalance {
 public:
  // The bounds b[0] = 0 ≤ … ≤ b[nt] = np for the list of build `list`, whose pairs of particle a
  // are [first[a], first[a + 1]); each bound a multiple of `block` (or np).
  const std::vector<int>& bounds(int nt, const int* first, int np, int block, long list);
  const std::vector<int>& last() const { return bound_; }  // the bounds bounds() gave last
  // Thread t's range took `seconds` this cycle.
  void took(int t, double seconds) { busy_[t] += seconds; }

 private:
  void revise();
  std::vector<double> share_;  // of the pairs, Σ = 1
  std::map<int, std::vector<double>> kept_;  // the last shares of other thread counts
  std::vector<double> busy_;   // seconds since the split was set
  std::vector<long> pairs_;    // pairs per cycle of each range, times its cycles since
  std::vector<int> bound_;
  long list_ = -1;
};

}  // namespace asbal::dem
