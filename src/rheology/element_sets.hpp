// The dissertation's named parameter sets (docs/model.md §2; E in Pa, η in Pa·s):
//   Table 2.1 (strain-rate schedule, Figures 2.4–2.6): maxwell1..3, kelvin1..3, burgers1..3;
//   Table 2.3 (complex moduli, Figures 2.8–2.10):      maxwell, kelvin, burgers.
#pragma once

#include <string>
#include <vector>

#include "rheology/elements.hpp"

namespace asbal::rheology {

struct NamedSet {
  std::string name;         // e.g. "burgers2"
  std::string description;  // e.g. "Table 2.1 Burgers (2): E1=1e12 Pa, ..."
  Element element;
};

const std::vector<NamedSet>& table_2_1_sets();  // nine sets, in the table's order
const std::vector<NamedSet>& table_2_3_sets();  // three sets
// Either table's set by name; throws std::invalid_argument listing the names when unknown.
const NamedSet& element_set(const std::string& name);

}  // namespace asbal::rheology
