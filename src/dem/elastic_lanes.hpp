// The contact law over a run of consecutive listed pairs at once, lane by lane for the vector units:
// geometry, classification, the stored shear forces' turn, the linear springs, the Burgers binder
// (exact or asbal1995), no tension, Mohr–Coulomb and stiffness damping, built from the same pieces
// (law/) as asbal_forces and the pair loop of forces.cpp, with every branch taken as a selection.
// For engines whose pair types present share one set of constants without Hertz. The sums to
// particles and stress, which need the pairs in order, are left to the caller.
#pragma once

#include <cstdint>

#include "dem/law/binder_element.hpp"
#include "dem/law/prony_element.hpp"
#include "dem/vector_clones.hpp"

namespace asbal::dem {

inline constexpr int kLanes = 64;  // pairs per run

enum class LaneBinder { None, Exact, Asbal1995, Prony };


struct ElasticLaneInput {
  // the aggregate history of each pair, read and updated
  double *fn, *fsx, *fsy, *fsz, *nx, *ny, *nz;  // (the distance: out.dist)
  // the binder history (LaneBinder other than None)
  double *bfn, *buk, *bsx, *bsy, *bsz, *bkx, *bky, *bkz;
  double Lx, Ly, Lz, step;                       // cell and shear step
  double rate0, rate1, rate2, rate3x2;           // ed11 ed22 ed33 and 2·ed12 of the last motion
  double kn, ks_dt, mu_typeI, mu_typeII, lmin, dt;
  double coh_p, coh_a;                           // cohesions (× dry_area, × binder_area)
  double beta_kn, beta_ks;                       // −β·kn, −β·ks (0 without stiffness damping)
  bool damp;
  bool tension;                                  // PairConstants::binder_tension
  bool record;  // a recording cycle: the Prony binder forces are kept in bfn, bsx, bsy, bsz (the outputs')
  law::BinderStep normal, shear;
  // LaneBinder::Prony: the history columns (prony_width per pair, by blocks of kHistoryBlock pairs:
  // history_index; a run is whole blocks, or part of one) and the steps
  double* prony;
  long prony_size;  // (doubles)
  int prony_width;
  const law::PronyStep *prony_n, *prony_s;
};

struct ElasticLaneOutput {
  // in, filled by the caller for each lane:
  alignas(64) double last[kLanes];   // the pair's type at the last visit (ContactType; 0 if none)
  alignas(64) double d[3][kLanes];   // x_b − x_a (before the nearest image)
  alignas(64) double dv[3][kLanes];  // v_b − v_a
  alignas(64) double u[3][kLanes];   // R_b ω_b + R_a ω_a
  alignas(64) double ra[kLanes], rb[kLanes];
  alignas(64) double pf[2][kLanes];  // LaneBinder::Prony: the pair type's Prony factors, normal and shear
  // out:
  // (numbers as doubles: the vector units then take every lane quantity at the same width)
  alignas(64) double flag[kLanes];   // the pair's new flag (kInRange | type | kSliding), 0 out of range
  alignas(64) double overlap[kLanes];  // 1: overlap beyond the limit
  alignas(64) double fb[3][kLanes];  // force on b, damping included
  alignas(64) double ta[3][kLanes], tb[3][kLanes];
  alignas(64) double extra[3][kLanes];  // the damping part of fb
  alignas(64) double check[kLanes];  // a sum that is not finite when a force or moment is not
  alignas(64) double redo[kLanes];   // 1: the normal reversed (no unique rotation): redo with the
                                     // law (the pair's history is left as it was)
  // between the law's two passes (geometry and relative velocity; then the forces); n is also the
  // normal of the stress arm (Ra + Rb) n:
  alignas(64) double n[3][kLanes], dist[kLanes], vn[kLanes], vt[3][kLanes];
  // LaneBinder::Prony, between the branches' passes and the law's: the binder forces (fn, fs) of
  // the advanced branches, and what the law did to them (pmode: 0 nothing, or out of range, or to be
  // redone; 1 slip, the shear scaled by pratio (1 where pmode is not 1); 2 slip dropped the shear; 3
  // cleared)
  alignas(64) double pg[4][kLanes], pmode[kLanes], pratio[kLanes];
  struct Prony {  // the branches' pass: which lanes advance them, and how
    alignas(64) double act[kLanes], live[kLanes], fresh[kLanes];
    alignas(64) double vn[kLanes];    // the normal branches' drive (law::prony_drive)
    alignas(64) double inv1[kLanes];  // the turn's 1/(1 + o·n)
  } prony;
  double any_redo = 0;  // out: 1 if some lane is to be redone
  double trouble = 0;   // out: 1 if some lane has an overlap beyond the limit or a force not finite
};

// The particles' data of pairs a[i], b[i] (i < n ≤ kLanes, a[i] < b[i]) into out.d, dv, u, ra, rb,
// and each pair's last type from its flag (PairStore::flag) into out.last: pos, vel and spin are x,
// y, z of each particle in turn. The partners b[n + i] of the next run (i < ahead) are fetched
// into cache meanwhile.
struct LaneParticles {
  const double *pos, *vel, *spin, *radius;
  int count;
};
void gather_lanes(const LaneParticles& p, const int* a, const int* b, const std::uint8_t* flag, int n, int ahead,
                  ElasticLaneOutput& out);

// Pairs k0 .. k0 + n − 1 (n ≤ kLanes), their particles' data in out's inputs; overlap_limit as
// Settings::overlap_limit.
void elastic_lanes(const ElasticLaneInput& in, double overlap_limit, int k0, int n, ElasticLaneOutput& out);
void exact_binder_lanes(const ElasticLaneInput& in, double overlap_limit, int k0, int n, ElasticLaneOutput& out);
void asbal1995_binder_lanes(const ElasticLaneInput& in, double overlap_limit, int k0, int n, ElasticLaneOutput& out);
void prony_binder_lanes(const ElasticLaneInput& in, double overlap_limit, int k0, int n, ElasticLaneOutput& out);

}  // namespace asbal::dem
