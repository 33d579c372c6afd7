// The Verlet list with the contact history kept per listed pair (as LAMMPS keeps its shear history
// per neighbour): each cycle visits every listed pair once, and a pair that comes into contact range
// is a contact with a fresh history, one that leaves it forgets its history. Pairs are in CSR form by
// the lower index a with b ascending, so the contacts, read in pair order, are sorted by (a, b).
#pragma once

#include <algorithm>
#include <climits>
#include <cstdint>
#include <vector>

#include "dem/contact_detection.hpp"
#include "dem/contact_law.hpp"
#include "dem/large_vector.hpp"
#include "dem/state.hpp"

namespace asbal::dem {

// What a listed pair was at its last visit: flag = kInRange | ContactType | kSliding.
inline constexpr std::uint8_t kInRange = 4, kSliding = 8, kTypeMask = 3;

// The aggregate part of ContactState, and the contact's geometry of the last update.
struct AggregateHistory {
  double fn = 0;                     // ContactState::fn_agg
  Vec3 fs = Vec3::Zero();            // ContactState::fs_agg
  Vec3 normal = Vec3::Zero();        // ContactState::last_normal, and the output normal
  double distance = 0;               // centre distance D of the last recording cycle (output gap, branch)
};

// What a law other than the built-in one returned for a pair (the built-in law's is its history).
struct LawOutput {
  double fn = 0;
  Vec3 fs = Vec3::Zero(), force_on_b = Vec3::Zero();
};

// The binder part of ContactState (kept only while some pair type has an active binder).
struct BinderHistory {
  double fn = 0, uk_n = 0;
  Vec3 fs = Vec3::Zero(), uk_s = Vec3::Zero();
};

// AggregateHistory per pair, as separate arrays (the elastic pair loop reads them lane by lane).
struct AggregateArrays {
  LargeVector<double> fn, fsx, fsy, fsz, nx, ny, nz, distance;

  AggregateHistory get(int k) const {
    return {fn[k], Vec3(fsx[k], fsy[k], fsz[k]), Vec3(nx[k], ny[k], nz[k]), distance[k]};
  }
  void set(int k, const AggregateHistory& h) {
    set_force(k, h.fn, h.fs);
    set_geometry(k, h.normal, h.distance);
  }
  void set_force(int k, double f, const Vec3& s) {
    fn[k] = f;
    fsx[k] = s.x();
    fsy[k] = s.y();
    fsz[k] = s.z();
  }
  void set_geometry(int k, const Vec3& n, double d) {
    nx[k] = n.x();
    ny[k] = n.y();
    nz[k] = n.z();
    distance[k] = d;
  }
  void assign(std::size_t n) {
    for (auto* v : {&fn, &fsx, &fsy, &fsz, &nx, &ny, &nz, &distance}) v->assign(n, 0.0);
  }
};

// BinderHistory per pair, as separate arrays (empty while no binder is active).
struct BinderArrays {
  LargeVector<double> fn, uk, fsx, fsy, fsz, ukx, uky, ukz;

  bool empty() const { return fn.empty(); }
  BinderHistory get(int k) const {
    return {fn[k], uk[k], Vec3(fsx[k], fsy[k], fsz[k]), Vec3(ukx[k], uky[k], ukz[k])};
  }
  void set(int k, const BinderHistory& h) {
    fn[k] = h.fn;
    uk[k] = h.uk_n;
    fsx[k] = h.fs.x();
    fsy[k] = h.fs.y();
    fsz[k] = h.fs.z();
    ukx[k] = h.uk_s.x();
    uky[k] = h.uk_s.y();
    ukz[k] = h.uk_s.z();
  }
  void assign(std::size_t n) {
    for (auto* v : {&fn, &uk, &fsx, &fsy, &fsz, &ukx, &uky, &ukz}) v->assign(n, 0.0);
  }
  void clear() {
    for (auto* v : {&fn, &uk, &fsx, &fsy, &fsz, &ukx, &uky, &ukz}) *v = {};
  }
  void clear_kelvin() {  // (for the Prony lanes, which leave them alone: a Prony element has none)
    for (auto* v : {&uk, &ukx, &uky, &ukz}) std::fill(v->begin(), v->end(), 0.0);
  }
};

// The bonds' history (law::Bond) per pair, as separate arrays (empty unless bonds can break).
struct BondArrays {
  LargeVector<double> stage, gap0, damage;

