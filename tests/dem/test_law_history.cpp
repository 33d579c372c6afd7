// A contact law that exists only in this file, with two history columns of its own, run through
// the engine: found by name in the registry, its columns kept across Verlet list rebuilds and
// SAVE/RESTART bitwise, and a state written under another history refused with what differs.
//
// How it was added: this file alone. The law is a class below; it enters the registry's table
// (law_registry.cpp) as a row added at run time (ScopedContactLaw), so no source file was edited.
// A law of the library would be a file of its own and one row in law_registry.cpp's built-in table.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "dem/engine.hpp"
#include "dem/law_registry.hpp"
#include "test_engine_support.hpp"

namespace asbal::dem {
namespace {

// A bonded spring: the rest gap is the gap at which the pair was first in range (column "rest_gap"),
// the normal force kn·(rest gap − gap) (tension too), an incremental shear spring; "visits" counts
// the updates since the contact began.
class TwoColumnLaw : public ContactLaw {
 public:
  explicit TwoColumnLaw(int version = 1, bool one_column = false) : version_(version), one_(one_column) {}
  std::string name() const override { return "test-two-columns"; }
  std::vector<std::string> history_columns() const override {
    if (one_) return {"rest_gap"};
    return {"rest_gap", "visits"};
  }
  int history_version() const override { return version_; }
  ContactResult update(const ContactGeometry&, const PairConstants&, double, ContactState&) const override {
    return {};  // (the engine calls update_history: this law needs its columns)
  }
  ContactResult update_history(const ContactGeometry& g, const PairConstants& c, double dt, ContactState& s,
                               double* h) const override {
    if (h[1] == 0) h[0] = g.gap;  // a new contact
    h[1] += 1;
    return testing::bonded_spring(g, c, dt, s, h[0]);
  }

 private:
  int version_;
  bool one_;
};

ContactLawEntry entry(int version = 1, bool one_column = false) {
  return {"test-two-columns", [=] { return std::make_unique<TwoColumnLaw>(version, one_column); }};
}

// A loose packing compressed and sheared: pairs come into range, the list is rebuilt.
Engine sample() {
  static const Packing p = testing::dense_packing(200);
  Engine e = engine_from_packing(p, 2230);
  e.set_normal(1, 1, 2.5e5, {});
  e.set_shear(1, 1, 1.25e5, {});
  e.set_fraction(0.1);
  e.set_grid(-20, -20, -20, 30, 0, 0);  // 1/s
  e.set_contact_law("test-two-columns");
  return e;
}

constexpr long kCycles = 300;

TEST(LawHistory, TestLawColumnsSurviveListRebuilds) {
  const ScopedContactLaw row(entry());
  Engine e = sample();
  e.cycle(kCycles);
  ASSERT_GT(e.neighbour_stats().rebuilds, 2);
  const Contacts c = e.capture().c;
  ASSERT_EQ(c.history_names, (std::vector<std::string>{"rest_gap", "visits"}));
  ASSERT_EQ(c.history.size(), 2 * c.state.size());
  ASSERT_GT(c.size(), 100);
  double most = 0;
  for (int i = 0; i < c.size(); ++i) {
    const double visits = c.history[2 * i + 1];
    EXPECT_GE(visits, 1);
    EXPECT_LE(visits, kCycles);
    most = std::max(most, visits);
    // the force is the spring's from its own rest gap (the law's column, not the engine's)
    EXPECT_NEAR(c.fn[i], 2.5e5 * (c.history[2 * i] - c.gap[i]), 1e-9 * (1 + std::abs(c.fn[i])));
  }
  EXPECT_EQ(most, kCycles);  // contacts present from the first cycle kept their count through every rebuild
}

TEST(LawHistory, TestLawContinuesBitwiseThroughSaveAndRestart) {
  const ScopedContactLaw row(entry());
  Engine a = sample();
  a.cycle(kCycles / 2);
  const std::vector<std::uint8_t> saved = a.serialize();
  a.cycle(kCycles / 2);
  Engine b(1, 1, 1, 0, 0, 0);  // a fresh engine: the law comes by name from the registry
  b.deserialize(saved);
  b.cycle(kCycles / 2);
  EXPECT_TRUE(a.serialize() == b.serialize());
  const Contacts ca = a.capture().c, cb = b.capture().c;
  ASSERT_EQ(ca.history.size(), cb.history.size());
  EXPECT_TRUE(std::equal(ca.history.begin(), ca.history.end(), cb.history.begin()));
  EXPECT_GT(ca.size(), 0);
}

std::string message(const std::vector<std::uint8_t>& bytes) {
  Engine e(1, 1, 1, 0, 0, 0);
  try {
    e.deserialize(bytes);
  } catch (const std::exception& x) {
    return x.what();
  }
  return "";
}

TEST(LawHistory, StateOfAnotherHistoryIsRefusedNamingWhatDiffers) {
  std::vector<std::uint8_t> bytes;
  {
    const ScopedContactLaw row(entry());
    Engine e = sample();
    e.cycle(20);
    bytes = e.serialize();
  }
  {
    const ScopedContactLaw row(entry(2));  // the same law, a later history version
    const std::string m = message(bytes);
    EXPECT_NE(m.find("'test-two-columns' history version 1"), std::string::npos) << m;
    EXPECT_NE(m.find("is version 2"), std::string::npos) << m;
  }
  {
    const ScopedContactLaw row(entry(1, true));  // one column fewer
    const std::string m = message(bytes);
    EXPECT_NE(m.find("(rest_gap, visits)"), std::string::npos) << m;
    EXPECT_NE(m.find("columns (rest_gap)"), std::string::npos) << m;
  }
  for (const char* format : {"02", "03"}) {  // the formats before named columns and before bonds
    std::vector<std::uint8_t> old = bytes;
    std::memcpy(old.data(), (std::string("ASBDEM") + format).data(), 8);
    const std::string m = message(old);
    EXPECT_NE(m.find(std::string("format ") + format), std::string::npos) << m;
    EXPECT_NE(m.find("format 04"), std::string::npos) << m;
  }
}

TEST(LawHistory, RegistryRowsComeAndGo) {
  const std::size_t before = contact_law_names().size();
  {
    const ScopedContactLaw row(entry());
    EXPECT_EQ(contact_law_names().size(), before + 1);
    EXPECT_EQ(make_contact_law("test-two-columns")->history_columns().size(), 2u);
    EXPECT_THROW(add_contact_law(entry()), std::invalid_argument);  // a name is taken once
  }
  EXPECT_EQ(contact_law_names().size(), before);
  EXPECT_THROW(make_contact_law("test-two-columns"), std::invalid_argument);
  EXPECT_EQ(binder_element("asbal1995"), BinderIntegration::Asbal1995);
  EXPECT_EQ(binder_element_names(), (std::vector<std::string>{"exact", "asbal1995"}));
  EXPECT_THROW(binder_element("prony"), std::invalid_argument);
}

}  // namespace
}  // namespace asbal::dem
