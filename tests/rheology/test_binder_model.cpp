// The binder model file: a round trip to the bit, the shift of every time, and the errors it names by line.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "rheology/binder_model.hpp"

using namespace asbal::rheology;

namespace {
BinderModel sample() {
  BinderModel m;
  m.reference_C = 25;
  m.prony.terms = {{1e8, 1e-2}, {3e7, 1.0}, {2e5, 1e3}};
  m.shift.kind = ShiftKind::wlf;
  m.shift.Td_C = 25, m.shift.C1 = 15, m.shift.C2 = 120;
  m.source = "test";
  return m;
}
std::string replaced(std::string s, const std::string& a, const std::string& b) {
  const auto at = s.find(a);
  EXPECT_NE(at, std::string::npos) << a;
  return s.replace(at, a.size(), b);
}
}  // namespace

TEST(BinderModel, RoundTripsToTheBitAndShiftsEveryTime) {
  const auto m = sample();
  const auto back = parse_binder_model(binder_model_json(m), "t.json");
  ASSERT_EQ(back.prony.terms.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.prony.terms[i].strength_Pa, m.prony.terms[i].strength_Pa);
    EXPECT_EQ(back.prony.terms[i].time_s, m.prony.terms[i].time_s);
  }
  // At T the series equals the reference series at ω·a(T): E*(ω, T) = E*(ω a, Tref).
  const double a = std::pow(10.0, -15.0 * (40 - 25) / (120 + 40 - 25));
  for (double w : {1e-3, 1.0, 1e3}) {
    const auto e = back.complex_modulus(w, 40.0), r = m.prony.complex_modulus(w * a);
    EXPECT_NEAR(std::abs(e - r) / std::abs(r), 0.0, 1e-13) << w;
  }
}

TEST(BinderModel, BadFilesNameTheLineAndWhatWasExpected) {
  const auto text = binder_model_json(sample());
  auto msg = [](const std::string& t) {
    try {
      (void)parse_binder_model(t, "b.json");
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // The second term's strength negative: its own line.
  const auto neg = replaced(text, "30000000.0", "-3e7");
  int line = 1;
  for (std::size_t i = 0; i < neg.find("-3e7"); ++i) line += neg[i] == '\n';
  EXPECT_EQ(msg(neg), "b.json:" + std::to_string(line) + ": /prony/1/E_Pa: expected a positive number, got -30000000");
  EXPECT_NE(msg(replaced(text, "\"wlf\"", "\"vft\"")).find("unknown shift law 'vft'"), std::string::npos);
  EXPECT_NE(msg(replaced(text, "\"C2_C\": 120.0", "\"C2_C\": 0")).find("/shift/C2_C: expected a positive number"),
            std::string::npos);
  EXPECT_NE(msg("{\"format\": \"asbal-binder\",").find("b.json:1: not valid JSON"), std::string::npos);
  std::string many = "{\"format\":\"asbal-binder\",\"version\":1,\"kind\":\"prony\",\"reference_C\":25,\"prony\":[";
  for (int i = 0; i <= kMaxPronyTerms; ++i) many += std::string(i ? "," : "") + "{\"E_Pa\":1,\"tau_s\":1}";
  many += "],\"shift\":{\"law\":\"wlf\",\"Td_C\":25,\"C1\":1,\"C2_C\":50}}";
  EXPECT_NE(msg(many).find("65 terms exceed the limit of 64"), std::string::npos) << msg(many);
}
