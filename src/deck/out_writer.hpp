// NAME.out: the PRINT blocks (GRID, INFO, STRESS, BALLS, CONTACTS, CHIST, ENTRIES, MAP,
// PARTITIONS), PROBE results and, with LOG ON, the echoed commands.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "dem/engine.hpp"

namespace asbal::deck {

// WINDOW x1 x2 y1 y2 z1 z2: what PRINT lists about particles and contacts.
struct Window {
  std::array<double, 6> box{-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  bool contains(const dem::Vec3& x) const {
    return x.x() >= box[0] && x.x() <= box[1] && x.y() >= box[2] && x.y() <= box[3] &&
           x.z() >= box[4] && x.z() <= box[5];
  }
};

// One PRINT command's block; `items` are the canonical PRINT keywords (CONTACTS may be followed
// by ALL or GAP). `nbox` is START's box count (for ENTRIES).
std::string print_block(const dem::Engine& e, const std::vector<std::string>& items, const Window& w,
                        int nbox, const std::string& heading);

// The parts, for tests.
std::string print_grid(const dem::Measurement& m);
std::string print_info(const dem::Engine& e, const dem::Measurement& m);
std::string print_stress(const dem::Measurement& m);

}  // namespace asbal::deck
