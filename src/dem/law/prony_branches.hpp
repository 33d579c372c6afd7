// The Prony branches of one contact over a step, for the scalar law (asbal_law.hpp) and the vector
// lanes (elastic_lanes.cpp) alike: the history columns h (the normal element's m_n branches, then
// the shear element's x, y and z components, m_s each) turned with the normal, advanced, and the
// sums that are the contact's binder forces.
#pragma once

#include "dem/law/prony_element.hpp"
#include "dem/law/turn.hpp"

namespace asbal::dem::law {

// The shear branches (m per component, from x) turned with the normal (projected where it reversed).
inline void turn_branches(const Turn& turn, bool flipped, double* x, int m) {
  double* y = x + m;
  double* z = y + m;
  if (flipped)
    for (int j = 0; j < m; ++j) turn.project(x[j], y[j], z[j]);
  else
    for (int j = 0; j < m; ++j) turn.apply(x[j], y[j], z[j]);
}

// Both directions' branches driven by vn and (tx, ty, tz); their sums into fn, fx, fy, fz where a
// direction has branches (left as they are where it has none).
inline void prony_elements(const PronyStep& en, const PronyStep& es, double vn, double tx, double ty, double tz,
                           double* h, double& fn, double& fx, double& fy, double& fz) {
  if (en.m > 0) fn = prony_advance(en, vn, h);
  if (es.m > 0) {
    fx = prony_advance(es, tx, h + en.m);
    fy = prony_advance(es, ty, h + en.m + es.m);
    fz = prony_advance(es, tz, h + en.m + 2 * es.m);
  }
}

// The shear branches after a Mohr–Coulomb slip: dropped (drop), or each scaled as slid() scales.
inline void slip_branches(double* x, int m3, bool drop, double ratio) {
  if (drop)
    for (int j = 0; j < m3; ++j) x[j] = 0.0;
  else
    for (int j = 0; j < m3; ++j) x[j] = x[j] * ratio;
}

// p and q have the same terms in use (the first n).
inline bool same_terms(const PronyBinder& p, const PronyBinder& q) {
  if (p.n != q.n || p.k_inf != q.k_inf) return false;
  for (int j = 0; j < p.n; ++j)
    if (p.k[j] != q.k[j] || p.tau[j] != q.tau[j]) return false;
  return true;
}

}  // namespace asbal::dem::law