  bool empty() const { return stage.empty(); }
  law::Bond get(int k) const { return {stage[k], gap0[k], damage[k]}; }
  void set(int k, const law::Bond& h) {
    stage[k] = h.stage;
    gap0[k] = h.gap0;
    damage[k] = h.damage;
  }
  void assign(std::size_t n) {
    for (auto* v : {&stage, &gap0, &damage}) v->assign(n, 0.0);
  }
  void clear() {
    for (auto* v : {&stage, &gap0, &damage}) *v = {};
  }
};

// The history columns are kept by blocks of kHistoryBlock consecutive pairs, column by column within
// a block: column c of pair k at history_index(k, w) + c·kHistoryBlock, w columns a pair. A block's
// column is one cache line, and a group of vector lanes steps a block's columns one after another, so
// the history is read in the order it lies in memory.
inline constexpr int kHistoryBlock = 8;
inline long history_index(long k, int w) { return k / kHistoryBlock * kHistoryBlock * w + k % kHistoryBlock; }
inline std::size_t history_size(std::size_t pairs, int w) {  // (whole blocks)
  return (pairs + kHistoryBlock - 1) / kHistoryBlock * kHistoryBlock * static_cast<std::size_t>(w);
}

struct PairStore {
  LargeVector<int> first;            // pairs of particle a are [first[a], first[a + 1])
  LargeVector<int> a;                // a of each pair
  LargeVector<int> b;
  LargeVector<std::uint8_t> flag;    // 0: not a contact at the last visit (no history)
  AggregateArrays agg;
  BinderArrays binder;               // empty, or one per pair
  BondArrays bond;                   // empty, or one per pair
  LargeVector<Vec3> damping;         // the stiffness-damping force on b of each Type I contact, kept
                                     // on recording cycles only (empty on the others: at a million
                                     // particles it is a tenth of the memory)
  LargeVector<int> bfirst;           // smallest a listed with b = i (INT_MAX if none)
  // A contact law other than the built-in one keeps its whole state and its result per pair.
  LargeVector<ContactState> law_state;
  LargeVector<LawOutput> law_out;
  // and its own history columns (ContactLaw::history_columns), w a pair, by blocks (history_index);
  // under the built-in law these columns hold the Prony branches (prony_columns() of the pair's type
  // in use)
  int history_width = 0;
  LargeVector<double> law_history;
  double* history(int k) { return law_history.data() + history_index(k, history_width); }  // (column 0)
  const double* history(int k) const { return law_history.data() + history_index(k, history_width); }
  // rebuild()'s scratch, kept from one rebuild to the next (fresh pages for every list would cost
  // more than moving the history): new pair → old pair, and one field's worth of storage
  LargeVector<int> from;
  LargeVector<double> spare, spare_history;
  LargeVector<std::uint8_t> spare_flag;
  void release_scratch() {  // (the history's spare, the largest, is kept: it is part of the rebuild's
                            // peak anyway, and made anew it costs fresh pages at every rebuild)
    from = {};
    spare = {};
    spare_flag = {};
  }

  int size() const { return static_cast<int>(b.size()); }
  int particles() const { return first.empty() ? 0 : static_cast<int>(first.size()) - 1; }
  bool contact(int k) const { return flag[k] & kInRange; }
  ContactType type(int k) const { return static_cast<ContactType>(flag[k] & kTypeMask); }

  // The history a pair's contact law continues from (a fresh one if the pair was no contact, or of
  // type None under the built-in law, which has cleared it); set_state stores all but the normal
  // and the type, which the pair loop writes.
  ContactState state(int k) const;
  void set_state(int k, const ContactState& s);
};

// The new list `pairs` (sorted by (a, b)) for np particles, keeping the history of the contacts of
// the store that are listed again (on `threads` threads). `pairs` is left with the old list's
// storage, for the next search to fill.
void rebuild(PairStore& store, PairList& pairs, int np, int threads = 1);
// The same from the contact list of a restored state (generic: the law is not the built-in one).
void rebuild(PairStore& store, const PairList& pairs, int np, bool generic, const Contacts& old);

// Make the binder or bond history or the damping record present (zero) or absent.
void set_binder_history(PairStore& store, bool on);
void set_bond_history(PairStore& store, bool on);
void set_damping_record(PairStore& store, bool on);

}  // namespace asbal::dem
