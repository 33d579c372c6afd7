// Built with -ffp-contract=off (src/CMakeLists.txt): no fused multiply-adds, so every clone
// below rounds as the scalar law does, on any processor. Conditions are combined as 0/1 doubles and
// every lane quantity is a double: so the vectoriser takes the whole body as selections of one width.
// (Each clone inlines every function that takes or returns a group of lanes, below, law/'s
// templates included: no call passes one.)
#pragma GCC diagnostic ignored "-Wpsabi"
#include "dem/elastic_lanes.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "dem/cell.hpp"
#include "dem/contact_detection.hpp"
#include "dem/law/aggregate_spring.hpp"
#include "dem/law/binder_element.hpp"
#include "dem/law/mohr_coulomb.hpp"
#include "dem/law/no_tension.hpp"
#include "dem/law/pair_forces.hpp"
#include "dem/law/prony_branches.hpp"
#include "dem/law/stiffness_damping.hpp"
#include "dem/law/turn.hpp"
#include "dem/pair_store.hpp"

namespace asbal::dem {

static_assert(kLanes % kHistoryBlock == 0 && kHistoryBlock % 8 == 0,
              "a run of lanes is whole blocks of the history columns, or part of one; a block is groups of lanes");

namespace {

// The law's second pass over a run; Kept: some lane of it is to be redone (its history is then
// left as it was, for the redo), known from the first pass. Stored: the binder forces go to the
// store (always for a Burgers element, whose history they are; on recording cycles for a Prony one,
// whose forces its branches give anew each step and only the outputs read).
template <LaneBinder B, bool Cohesive, bool Kept, bool Stored = true>
__attribute__((always_inline)) inline void law_pass(const ElasticLaneInput& in, double limit, int k0, int n,
                                                    ElasticLaneOutput& out) {
  constexpr bool binder = B != LaneBinder::None;
  constexpr bool exact = B == LaneBinder::Exact;
  constexpr bool prony = B == LaneBinder::Prony;  // (its branches advanced before: out.pg)
  double* FN = in.fn + k0;
  double* FX = in.fsx + k0;
  double* FY = in.fsy + k0;
  double* FZ = in.fsz + k0;
  double* NX = in.nx + k0;
  double* NY = in.ny + k0;
  double* NZ = in.nz + k0;
  double* BF = binder ? in.bfn + k0 : nullptr;
  double* BU = binder ? in.buk + k0 : nullptr;
  double* BX = binder ? in.bsx + k0 : nullptr;
  double* BY = binder ? in.bsy + k0 : nullptr;
  double* BZ = binder ? in.bsz + k0 : nullptr;
  double* KX = binder ? in.bkx + k0 : nullptr;
  double* KY = binder ? in.bky + k0 : nullptr;
  double* KZ = binder ? in.bkz + k0 : nullptr;
  const law::BinderStep bn = in.normal, bs = in.shear;
  const double kn = in.kn, ks_dt = in.ks_dt, lmin = in.lmin, dt = in.dt;
  const law::Friction friction{in.mu_typeI, in.mu_typeII, in.coh_p, in.coh_a};
  const law::DampingGains gains{in.beta_kn, in.beta_ks};
  const double damp = in.damp ? 1.0 : 0.0;
  const double no_tension = in.tension ? 0.0 : 1.0;
  double trouble = 0;

#pragma omp simd reduction(max : trouble)
  for (int i = 0; i < n; ++i) {
    const double nx = out.n[0][i], ny = out.n[1][i], nz = out.n[2][i];
    const double dist = out.dist[i], vn = out.vn[i];
    const double tx = out.vt[0][i], ty = out.vt[1][i], tz = out.vt[2][i];
    const double ra = out.ra[i], rb = out.rb[i];
    const double inr = within_contact_range(dist, ra, rb, lmin) ? 1.0 : 0.0;
    const double gap = dist - (ra + rb);
    const double none = gap > lmin ? 1.0 : 0.0, typeI = gap <= 0 ? 1.0 : 0.0;

    // the stored shear force turned with the normal
    const double last = out.last[i];
    const double ox = NX[i], oy = NY[i], oz = NZ[i];
    const double sx = FX[i], sy = FY[i], sz = FZ[i];
    // (the Prony branches' pass made the same turn: its 1/(1 + o·n) kept)
    const law::Turn turning = prony ? law::Turn::of(out.prony.inv1[i], ox + nx, oy + ny, oz + nz, nx, ny, nz)
                                    : law::Turn(ox, oy, oz, nx, ny, nz);
    double rx = sx, ry = sy, rz = sz;
    turning.apply(rx, ry, rz);
    const bool turn = (last != 0) & law::normal_moved(ox, oy, oz, nx, ny, nz);
    const bool kept = Kept && out.redo[i] != 0;  // a redone pair's history stays as it was, for the redo
    const double fn0 = FN[i];
    double fx = turn ? rx : sx;
    double fy = turn ? ry : sy;
    double fz = turn ? rz : sz;
    fx = last != 0 ? fx : 0.0;
    fy = last != 0 ? fy : 0.0;
    fz = last != 0 ? fz : 0.0;
    double gn = 0, gu = 0, gx = 0, gy = 0, gz = 0, hx = 0, hy = 0, hz = 0;  // binder fn, uk_n, fs, uk_s
    double bf0 = 0, bu0 = 0, gx0 = 0, gy0 = 0, gz0 = 0, hx0 = 0, hy0 = 0, hz0 = 0;  // (as stored)
    if constexpr (binder) {
      const double was = last != 0 ? 1.0 : 0.0;
      gx0 = BX[i], gy0 = BY[i], gz0 = BZ[i];  // (a Prony element has no Kelvin displacements)
      if constexpr (!prony) hx0 = KX[i], hy0 = KY[i], hz0 = KZ[i];
      bf0 = BF[i];
      if constexpr (!prony) bu0 = BU[i];
      if constexpr (prony) {
        gn = out.pg[0][i], gx = out.pg[1][i], gy = out.pg[2][i], gz = out.pg[3][i];
      } else {
        gn = was != 0 ? bf0 : 0.0;
        gu = was != 0 ? bu0 : 0.0;
        double x1 = gx0, y1 = gy0, z1 = gz0, u1 = hx0, v1 = hy0, w1 = hz0;
        turning.apply(x1, y1, z1);
        turning.apply(u1, v1, w1);
        gx = was != 0 ? (turn ? x1 : gx0) : 0.0;
        gy = was != 0 ? (turn ? y1 : gy0) : 0.0;
        gz = was != 0 ? (turn ? z1 : gz0) : 0.0;
        hx = was != 0 ? (turn ? u1 : hx0) : 0.0;
        hy = was != 0 ? (turn ? v1 : hy0) : 0.0;
        hz = was != 0 ? (turn ? w1 : hz0) : 0.0;
      }
    }

    // Type I: the linear springs (Type II and None: no aggregate force)
    double fn = law::linear_normal(fn0, last == 2, kn, vn, dt, gap);
    fx = law::shear_increment(fx, ks_dt, tx);
    fy = law::shear_increment(fy, ks_dt, ty);
    fz = law::shear_increment(fz, ks_dt, tz);
    const bool keep = (law::aggregate_cut(fn) ? 0.0 : typeI) != 0;
    fn = keep ? fn : 0.0;
    fx = keep ? fx : 0.0;
    fy = keep ? fy : 0.0;
    fz = keep ? fz : 0.0;

    // the binder in Type I and II (none: a fresh history, zero), then no tension
    double ft = fn, sx1 = fx, sy1 = fy, sz1 = fz;  // total normal and shear force
    double cleared = 0;                             // (Prony: the binder cleared)
    if constexpr (binder) {
      if constexpr (!prony) {
        law::binder_advance<exact>(bn, vn, gn, gu);
        law::binder_advance<exact>(bs, tx, gx, hx);
        law::binder_advance<exact>(bs, ty, gy, hy);
        law::binder_advance<exact>(bs, tz, gz, hz);
      }
      ft = fn + gn;
      const bool clear = (none != 0 ? 1.0 : (law::tension_cut(ft, no_tension) ? 1.0 : 0.0)) != 0;
      if constexpr (prony) cleared = clear ? 1.0 : 0.0;
      fn = clear ? 0.0 : fn;
      fx = clear ? 0.0 : fx;
      fy = clear ? 0.0 : fy;
      fz = clear ? 0.0 : fz;
      gn = clear ? 0.0 : gn;
      gu = clear ? 0.0 : gu;
      gx = clear ? 0.0 : gx;
      gy = clear ? 0.0 : gy;
      gz = clear ? 0.0 : gz;
      hx = clear ? 0.0 : hx;
      hy = clear ? 0.0 : hy;
      hz = clear ? 0.0 : hz;
      ft = clear ? 0.0 : ft;
      sx1 = fx + gx;
      sy1 = fy + gy;
      sz1 = fz + gz;
    }

    // Mohr–Coulomb (without cohesion the areas are left out: both sums would leave the limit as it is)
    const law::Slip slip(law::shear_limit<Cohesive>(friction, typeI, ft, ra, rb, dist, lmin),
                         sx1 * sx1 + sy1 * sy1 + sz1 * sz1);
    const bool drop = slip.drop != 0, scale = slip.scale != 0;
    const double sliding = slip.sliding(ft, kSliding);
    fx = slip.slid(fx);
    fy = slip.slid(fy);
    fz = slip.slid(fz);
    if constexpr (binder) {
      gx = slip.slid(gx);
      gy = slip.slid(gy);
      gz = slip.slid(gz);
      if constexpr (prony) {
        const double mode = cleared != 0 ? 3.0 : (drop ? 2.0 : (scale ? 1.0 : 0.0));
        const double done = ((inr != 0) & !kept) ? mode : 0.0;  // (out of range, or to be redone: nothing)
        out.pmode[i] = done;
        out.pratio[i] = done == 1 ? slip.ratio : 1.0;  // (× 1 where there is no slip: the factor as it is)
      }
      sx1 = drop ? 0.0 : (scale ? fx + gx : sx1);
      sy1 = drop ? 0.0 : (scale ? fy + gy : sy1);
      sz1 = drop ? 0.0 : (scale ? fz + gz : sz1);
      if constexpr (Stored) BF[i] = kept ? bf0 : gn;
      if constexpr (!prony) BU[i] = kept ? bu0 : gu;
      if constexpr (Stored) {
        BX[i] = kept ? gx0 : gx;
        BY[i] = kept ? gy0 : gy;
        BZ[i] = kept ? gz0 : gz;
      }
      if constexpr (!prony) {
        KX[i] = kept ? hx0 : hx;
        KY[i] = kept ? hy0 : hy;
        KZ[i] = kept ? hz0 : hz;
      }
    } else {
      sx1 = fx;
      sy1 = fy;
      sz1 = fz;
    }

    FN[i] = kept ? fn0 : fn;
    FX[i] = kept ? sx : fx;
    FY[i] = kept ? sy : fy;
    FZ[i] = kept ? sz : fz;
    NX[i] = kept ? ox : nx;
    NY[i] = kept ? oy : ny;
    NZ[i] = kept ? oz : nz;
    const double type = none != 0 ? 0.0 : (typeI != 0 ? 2.0 : 1.0);
    out.flag[i] = inr != 0 ? 4.0 + type + sliding : 0.0;

    // forces, stiffness damping (Type I) and moments
    const law::Damping d(gains, vn, nx, ny, nz, tx, ty, tz);
    const law::PairForce f = law::pair_force(ft, nx, ny, nz, sx1, sy1, sz1, damp * typeI != 0, d);
    out.fb[0][i] = f.fbx;
    out.fb[1][i] = f.fby;
    out.fb[2][i] = f.fbz;
    out.extra[0][i] = d.ex;
    out.extra[1][i] = d.ey;
    out.extra[2][i] = d.ez;
    const double tax = ra * f.cx, tay = ra * f.cy, taz = ra * f.cz;
    out.ta[0][i] = tax;
    out.ta[1][i] = tay;
    out.ta[2][i] = taz;
    out.tb[0][i] = rb * f.cx;
    out.tb[1][i] = rb * f.cy;
    out.tb[2][i] = rb * f.cz;
    const double overlap = -gap > limit * std::min(ra, rb) ? 1.0 : 0.0;
    const double check = f.fbx + f.fby + f.fbz + tax + tay + taz;
    out.overlap[i] = overlap;
    out.check[i] = check;
    trouble = std::max(trouble, inr * (overlap + (std::isfinite(check) ? 0.0 : 1.0)));
  }
  out.trouble = trouble;
}

// A group of consecutive lanes taken as one number in the vector units: eight where the processor
// has AVX-512 (its clone), four elsewhere (two vector operations of the AVX2 clone rather than the
// element by element code GCC makes of eight there); single lanes (double) for the last of a run.
// LaneOps<T> loads, stores and selects any of them (a group's selection as the bits of a mask: +0.0
// where it is 0, as the lane's).
using Group8 = double __attribute__((vector_size(8 * sizeof(double))));
using Group4 = double __attribute__((vector_size(4 * sizeof(double))));
#if defined(__x86_64__)
const bool kGroupsOfEight = (__builtin_cpu_init(), __builtin_cpu_supports("avx512f"));  // (a static initialiser)
#else
const bool kGroupsOfEight = false;
#endif
template <class T>
struct LaneOps {  // a group of sizeof(T) / sizeof(double) lanes
  using Mask = decltype(T{} != T{});
  static T load(const double* p) {
    T x;
    std::memcpy(&x, p, sizeof x);
    return x;
  }
  static void store(double* p, const T& x) { std::memcpy(p, &x, sizeof x); }
  static Mask nonzero(const double* p) { return load(p) != T{}; }
  static T keep_if(const Mask& m, const T& x) { return std::bit_cast<T>(std::bit_cast<Mask>(x) & m); }
  static T choose(const Mask& m, const T& a, const T& b) {
    return std::bit_cast<T>((std::bit_cast<Mask>(a) & m) | (std::bit_cast<Mask>(b) & ~m));
  }
};
template <>
struct LaneOps<double> {  // one lane
  using Mask = bool;
  static double load(const double* p) { return *p; }
  static void store(double* p, double x) { *p = x; }
  static Mask nonzero(const double* p) { return *p != 0; }
  static double keep_if(Mask m, double x) { return m ? x : 0.0; }
  static double choose(Mask m, double a, double b) { return m ? a : b; }
};

// A line of the next run's history columns into the second-level cache (prefetcht1). Fetched into the
// first (prefetcht0), the Prony mode cost 2.54 elastic cycles at 10⁴ on a Zen 4 core against 2.24 this
// way (docs/performance.md).
__attribute__((always_inline)) inline void fetch_column(const double* line) {
  __builtin_prefetch(line, 1, 2);
}

// The aggregate history of the pairs from k (a block) into cache.
__attribute__((always_inline)) inline void fetch_aggregate(const ElasticLaneInput& in, long k) {
  __builtin_prefetch(in.fn + k, 1);
  __builtin_prefetch(in.fsx + k, 1);
  __builtin_prefetch(in.fsy + k, 1);
  __builtin_prefetch(in.fsz + k, 1);
  __builtin_prefetch(in.nx + k, 1);
  __builtin_prefetch(in.ny + k, 1);
  __builtin_prefetch(in.nz + k, 1);
}

// The lanes of a run by blocks of the store's history columns (pair_store.hpp): f(i, m, h) for lanes
// i … i + m − 1 of one block, h their column 0 (column c of lane i + l at h[c·kHistoryBlock + l]); m
// is a constant (std::integral_constant) for a whole block, the common case.
using WholeBlock = std::integral_constant<int, kHistoryBlock>;
template <class F>
__attribute__((always_inline)) inline void for_blocks(const ElasticLaneInput& in, int k0, int n, F&& f) {
  for (int i = 0; i < n;) {
    const int m = std::min(kHistoryBlock - (k0 + i) % kHistoryBlock, n - i);
    double* const h = in.prony + history_index(k0 + i, in.prony_width);
    if (m == kHistoryBlock)
      f(i, WholeBlock{}, h);
    else
      f(i, m, h);
    i += m;
  }
}

// The m branch columns at h (column j at h[j·kHistoryBlock]) of one lane or a group of lanes (T) over
// the step, driven by v, each scaled by the factor s first (Scaled: the shear components,
// law::prony_component) or not (the normal branches), as prony_branches() describes: zero where not
// on, as they were where kept (Kept). Returns their sum, law::prony_total of the four partial sums
// (branch j in sum j mod 4, law::prony_partial), which stay in registers. The same columns of the
// next run's block (ahead, or nullptr) are fetched meanwhile (fetch_column).
template <class T, bool Kept, bool Scaled>
__attribute__((always_inline)) inline T advance_columns(const law::PronyStep& e, int m, double* h, const T& v,
                                                        const T& s, const typename LaneOps<T>::Mask& on,
                                                        const typename LaneOps<T>::Mask& kept, const double* ahead) {
  using O = LaneOps<T>;
  const auto branch = [&](int j) {
    double* const c = h + j * kHistoryBlock;
    if (ahead) fetch_column(ahead + j * kHistoryBlock);
    const T h0 = O::load(c);
    T f;
    if constexpr (Scaled)
      f = law::prony_component(e, j, s, h0, v);
    else
      f = law::prony_branch(e, j, h0, v);
    const T g = O::keep_if(on, f);
    O::store(c, Kept ? O::choose(kept, h0, g) : g);
    return g;
  };
  T s0{}, s1{}, s2{}, s3{};
  int j = 0;
  for (; j + 4 <= m; j += 4) {
    s0 += branch(j);
    s1 += branch(j + 1);
    s2 += branch(j + 2);
    s3 += branch(j + 3);
  }
  if (j < m) s0 += branch(j);
  if (j + 1 < m) s1 += branch(j + 1);
  if (j + 2 < m) s2 += branch(j + 2);
  return law::prony_total(s0, s1, s2, s3);
}

// One block's shear frames, lane l of the block at [l]: e1 and e2 (law::ShearFrame), the drives
// along them, the factor as stored. Made for each block just before its branches and kept on the
// stack: through 64-lane arrays, in a pass of their own over the run, the Prony mode cost 2.46
// elastic cycles at 10⁴ on a Zen 4 core against 2.05 this way (docs/performance.md).
struct BlockFrame {
  alignas(64) double e[6][kHistoryBlock], v[2][kHistoryBlock], s[kHistoryBlock];
};

// Lane i of a run (T double) or the group of lanes from i (T Group8, Group4), l its place in its
// block (f its frames), h its column 0: the normal branches, then the shear components along e1 and
// e2, their sums to out.pg[0 … 2] (the shear ones as components in the frame). ahead: the same
// lanes' column 0 in the next run's block (each of its lines fetched as this group's are stepped),
// or nullptr.
template <class T, bool Kept>
__attribute__((always_inline)) inline void advance_lanes(const law::PronyStep& en, const law::PronyStep& es,
                                                         double* h, const double* ahead, int i, int l,
                                                         const BlockFrame& f, ElasticLaneOutput& out) {
  using O = LaneOps<T>;
  const ElasticLaneOutput::Prony& p = out.prony;
  const int pn = en.m, ps = es.m;
  const auto on = O::nonzero(p.live + i);
  const auto kept = Kept ? !O::nonzero(p.act + i) : typename O::Mask{};
  const auto next = [&](int c) { return ahead ? ahead + c * kHistoryBlock : nullptr; };
  O::store(out.pg[0] + i, advance_columns<T, Kept, false>(en, pn, h, O::load(p.vn + i), T{}, on, kept, next(0)));
  if (ps == 0) return;
  if (const double* e = next(pn))  // (the frame and the factor)
    for (int c = 0; c <= law::kFactor; ++c) fetch_column(e + c * kHistoryBlock);
  const int c1 = pn + law::kFactor + 1, c2 = c1 + ps;  // the columns of the components along e1, e2
  const T s = O::load(f.s + l);
  O::store(out.pg[1] + i, advance_columns<T, Kept, true>(es, ps, h + c1 * kHistoryBlock, O::load(f.v[0] + l), s,
                                                         on, kept, next(c1)));
  O::store(out.pg[2] + i, advance_columns<T, Kept, true>(es, ps, h + c2 * kHistoryBlock, O::load(f.v[1] + l), s,
                                                         on, kept, next(c2)));
}

// The shear frames of lanes l < m of the block from lane i0 (h its column 0, ps > 0) into f, turned
// with the normal and settled on it (Settled: every live lane's e1 is settled already, so
// ShearFrame::along is ShearFrame::of), and stored: a lane that is not turned keeps its frame as it
// is; out of range, or out of Lmin, zero. The tangential velocity in it; the factor.
template <bool Kept, bool Settled>
__attribute__((always_inline)) inline void frames(const ElasticLaneInput& in, int k0, int i0, int m, double* ex,
                                                  double* sf, const ElasticLaneOutput& out, BlockFrame& f) {
  const ElasticLaneOutput::Prony& p = out.prony;
  double* const ey = ex + kHistoryBlock;
  double* const ez = ey + kHistoryBlock;
#pragma omp simd
  for (int l = 0; l < m; ++l) {
    const int i = i0 + l;
    const double ox = in.nx[k0 + i], oy = in.ny[k0 + i], oz = in.nz[k0 + i];
    const double nx = out.n[0][i], ny = out.n[1][i], nz = out.n[2][i];
    const bool turned = (out.last[i] != 0) & law::normal_moved(ox, oy, oz, nx, ny, nz);
    const double x0 = ex[l], y0 = ey[l], z0 = ez[l], s0 = sf[l];
    double x = x0, y = y0, z = z0;
    law::Turn::of(p.inv1[i], ox + nx, oy + ny, oz + nz, nx, ny, nz).apply(x, y, z);
    x = turned ? x : x0;
    y = turned ? y : y0;
    z = turned ? z : z0;
    const law::ShearFrame e = Settled ? law::ShearFrame::along(x, y, z, nx, ny, nz)
                                      : law::ShearFrame::of(x, y, z, nx, ny, nz);
    const bool live = p.live[i] != 0, kept = Kept && p.act[i] == 0;
    ex[l] = kept ? x0 : (live ? e.ax : 0.0);
    ey[l] = kept ? y0 : (live ? e.ay : 0.0);
    ez[l] = kept ? z0 : (live ? e.az : 0.0);
    sf[l] = kept ? s0 : (live ? 1.0 : 0.0);
    f.s[l] = s0;
    f.e[0][l] = e.ax, f.e[1][l] = e.ay, f.e[2][l] = e.az;
    f.e[3][l] = e.bx, f.e[4][l] = e.by, f.e[5][l] = e.bz;
    const double tx = out.vt[0][i], ty = out.vt[1][i], tz = out.vt[2][i];
    f.v[0][l] = law::prony_drive(out.pf[1][i], e.along1(tx, ty, tz));
    f.v[1][l] = law::prony_drive(out.pf[1][i], e.along2(tx, ty, tz));
  }
}

// A block's frames (frames()): settled ones as they are where every live lane's stored e1 is
// settled with room for the turn's round-off (half the tolerance; the turn changes |e1|² by a few
// units in the last place), which is nearly every block.
template <bool Kept>
__attribute__((always_inline)) inline void block_frames(const ElasticLaneInput& in, int k0, int i0, int m, int pn,
                                                        double* h, const ElasticLaneOutput& out, BlockFrame& f) {
  double* const ex = h + pn * kHistoryBlock;
  double* const sf = h + (pn + law::kFactor) * kHistoryBlock;
  const double* const ey = ex + kHistoryBlock;
  const double* const ez = ey + kHistoryBlock;
  double unsettled = 0;
#pragma omp simd reduction(max : unsettled)
  for (int l = 0; l < m; ++l) {
    const bool loose = !law::ShearFrame::settled(ex[l], ey[l], ez[l], law::ShearFrame::kSettled / 2);
    unsettled = std::max(unsettled, (loose & (out.prony.live[i0 + l] != 0)) ? 1.0 : 0.0);
  }
  if (unsettled == 0)
    frames<Kept, true>(in, k0, i0, m, ex, sf, out, f);
  else
    frames<Kept, false>(in, k0, i0, m, ex, sf, out, f);
}

// The Prony branches of a run, a block of lanes at a time, as asbal_forces steps them: a new
// contact's zeroed, a contact out of Lmin cleared, the shear frame turned with the normal, all
// advanced; their sums to out.pg for the law's pass. A lane out of range is left zero (its history is
// not read: it is a new contact when it comes back); Kept: some lane is to be redone, and keeps its
// branches as they were, for the redo.
template <bool Kept>
__attribute__((always_inline)) inline void prony_branches(const ElasticLaneInput& in, int k0, int n,
                                                          ElasticLaneOutput& out) {
  const law::PronyStep& en = *in.prony_n;
  const law::PronyStep& es = *in.prony_s;
  const int pn = en.m, ps = es.m, w = law::prony_width(pn, ps);  // (= in.prony_width: one pair type)
  const double lmin = in.lmin;
  ElasticLaneOutput::Prony& p = out.prony;
  double fresh = 0;
#pragma omp simd reduction(max : fresh)
  for (int i = 0; i < n; ++i) {
    const double dist = out.dist[i], ra = out.ra[i], rb = out.rb[i], last = out.last[i];
    const bool act = (!Kept || out.redo[i] == 0) & within_contact_range(dist, ra, rb, lmin);
    p.act[i] = act ? 1.0 : 0.0;
    p.live[i] = (act & !(dist - (ra + rb) > lmin)) ? 1.0 : 0.0;
    p.fresh[i] = (act & (last == 0)) ? 1.0 : 0.0;
    fresh = std::max(fresh, p.fresh[i]);
    p.inv1[i] = law::Turn(in.nx[k0 + i], in.ny[k0 + i], in.nz[k0 + i], out.n[0][i], out.n[1][i], out.n[2][i]).inv1;
    p.vn[i] = law::prony_drive(out.pf[0][i], out.vn[i]);
  }
  if (fresh != 0)  // (a few lanes a run at most: new contacts)
    for (int i = 0; i < n; ++i)
      if (p.fresh[i] != 0) law::clear_branches(in.prony + history_index(k0 + i, w), w, kHistoryBlock);
  // a block at a time: the frames, the branches (a whole block in groups of lanes, the lanes of a
  // part block one by one), the shear sums from the frame's components to x, y, z
  for_blocks(in, k0, n, [&](int i0, auto block, double* h) {
    BlockFrame f;
    if (ps > 0) block_frames<Kept>(in, k0, i0, block, pn, h, out, f);
    if constexpr (std::is_same_v<decltype(block), WholeBlock>) {
      const long at = (h - in.prony) + static_cast<long>(kLanes) * w;  // (no further than the list)
      const double* const ahead = at < in.prony_size ? in.prony + at : nullptr;
      if (ahead)  // (the law's pass of the next run reads these: from memory, behind the branches' stream)
        fetch_aggregate(in, k0 + i0 + kLanes);
      for (int g = 0; g < kHistoryBlock; g += 8)
        if (kGroupsOfEight) {
          advance_lanes<Group8, Kept>(en, es, h + g, ahead ? ahead + g : nullptr, i0 + g, g, f, out);
        } else {  // (the second half's lines are the first's)
          advance_lanes<Group4, Kept>(en, es, h + g, ahead ? ahead + g : nullptr, i0 + g, g, f, out);
          advance_lanes<Group4, Kept>(en, es, h + g + 4, nullptr, i0 + g + 4, g + 4, f, out);
        }
    } else {
      for (int l = 0; l < block; ++l) advance_lanes<double, Kept>(en, es, h + l, nullptr, i0 + l, l, f, out);
    }
    const int m = block;
#pragma omp simd
    for (int l = 0; l < m; ++l) {
      const int i = i0 + l;
      if (ps > 0) {
        const double a = out.pg[1][i], b = out.pg[2][i];
        const law::ShearFrame e{f.e[0][l], f.e[1][l], f.e[2][l], f.e[3][l], f.e[4][l], f.e[5][l]};
        out.pg[1][i] = e.x(a, b);
        out.pg[2][i] = e.y(a, b);
        out.pg[3][i] = e.z(a, b);
      } else {
        out.pg[1][i] = 0, out.pg[2][i] = 0, out.pg[3][i] = 0;
      }
    }
  });
}

// What the law's pass did to the binder forces (out.pmode), done to the branches: a slip or a
// drop to the shear factor, the no-tension cut to the normal branches (law::cut_branches).
__attribute__((always_inline)) inline void prony_after(const ElasticLaneInput& in, int k0, int n,
                                                       ElasticLaneOutput& out) {
  const int pn = in.prony_n->m, ps = in.prony_s->m;
  if (ps > 0)
    for_blocks(in, k0, n, [&](int i0, auto block, double* h) {
      const int m = block;
      double* const sf = h + (pn + law::kFactor) * kHistoryBlock;
#pragma omp simd
      for (int l = 0; l < m; ++l) sf[l] = law::slipped_branch(sf[l], out.pmode[i0 + l] >= 2, out.pratio[i0 + l]);
    });
  double cut = 0;
#pragma omp simd reduction(max : cut)
  for (int i = 0; i < n; ++i)  // (out of Lmin they are zero already)
    cut = std::max(cut, (out.pmode[i] == 3 ? 1.0 : 0.0) * out.prony.live[i]);
  if (cut != 0)  // (a few lanes of a run)
    for (int i = 0; i < n; ++i)
      if ((out.pmode[i] == 3) & (out.prony.live[i] != 0))
        law::clear_branches(in.prony + history_index(k0 + i, in.prony_width), pn, kHistoryBlock);
}

template <LaneBinder B, bool Cohesive>
__attribute__((always_inline)) inline void lanes(const ElasticLaneInput& in, double limit, int k0, int n,
                                                 ElasticLaneOutput& out) {
  const double* NX = in.nx + k0;
  const double* NY = in.ny + k0;
  const double* NZ = in.nz + k0;
  const double Lx = in.Lx, Ly = in.Ly, Lz = in.Lz, step = in.step;
  const double r0 = in.rate0, r1 = in.rate1, r2 = in.rate2, r3x2 = in.rate3x2;
  const double lmin = in.lmin;
  double any_redo = 0;

  // Two passes, each with a shorter chain of dependent operations per lane than the whole law:
  // more lanes are in flight at once.
#pragma omp simd reduction(max : any_redo)
  for (int i = 0; i < n; ++i) {
    double dx = out.d[0][i], dy = out.d[1][i], dz = out.d[2][i];
    nearest_image(dx, dy, dz, Lx, Ly, Lz, step);
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv = 1.0 / dist;
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
    const RelativeVelocity v(r0, r1, r2, r3x2, out.dv[0][i], out.dv[1][i], out.dv[2][i], dx, dy, dz, out.u[0][i],
                             out.u[1][i], out.u[2][i], nx, ny, nz);
    const double vn = v.x * nx + v.y * ny + v.z * nz;
    out.n[0][i] = nx, out.n[1][i] = ny, out.n[2][i] = nz;
    out.dist[i] = dist;
    out.vn[i] = vn;
    out.vt[0][i] = v.x - vn * nx, out.vt[1][i] = v.y - vn * ny, out.vt[2][i] = v.z - vn * nz;

    // a normal reversed within one step has no unique turn: the caller redoes the pair
    const double ra = out.ra[i], rb = out.rb[i], last = out.last[i];
    const double inr = within_contact_range(dist, ra, rb, lmin) ? 1.0 : 0.0;
    const double none = dist - (ra + rb) > lmin ? 1.0 : 0.0;
    const double ox = NX[i], oy = NY[i], oz = NZ[i];
    const double flipped = law::Turn::flipped(ox, oy, oz, nx, ny, nz) ? 1.0 : 0.0;
    const bool moved = (last != 0) & law::normal_moved(ox, oy, oz, nx, ny, nz);
    const double redo = moved ? inr * (1 - none) * flipped : 0.0;
    out.redo[i] = redo;
    any_redo = std::max(any_redo, redo);
  }

  out.any_redo = any_redo;
  if constexpr (B == LaneBinder::Prony) {
    if (any_redo != 0)
      prony_branches<true>(in, k0, n, out);
    else
      prony_branches<false>(in, k0, n, out);
  }
  // (written out: through a lambda GCC keeps the law out of the clones that are not flattened, and
  // the elastic mode ran at 0.6 of its speed)
  if constexpr (B == LaneBinder::Prony)
    if (!in.record) {  // (the binder forces left out of the store)
      if (any_redo != 0)
        law_pass<B, Cohesive, true, false>(in, limit, k0, n, out);
      else
        law_pass<B, Cohesive, false, false>(in, limit, k0, n, out);
      prony_after(in, k0, n, out);
      return;
    }
  if (any_redo != 0)
    law_pass<B, Cohesive, true>(in, limit, k0, n, out);
  else
    law_pass<B, Cohesive, false>(in, limit, k0, n, out);
  if constexpr (B == LaneBinder::Prony) prony_after(in, k0, n, out);
}

// Without cohesion the contact areas are not evaluated (both sums leave fs_max as it is).
template <LaneBinder B>
__attribute__((always_inline)) inline void lanes_for(const ElasticLaneInput& in, double limit, int k0, int n,
                                                     ElasticLaneOutput& out) {
  if (in.coh_p != 0 || in.coh_a != 0)
    lanes<B, true>(in, limit, k0, n, out);
  else
    lanes<B, false>(in, limit, k0, n, out);
}

}  // namespace

// A particle's x, y, z are read as four doubles (the fourth is the next particle's x): a < b, so a is
// never the last particle; b is, rarely, and is then read as three.
ASBAL_LANE_CLONES
void gather_lanes(const LaneParticles& p, const int* pa, const int* pb, const std::uint8_t* flag, int n, int ahead,
                  ElasticLaneOutput& out) {
  using Quad = double __attribute__((vector_size(32)));
  const double* __restrict pos = p.pos;
  const double* __restrict vel = p.vel;
  const double* __restrict spin = p.spin;
  const double* __restrict rad = p.radius;
  for (int i = 0; i < ahead; ++i) {  // the next run's partners, from memory while this one computes
    const long c = pb[n + i];
    __builtin_prefetch(pos + 3 * c);
    __builtin_prefetch(vel + 3 * c);
    __builtin_prefetch(spin + 3 * c);
    __builtin_prefetch(rad + c);
  }
  const auto pair_data = [&](int i) {  // the radii and the last type
    const int was = flag[i];
    out.last[i] = (was & kInRange) ? (was & kTypeMask) : 0;
    out.ra[i] = rad[pa[i]];
    out.rb[i] = rad[pb[i]];
  };
  // four pairs' vectors (x, y, z, any) → x, y and z of the four, stored at to[0..2] + i
  const auto transpose_store = [](const Quad* v, double (&to)[3][kLanes], int i) {
    const Quad t0 = __builtin_shufflevector(v[0], v[1], 0, 4, 2, 6);  // x0 x1 z0 z1
    const Quad t1 = __builtin_shufflevector(v[0], v[1], 1, 5, 1, 5);  // y0 y1
    const Quad t2 = __builtin_shufflevector(v[2], v[3], 0, 4, 2, 6);
    const Quad t3 = __builtin_shufflevector(v[2], v[3], 1, 5, 1, 5);
    const Quad x = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
    const Quad y = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    const Quad z = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
    std::memcpy(to[0] + i, &x, sizeof x);
    std::memcpy(to[1] + i, &y, sizeof y);
    std::memcpy(to[2] + i, &z, sizeof z);
  };
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    Quad d[4], dv[4], u[4];
    for (int j = 0; j < 4; ++j) {
      pair_data(i + j);
      const long a = 3L * pa[i + j], b = 3L * pb[i + j];
      Quad xa, xb, va, vb, wa, wb;  // four doubles each, no alignment
      std::memcpy(&xa, pos + a, sizeof xa);
      std::memcpy(&va, vel + a, sizeof va);
      std::memcpy(&wa, spin + a, sizeof wa);
      if (pb[i + j] + 1 < p.count) {
        std::memcpy(&xb, pos + b, sizeof xb);
        std::memcpy(&vb, vel + b, sizeof vb);
        std::memcpy(&wb, spin + b, sizeof wb);
      } else {
        xb = Quad{pos[b], pos[b + 1], pos[b + 2], 0};
        vb = Quad{vel[b], vel[b + 1], vel[b + 2], 0};
        wb = Quad{spin[b], spin[b + 1], spin[b + 2], 0};
      }
      d[j] = xb - xa;
      dv[j] = vb - va;
      u[j] = out.rb[i + j] * wb + out.ra[i + j] * wa;
    }
    transpose_store(d, out.d, i);
    transpose_store(dv, out.dv, i);
    transpose_store(u, out.u, i);
  }
  for (; i < n; ++i) {
    pair_data(i);
    const long a = 3L * pa[i], b = 3L * pb[i];
    for (int c = 0; c < 3; ++c) {
      out.d[c][i] = pos[b + c] - pos[a + c];
      out.dv[c][i] = vel[b + c] - vel[a + c];
      out.u[c][i] = out.rb[i] * spin[b + c] + out.ra[i] * spin[a + c];
    }
  }
}

ASBAL_LANE_CLONES
void elastic_lanes(const ElasticLaneInput& in, double limit, int k0, int n, ElasticLaneOutput& out) {
  lanes_for<LaneBinder::None>(in, limit, k0, n, out);
}

ASBAL_LANE_CLONES
void exact_binder_lanes(const ElasticLaneInput& in, double limit, int k0, int n, ElasticLaneOutput& out) {
  lanes_for<LaneBinder::Exact>(in, limit, k0, n, out);
}

ASBAL_LANE_CLONES
void asbal1995_binder_lanes(const ElasticLaneInput& in, double limit, int k0, int n, ElasticLaneOutput& out) {
  lanes_for<LaneBinder::Asbal1995>(in, limit, k0, n, out);
}

ASBAL_LANE_CLONES ASBAL_LANE_FLATTEN
void prony_binder_lanes(const ElasticLaneInput& in, double limit, int k0, int n, ElasticLaneOutput& out) {
  lanes_for<LaneBinder::Prony>(in, limit, k0, n, out);
}

}  // namespace asbal::dem
