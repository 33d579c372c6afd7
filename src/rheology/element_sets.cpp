#include "rheology/element_sets.hpp"

#include <stdexcept>

#include <fmt/core.h>

namespace asbal::rheology {

const std::vector<NamedSet>& table_2_1_sets() {
  static const std::vector<NamedSet> sets = [] {
    std::vector<NamedSet> v;
    const double eta[] = {1e9, 1e10, 1e11};
    for (int i = 0; i < 3; ++i)
      v.push_back({fmt::format("maxwell{}", i + 1),
                   fmt::format("Table 2.1 Maxwell ({}): E=1e8 Pa, eta={:g} Pa.s", i + 1, eta[i]), Maxwell{1e8, eta[i]}});
    for (int i = 0; i < 3; ++i)
      v.push_back({fmt::format("kelvin{}", i + 1),
                   fmt::format("Table 2.1 Kelvin ({}): E=1e8 Pa, eta={:g} Pa.s", i + 1, eta[i]), Kelvin{1e8, eta[i]}});
    for (int i = 0; i < 3; ++i)
      v.push_back({fmt::format("burgers{}", i + 1),
                   fmt::format("Table 2.1 Burgers ({}): E1=1e12 Pa, eta1={:g} Pa.s, E2=1e8 Pa, eta2=1e8 Pa.s", i + 1, eta[i]),
                   Burgers{1e12, eta[i], 1e8, 1e8}});
    return v;
  }();
  return sets;
}

const std::vector<NamedSet>& table_2_3_sets() {
  static const std::vector<NamedSet> sets = {
      {"maxwell", "Table 2.3 Maxwell: E=1e9 Pa, eta=1e7 Pa.s", Maxwell{1e9, 1e7}},
      {"kelvin", "Table 2.3 Kelvin: E=1e8 Pa, eta=1e6 Pa.s", Kelvin{1e8, 1e6}},
      {"burgers", "Table 2.3 Burgers: E1=1e9 Pa, eta1=1e7 Pa.s, E2=1e5 Pa, eta2=1e5 Pa.s", Burgers{1e9, 1e7, 1e5, 1e5}},
  };
  return sets;
}

const NamedSet& element_set(const std::string& name) {
  std::string names;
  for (const auto* table : {&table_2_1_sets(), &table_2_3_sets()})
    for (const auto& s : *table) {
      if (s.name == name) return s;
      names += (names.empty() ? "" : ", ") + s.name;
    }
  throw std::invalid_argument(fmt::format("unknown element set '{}' (known: {})", name, names));
}

}  // namespace asbal::rheology
