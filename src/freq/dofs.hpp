// The unknowns of a contact network's linear response: 3 translations and 3 rotations of the
// fluctuating motion per sphere of a cluster that spans the cell, less one sphere's translation per
// such cluster (the rigid translation of the periodic network, which carries no stress). Spheres
// without a contact with stiffness (rattlers) are left out; clusters that do not span the cell are
// held still (they carry no stress). Index −1: not an unknown.
#pragma once

#include <cstddef>
#include <vector>

#include "dem/vec3.hpp"

namespace asbal::freq {

struct Edge {
  int a = 0, b = 0;
  dem::Vec3 branch = dem::Vec3::Zero();  // centre of b's image − centre of a
};

struct Dofs {
  std::vector<int> trans, rot;  // first index of each sphere's translation and rotation, or −1
  int n = 0;                    // unknowns
  int rattlers = 0, held = 0;   // spheres left out, spheres of clusters held still
  int held_clusters = 0;
};

// Throws std::runtime_error naming what is wrong when no edge is given (`contacts`: how many contacts
// the network had), when no cluster spans the cell (the specimen has lost its skeleton), or when none
// spans it in all three directions (a plane without contacts cuts it). The spheres are numbered
// breadth-first over the contacts (neighbours near in the numbering: the products' cache locality).
Dofs number_dofs(int particles, const std::vector<Edge>& edges, std::size_t contacts);

}  // namespace asbal::freq
