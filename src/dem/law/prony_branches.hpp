// The Prony branches of one contact over a step, for the scalar law (asbal_law.hpp) and the vector
// lanes (elastic_lanes.cpp) alike: the history columns h (the normal element's m_n branches, then
// the shear element's tangent frame and branches, shear_columns()) turned with the normal,
// advanced, and the sums that are the contact's binder forces. Column j of a contact at
// h[j·stride] (prony_sum()).
//
// The shear branches are kept as two components each in a tangent frame carried with the contact,
// with a factor common to all of them: e1 (three columns, a unit vector in the tangent plane), the
// factor s, then the m components p_j along e1, then the m q_j along e2 = n × e1; branch j is
// s (p_j e1 + q_j e2). The turn with the normal is a rotation, the same for every branch, so it
// turns the frame once and leaves the components as they are (Q(p e1 + q e2) = p Q e1 + q Q e2,
// and Q e2 = n × Q e1); a relative velocity tangent to n is (v·e1, v·e2) in it. A Mohr–Coulomb slip
// scales the factor, which the next step takes into the components (p ← a (s p) − b v, then s = 1):
// the branches are read and written once a step.
#pragma once

#include <cmath>

#include "dem/law/prony_element.hpp"
#include "dem/law/turn.hpp"

namespace asbal::dem::law {

// The history columns of the shear element of m branches a component (frame and factor included),
// and a contact's whole Prony width.
inline constexpr int kFactor = 3;  // the factor's column in the shear element's
inline int shear_columns(int m) { return m > 0 ? kFactor + 1 + 2 * m : 0; }
inline int prony_width(int mn, int ms) { return mn + shear_columns(ms); }

// The frame on n from a stored e1 (turned with the normal): e1 in n's tangent plane, of unit length,
// and e2 = n × e1. A contact without one (e1 zero: new, or cleared) gets x̂ × n, or ŷ × n where n is
// near x̂ (its branches are then zero: any frame will do).
struct ShearFrame {
  double ax, ay, az, bx, by, bz;  // e1, e2

