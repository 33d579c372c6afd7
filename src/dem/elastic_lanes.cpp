// Built with -ffp-contract=off (src/CMakeLists.txt): no fused multiply-adds, so every clone
// below rounds as the scalar law does, on any processor. Conditions are combined as 0/1 doubles and
// every lane quantity is a double: so the vectoriser takes the whole body as selections of one width.
#include "dem/elastic_lanes.hpp"

#include <algorithm>
#include <cmath>

#include "dem/contact_detection.hpp"

namespace asbal::dem {

#if defined(__x86_64__) && !defined(__SANITIZE_ADDRESS__)
#define ASBAL_LANE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define ASBAL_LANE_CLONES
#endif

ASBAL_LANE_CLONES
void elastic_lanes(const ElasticLaneInput& in, double limit, int k0, int n, ElasticLaneOutput& out) {
  double* FN = in.fn + k0;
  double* FX = in.fsx + k0;
  double* FY = in.fsy + k0;
  double* FZ = in.fsz + k0;
  double* NX = in.nx + k0;
  double* NY = in.ny + k0;
  double* NZ = in.nz + k0;
  double* DI = in.distance + k0;
  const double Lx = in.Lx, Ly = in.Ly, Lz = in.Lz, step = in.step;
  const double kn = in.kn, ks_dt = in.ks_dt, mu1 = in.mu_typeI, mu2 = in.mu_typeII, lmin = in.lmin, dt = in.dt;
  const double bkn = in.beta_kn, bks = in.beta_ks;
  const double damp = in.damp ? 1.0 : 0.0;

#pragma omp simd
  for (int i = 0; i < n; ++i) {
    // nearest image (CellGeom::min_image)
    double dx = out.d[0][i], dy = out.d[1][i], dz = out.d[2][i];
    const double ky = !(std::abs(dy) < 0.25 * Ly) ? std::floor(dy / Ly + 0.5) : 0.0;
    dy -= ky * Ly;
    dx -= ky * step;
    const double kx = !(std::abs(dx) < 0.25 * Lx) ? std::floor(dx / Lx + 0.5) : 0.0;
    dx -= kx * Lx;
    const double kz = !(std::abs(dz) < 0.25 * Lz) ? std::floor(dz / Lz + 0.5) : 0.0;
    dz -= kz * Lz;
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double ra = out.ra[i], rb = out.rb[i];
    const double rsum = ra + rb;
    const double inr = dist - (ra + rb) <= lmin + kGapTolerance * (ra + rb) ? 1.0 : 0.0;
    const double inv = 1.0 / dist;
    const double nx = dx * inv, ny = dy * inv, nz = dz * inv;
    const double gap = dist - rsum;
    const double none = gap > lmin ? 1.0 : 0.0, typeI = gap <= 0 ? 1.0 : 0.0;

    // v_rel = (v_b − v_a) + ė·d − (R_b ω_b + R_a ω_a) × n
    const double ux = out.u[0][i], uy = out.u[1][i], uz = out.u[2][i];
    const double vx = (out.dv[0][i] + (in.rate0 * dx + in.rate3x2 * dy)) - (uy * nz - uz * ny);
    const double vy = (out.dv[1][i] + in.rate1 * dy) - (uz * nx - ux * nz);
    const double vz = (out.dv[2][i] + in.rate2 * dz) - (ux * ny - uy * nx);
    const double vn = vx * nx + vy * ny + vz * nz;
    const double tx = vx - vn * nx, ty = vy - vn * ny, tz = vz - vn * nz;

    // the stored shear force turned with the normal (NormalRotation)
    const double last = out.last[i];
    const double ox = NX[i], oy = NY[i], oz = NZ[i];
    const double sx = FX[i], sy = FY[i], sz = FZ[i];
    const double c = ox * nx + oy * ny + oz * nz;
    const double qx = oy * nz - oz * ny, qy = oz * nx - ox * nz, qz = ox * ny - oy * nx;
    const double flipped = 1 + c < 1e-12 ? 1.0 : 0.0;
    const double inv1 = 1 / (1 + c);
    const double kd = (qx * sx + qy * sy + qz * sz) * inv1;
    double rx = (c * sx + (qy * sz - qz * sy)) + kd * qx;
    double ry = (c * sy + (qz * sx - qx * sz)) + kd * qy;
    double rz = (c * sz + (qx * sy - qy * sx)) + kd * qz;
    const double rd = rx * nx + ry * ny + rz * nz;
    rx -= rd * nx;
    ry -= rd * ny;
    rz -= rd * nz;
    const double shear = (sx != 0 ? 1.0 : 0.0) + (sy != 0 ? 1.0 : 0.0) + (sz != 0 ? 1.0 : 0.0);
    const double moved = (ox != nx ? 1.0 : 0.0) + (oy != ny ? 1.0 : 0.0) + (oz != nz ? 1.0 : 0.0);
    const bool turn = (last != 0 ? shear * moved : 0.0) > 0;
    // a normal reversed within one step has no unique rotation: the caller redoes the pair
    const double redo = turn ? inr * typeI * flipped : 0.0;
    out.redo[i] = redo;
    out.old[0][i] = FN[i];
    out.old[1][i] = sx;
    out.old[2][i] = sy;
    out.old[3][i] = sz;
    out.old[4][i] = ox;
    out.old[5][i] = oy;
    out.old[6][i] = oz;
    double fx = turn ? rx : sx;
    double fy = turn ? ry : sy;
    double fz = turn ? rz : sz;
    fx = last != 0 ? fx : 0.0;
    fy = last != 0 ? fy : 0.0;
    fz = last != 0 ? fz : 0.0;

    // Type I: the linear springs; Type II and None carry nothing without a binder
    double fn = last == 2 ? FN[i] - kn * vn * dt : kn * (-gap);
    fx -= ks_dt * tx;
    fy -= ks_dt * ty;
    fz -= ks_dt * tz;
    const bool keep = (fn < 0 ? 0.0 : typeI) != 0;
    fn = keep ? fn : 0.0;
    fx = keep ? fx : 0.0;
    fy = keep ? fy : 0.0;
    fz = keep ? fz : 0.0;

    // Mohr–Coulomb
    const double fs_max = typeI != 0 ? mu1 * fn : mu2 * fn;
    const double f2 = fx * fx + fy * fy + fz * fz;
    const bool nopos = !(fs_max > 0);
    const bool scale = (nopos ? 0.0 : (f2 > fs_max * fs_max ? 1.0 : 0.0)) != 0;
    const double loaded = (fn != 0 ? 1.0 : 0.0) + (f2 > 0 ? 1.0 : 0.0);
    const double sliding = nopos ? (loaded > 0 ? 8.0 : 0.0) : (scale ? 8.0 : 0.0);
    const double ratio = fs_max / std::sqrt(f2);
    fx = nopos ? 0.0 : (scale ? fx * ratio : fx);
    fy = nopos ? 0.0 : (scale ? fy * ratio : fy);
    fz = nopos ? 0.0 : (scale ? fz * ratio : fz);

    FN[i] = fn;
    FX[i] = fx;
    FY[i] = fy;
    FZ[i] = fz;
    NX[i] = nx;
    NY[i] = ny;
    NZ[i] = nz;
    DI[i] = dist;
    const double type = none != 0 ? 0.0 : (typeI != 0 ? 2.0 : 1.0);
    out.flag[i] = inr != 0 ? 4.0 + type + sliding : 0.0;

    // forces, stiffness damping (Type I) and moments
    const bool damped = damp * typeI != 0;
    const double gx = bks * tx, gy = bks * ty, gz = bks * tz;
    const double bv = bkn * vn;
    const double ex = bv * nx + gx, ey = bv * ny + gy, ez = bv * nz + gz;
    const double bx = fn * nx + fx, by = fn * ny + fy, bz = fn * nz + fz;
    const double fbx = damped ? bx + ex : bx, fby = damped ? by + ey : by, fbz = damped ? bz + ez : bz;
    const double mx = damped ? fx + gx : fx, my = damped ? fy + gy : fy, mz = damped ? fz + gz : fz;
    const double cx = my * nz - mz * ny, cy = mz * nx - mx * nz, cz = mx * ny - my * nx;
    out.fb[0][i] = fbx;
    out.fb[1][i] = fby;
    out.fb[2][i] = fbz;
    out.extra[0][i] = ex;
    out.extra[1][i] = ey;
    out.extra[2][i] = ez;
    const double tax = ra * cx, tay = ra * cy, taz = ra * cz;
    out.ta[0][i] = tax;
    out.ta[1][i] = tay;
    out.ta[2][i] = taz;
    out.tb[0][i] = rb * cx;
    out.tb[1][i] = rb * cy;
    out.tb[2][i] = rb * cz;
    const double ax = rsum * nx, ay = rsum * ny, az = rsum * nz;
    const bool sum = (redo == 0.0 ? inr : 0.0) != 0;
    out.stress[0][i] += sum ? fbx * ax : 0.0;
    out.stress[1][i] += sum ? fbx * ay : 0.0;
    out.stress[2][i] += sum ? fbx * az : 0.0;
    out.stress[3][i] += sum ? fby * ax : 0.0;
    out.stress[4][i] += sum ? fby * ay : 0.0;
    out.stress[5][i] += sum ? fby * az : 0.0;
    out.stress[6][i] += sum ? fbz * ax : 0.0;
    out.stress[7][i] += sum ? fbz * ay : 0.0;
    out.stress[8][i] += sum ? fbz * az : 0.0;
    out.overlap[i] = -gap > limit * std::min(ra, rb) ? 1.0 : 0.0;
    out.check[i] = fbx + fby + fbz + tax + tay + taz;
  }
}

}  // namespace asbal::dem
