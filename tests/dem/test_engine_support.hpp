// Private contact laws for the engine's tests (the real law is tested in test_contact*.cpp).
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "dem/contact_law.hpp"
#include "dem/engine.hpp"
#include "dem/packing.hpp"

namespace asbal::dem::testing {

// Sanitizer builds (ASan + UBSan at -O1) run the engine about 10× slower: the heavy physics
// tests scale down there and say so.
#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif

// Frictionless elastic spheres, total form: fn = kn·overlap (a conservative force).
class ElasticLaw : public ContactLaw {
 public:
  std::string name() const override { return "test-elastic"; }
  ContactResult update(const ContactGeometry& g, const PairConstants& c, double, ContactState& s) const override {
    ContactResult r;
    if (g.gap > 0) {
      s = ContactState{};
      return r;
    }
    r.type = ContactType::TypeI;
    r.fn = c.kn * (-g.gap);
    r.force_on_b = r.fn * g.normal;
    return r;
  }
};

// A bonded elastic network: every pair found in range keeps a normal spring of rest gap = its gap
// when found (tension allowed; the law's own history column "rest_gap") and an incremental shear
// spring. An elastic solid for servo tests.
// A bonded spring about a rest gap: normal force kn·(rest gap − gap) (tension too), an incremental
// shear spring kept tangent.
inline ContactResult bonded_spring(const ContactGeometry& g, const PairConstants& c, double dt, ContactState& s,
                                   double rest_gap) {
  ContactResult r;
  r.type = ContactType::TypeI;
  r.fn = c.kn * (rest_gap - g.gap);
  const Vec3 vt = g.rel_velocity - g.rel_velocity.dot(g.normal) * g.normal;
  s.fs_agg -= c.ks * vt * dt;
  s.fs_agg -= s.fs_agg.dot(g.normal) * g.normal;
  r.fs = s.fs_agg;
  r.force_on_b = r.fn * g.normal + r.fs;
  r.torque_a = g.ra * r.fs.cross(g.normal);
  r.torque_b = g.rb * r.fs.cross(g.normal);
  return r;
}

class BondedLaw : public ContactLaw {
 public:
  std::string name() const override { return "test-bonded"; }
  std::vector<std::string> history_columns() const override { return {"rest_gap"}; }
  ContactResult update(const ContactGeometry&, const PairConstants&, double, ContactState&) const override {
    return {};  // (the engine calls update_history: this law needs its column)
  }
  ContactResult update_history(const ContactGeometry& g, const PairConstants& c, double dt, ContactState& s,
                               double* rest_gap) const override {
    if (s.last_type == ContactType::None) {
      *rest_gap = g.gap;
      s.last_type = ContactType::TypeI;
    }
    return bonded_spring(g, c, dt, s, *rest_gap);
  }
};

// Contacts that carry nothing (kinematics of the cell alone).
class ZeroLaw : public ContactLaw {
 public:
  std::string name() const override { return "test-zero"; }
  ContactResult update(const ContactGeometry&, const PairConstants&, double, ContactState&) const override {
    ContactResult r;
    r.type = ContactType::TypeII;
    return r;
  }
};

class NanLaw : public ContactLaw {
 public:
  std::string name() const override { return "test-nan"; }
  ContactResult update(const ContactGeometry& g, const PairConstants&, double, ContactState&) const override {
    ContactResult r;
    r.type = ContactType::TypeI;
    r.fn = std::numeric_limits<double>::quiet_NaN();
    r.force_on_b = r.fn * g.normal;
    return r;
  }
};

// Splitmix-style portable uniform numbers for test configurations.
struct TestRng {
  std::uint64_t x;
  double operator()() {
    x += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
};

// A small dense periodic packing by the bench's protocol (shorter compaction under sanitizers).
inline Packing dense_packing(int n) {
  PackingProtocol q;
  q.n = n;
  q.compaction_cycles = kSanitized ? 60 : 400;
  q.relaxation_cycles = kSanitized ? 20 : 100;
  return build_packing(q);
}

// Two 6 mm spheres overlapping by 0.5 mm along +x in a 5 cm cell, and the same pair with b moved
// through a to the same overlap along −x, exactly (its normal reverses within one step: the vector
// lanes hand such a contact to the general law), the contact's last normal +x.
inline Packing overlapping_pair() {
  Packing p;
  p.cell = Vec3(0.05, 0.05, 0.05);
  p.pos = {Vec3(0.02, 0.02, 0.02), Vec3(0.0255, 0.02, 0.02)};  // m
  p.radius = {0.003, 0.003};
  return p;
}
inline void reverse_pair(EngineState& st) {
  st.p.pos[0] = Vec3(0.02, 0.02, 0.02);
  st.p.pos[1] = Vec3(0.0145, 0.02, 0.02);
  st.c.state[0].last_normal = Vec3(1, 0, 0);
}

}  // namespace asbal::dem::testing