  static ShearFrame on(double ex, double ey, double ez, double nx, double ny, double nz) {
    const double none = ex * ex + ey * ey + ez * ez < 0.25 ? 1.0 : 0.0;  // (0/1 doubles: vector lanes)
    const double near_x = std::abs(nx) > 0.5 ? 1.0 : 0.0;
    const double sx = near_x != 0 ? nz : 0.0, sy = near_x != 0 ? 0.0 : -nz, sz = near_x != 0 ? -nx : ny;
    ex = none != 0 ? sx : ex;
    ey = none != 0 ? sy : ey;
    ez = none != 0 ? sz : ez;
    const double d = ex * nx + ey * ny + ez * nz;
    ex -= d * nx;
    ey -= d * ny;
    ez -= d * nz;
    const double inv = 1 / std::sqrt(ex * ex + ey * ey + ez * ez);
    ShearFrame f;
    f.ax = ex * inv;
    f.ay = ey * inv;
    f.az = ez * inv;
    f.bx = ny * f.az - nz * f.ay;
    f.by = nz * f.ax - nx * f.az;
    f.bz = nx * f.ay - ny * f.ax;
    return f;
  }
  // A stored e1 of unit length within kSettled (in |e1|²), turned with the normal: tangent to n
  // already (Turn::apply projects), so e1 as it is and e2 = n × e1; the square root and division of
  // on() only where round-off has built up that far, or where there is no e1. The frame's length is
  // then 1 within 5e-11, which scales the shear branches' forces by as much.
  static constexpr double kSettled = 1e-10;
  static bool settled(double ex, double ey, double ez, double tolerance = kSettled) {
    return std::abs(1 - (ex * ex + ey * ey + ez * ez)) <= tolerance;
  }
  static ShearFrame along(double ex, double ey, double ez, double nx, double ny, double nz) {
    return {ex, ey, ez, ny * ez - nz * ey, nz * ex - nx * ez, nx * ey - ny * ex};
  }
  static ShearFrame of(double ex, double ey, double ez, double nx, double ny, double nz) {
    const ShearFrame a = along(ex, ey, ez, nx, ny, nz), b = on(ex, ey, ez, nx, ny, nz);
    const bool k = settled(ex, ey, ez);  // (both made, one chosen: vector lanes)
    return {k ? a.ax : b.ax, k ? a.ay : b.ay, k ? a.az : b.az, k ? a.bx : b.bx, k ? a.by : b.by, k ? a.bz : b.bz};
  }
  double along1(double x, double y, double z) const { return x * ax + y * ay + z * az; }
  double along2(double x, double y, double z) const { return x * bx + y * by + z * bz; }
  // the vector of components (p, q), component by component
  double x(double p, double q) const { return p * ax + q * bx; }
  double y(double p, double q) const { return p * ay + q * by; }
  double z(double p, double q) const { return p * az + q * bz; }
};

// The shear element's columns h (frame, factor, components; m a component) turned from the last
// normal o with the normal: the frame turned; where the normal reversed (Turn::flipped), each branch
// vector projected on n's tangent plane as Turn::project does, and taken into the projected frame.
inline void turn_branches(const Turn& turn, bool flipped, double ox, double oy, double oz, double* h, int m,
                          long stride = 1) {
  if (m == 0) return;
  double &ex = h[0], &ey = h[stride], &ez = h[2 * stride], &s = h[kFactor * stride];
  if (!flipped) {
    turn.apply(ex, ey, ez);
    return;
  }
  const double e1x = ex, e1y = ey, e1z = ez;
  const double e2x = oy * e1z - oz * e1y, e2y = oz * e1x - ox * e1z, e2z = ox * e1y - oy * e1x;  // o × e1
  turn.project(ex, ey, ez);
  const ShearFrame f = ShearFrame::on(ex, ey, ez, turn.nx, turn.ny, turn.nz);
  double* p = h + (kFactor + 1) * stride;
  double* q = p + m * stride;
  for (long j = 0; j < m * stride; j += stride) {
    const double sp = s * p[j], sq = s * q[j];
    double x = sp * e1x + sq * e2x, y = sp * e1y + sq * e2y, z = sp * e1z + sq * e2z;
    turn.project(x, y, z);
    p[j] = f.along1(x, y, z);
    q[j] = f.along2(x, y, z);
  }
  ex = f.ax, ey = f.ay, ez = f.az;
  s = 1;
}

// One shear branch component over the step: its factor s taken in, driven by v.
template <class T>
inline T prony_component(const PronyStep& e, int j, const T& s, const T& f, const T& v) {
  return prony_branch(e, j, T(s * f), v);
}

// The drives of a direction's branches: its factor (LawConstants::prony_factor_n, _s) times the
// relative velocity, the normal one and the tangential's along e1 and e2.
inline double prony_drive(double factor, double v) { return factor * v; }

// Both directions' branches (factors cn, cs) driven by vn and the tangential (tx, ty, tz) on the
// normal n; their sums into fn, fx, fy, fz where a direction has branches (left as they are where it
// has none).
inline void prony_elements(const PronyStep& en, const PronyStep& es, double cn, double cs, double vn, double tx,
                           double ty, double tz, double nx, double ny, double nz, double* h, long stride, double& fn,
                           double& fx, double& fy, double& fz) {
  if (en.m > 0) fn = prony_advance(en, prony_drive(cn, vn), h, stride);
  if (es.m > 0) {
    double* const e = h + en.m * stride;
    const ShearFrame f = ShearFrame::of(e[0], e[stride], e[2 * stride], nx, ny, nz);
    e[0] = f.ax, e[stride] = f.ay, e[2 * stride] = f.az;
    const double s = e[kFactor * stride];
    const double va = prony_drive(cs, f.along1(tx, ty, tz)), vb = prony_drive(cs, f.along2(tx, ty, tz));
    e[kFactor * stride] = 1;
    double* const p = e + (kFactor + 1) * stride;
    double* const q = p + es.m * stride;
    PronySum sp, sq;
    for (int j = 0; j < es.m; ++j) {
      p[j * stride] = prony_component(es, j, s, p[j * stride], va);
      q[j * stride] = prony_component(es, j, s, q[j * stride], vb);
      sp.add(j, p[j * stride]);
      sq.add(j, q[j * stride]);
    }
    const double a = sp.total(), b = sq.total();
    fx = f.x(a, b);
    fy = f.y(a, b);
    fz = f.z(a, b);
  }
}

// One shear branch (or their factor) after a Mohr–Coulomb slip: dropped (drop), or scaled as slid()
// scales.
inline double slipped_branch(double f, bool drop, double ratio) { return drop ? 0.0 : f * ratio; }

// The shear element's columns h (m a component) after a Mohr–Coulomb slip: its factor.
inline void slip_branches(double* h, int m, bool drop, double ratio, long stride = 1) {
  if (m > 0) h[kFactor * stride] = slipped_branch(h[kFactor * stride], drop, ratio);
}

// The branches after ASBAL's no-tension cut (mn normal, ms a shear component, h the contact's
// columns): the normal ones zero, the shear ones by their factor.
inline void cut_branches(double* h, int mn, int ms, long stride = 1) {
  clear_branches(h, mn, stride);
  slip_branches(h + mn * stride, ms, true, 0.0, stride);
}

// p and q have the same terms in use (the first n).
inline bool same_terms(const PronyBinder& p, const PronyBinder& q) {
  if (p.n != q.n || p.k_inf != q.k_inf) return false;
  for (int j = 0; j < p.n; ++j)
    if (p.k[j] != q.k[j] || p.tau[j] != q.tau[j]) return false;
  return true;
}

}  // namespace asbal::dem::law
