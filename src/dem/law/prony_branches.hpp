// The Prony branches of one contact over a step, for the scalar law (asbal_law.hpp) and the vector
// lanes (elastic_lanes.cpp) alike: the history columns h (the normal element's m_n branches, then
// the shear element's x, y and z components, m_s each) turned with the normal, advanced, and the
// sums that are the contact's binder forces. Column j of a contact at h[j·stride] (prony_sum()).
#pragma once

#include "dem/law/prony_element.hpp"
#include "dem/law/turn.hpp"

namespace asbal::dem::law {

// The shear branches (m per component, from x) turned with the normal (projected where it reversed).
inline void turn_branches(const Turn& turn, bool flipped, double* x, int m, long stride = 1) {
  double* y = x + m * stride;
  double* z = y + m * stride;
  for (long j = 0; j < m * stride; j += stride)
    if (flipped)
      turn.project(x[j], y[j], z[j]);
    else
      turn.apply(x[j], y[j], z[j]);
}

// Both directions' branches driven by vn and (tx, ty, tz); their sums into fn, fx, fy, fz where a
// direction has branches (left as they are where it has none).
inline void prony_elements(const PronyStep& en, const PronyStep& es, double vn, double tx, double ty, double tz,
                           double* h, long stride, double& fn, double& fx, double& fy, double& fz) {
  if (en.m > 0) fn = prony_advance(en, vn, h, stride);
  if (es.m > 0) {
    fx = prony_advance(es, tx, h + en.m * stride, stride);
    fy = prony_advance(es, ty, h + (en.m + es.m) * stride, stride);
    fz = prony_advance(es, tz, h + (en.m + 2 * es.m) * stride, stride);
  }
}

// One shear branch after a Mohr–Coulomb slip: dropped (drop), or scaled as slid() scales.
inline double slipped_branch(double f, bool drop, double ratio) { return drop ? 0.0 : f * ratio; }

// The shear branches (m3 columns from x) after a Mohr–Coulomb slip.
inline void slip_branches(double* x, int m3, bool drop, double ratio, long stride = 1) {
  for (long j = 0; j < m3 * stride; j += stride) x[j] = slipped_branch(x[j], drop, ratio);
}

// p and q have the same terms in use (the first n).
inline bool same_terms(const PronyBinder& p, const PronyBinder& q) {
  if (p.n != q.n || p.k_inf != q.k_inf) return false;
  for (int j = 0; j < p.n; ++j)
    if (p.k[j] != q.k[j] || p.tau[j] != q.tau[j]) return false;
  return true;
}

}  // namespace asbal::dem::law
