#include "dem/thread_pairs.hpp"

#include <algorithm>

namespace asbal::dem {

namespace {

// The first row of [lo, hi) that touches a particle begun below lo and paired with no row in
// [early, lo) (if all those lie above every particle paired with such a row); hi if there is
// none, or if it lies in the first half of [lo, hi): thread 0 may not be past `early` by then.
int tail_from(const PairStore& st, int lo, int hi, int early) {
  const int* bfirst = st.bfirst.data();
  int late = lo;  // above every particle paired with a row in [early, lo)
  for (int k = st.first[std::min(early, lo)]; k < st.first[lo]; ++k)
    if (st.b[k] >= lo && st.b[k] < hi) late = std::max(late, st.b[k] + 1);
  int s = hi;
  for (int x = late; x < hi && s == hi; ++x)
    if (bfirst[x] < lo) s = x;
  for (int k = st.first[lo]; k < st.first[hi] && st.a[k] < s; ++k) {
    const int b = st.b[k];
    if (b >= s && b < hi && bfirst[b] < lo) s = st.a[k];
  }
  return s >= late && s >= lo + (hi - lo) / 2 ? s : hi;
}

}  // namespace

ThreadPairs thread_pairs(const PairStore& st, long list, int lo, int hi, int early) {
  const int k_lo = st.first[lo], k_hi = st.first[hi];
  ThreadPairs tp;
  tp.list = list, tp.lo = lo, tp.hi = hi, tp.early = early;
  tp.tail_from = hi;
  tp.own_from = k_lo, tp.own_to = k_hi;
  tp.done_from = lo, tp.done_to = hi;
  if (lo == 0) return tp;
  tp.tail_from = tail_from(st, lo, hi, early);
  const int* bfirst = st.bfirst.data();
  tp.done_to = lo;
  for (int i = lo, from = lo; i <= hi; ++i) {
    if (i < hi && tp.begun_here(i, bfirst)) continue;
    if (i - from > tp.done_to - tp.done_from) tp.done_from = from, tp.done_to = i;
    from = i + 1;
  }
  tp.own_to = k_lo;
  int from = k_lo;
  for (int k = k_lo; k <= k_hi; ++k) {
    const int defers = k == k_hi ? 1 : !tp.begun_here(st.a[k], bfirst) + !tp.begun_here(st.b[k], bfirst);
    if (defers == 0) continue;
    if (k - from > tp.own_to - tp.own_from) tp.own_from = from, tp.own_to = k;
    from = k + 1;
    if (k < k_hi) tp.defers += defers;
  }
  return tp;
}

}  // namespace asbal::dem
