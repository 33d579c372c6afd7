#include "freq/dofs.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::freq {

namespace {
// Components of the contact graph; a component spans the cell when some loop of branch vectors closes
// on a lattice vector other than zero (found as a particle reached at two different unwrapped places).
struct Components {
  std::vector<int> of;        // component of each particle, −1: rattler
  std::vector<bool> spans;
  std::vector<int> directions;  // independent lattice vectors its loops close on (3: it spans the cell in 3-D)
  std::vector<int> size;
  std::vector<int> order;     // the particles breadth-first (neighbours near in the numbering: cache locality)
};

Components components(int particles, const std::vector<Edge>& edges) {
  const auto np = static_cast<std::size_t>(particles);
  std::vector<std::vector<std::pair<int, dem::Vec3>>> adj(np);
  double tol = 0;
  for (const auto& e : edges) {
    adj[static_cast<std::size_t>(e.a)].push_back({e.b, e.branch});
    adj[static_cast<std::size_t>(e.b)].push_back({e.a, -e.branch});
    tol = std::max(tol, e.branch.norm());
  }
  tol *= 1e-6;
  Components out;
  out.of.assign(np, -1);
  std::vector<dem::Vec3> pos(np, dem::Vec3::Zero());
  for (int s = 0; s < particles; ++s) {
    if (out.of[static_cast<std::size_t>(s)] >= 0 || adj[static_cast<std::size_t>(s)].empty()) continue;
    const int id = static_cast<int>(out.spans.size());
    out.spans.push_back(false), out.size.push_back(0);
    std::vector<dem::Vec3> lattice;  // orthonormal, up to 3
    const std::size_t first = out.order.size();
    out.order.push_back(s);
    out.of[static_cast<std::size_t>(s)] = id;
    for (std::size_t head = first; head < out.order.size(); ++head) {
      const int i = out.order[head];
      ++out.size.back();
      for (const auto& [j, d] : adj[static_cast<std::size_t>(i)]) {
        const dem::Vec3 p = pos[static_cast<std::size_t>(i)] + d;
        if (out.of[static_cast<std::size_t>(j)] < 0) {
          out.of[static_cast<std::size_t>(j)] = id, pos[static_cast<std::size_t>(j)] = p;
          out.order.push_back(j);
        } else if (dem::Vec3 v = pos[static_cast<std::size_t>(j)] - p; v.norm() > tol) {
          out.spans.back() = true;
          const double len = v.norm();
          for (const auto& e : lattice) v -= v.dot(e) * e;
          if (lattice.size() < 3 && v.norm() > 1e-6 * len) lattice.push_back(v.normalized());
        }
      }
    }
    out.directions.push_back(static_cast<int>(lattice.size()));
  }
  return out;
}
}  // namespace

Dofs number_dofs(int particles, const std::vector<Edge>& edges, std::size_t contacts) {
  const Components comp = components(particles, edges);
  if (comp.spans.empty())
    throw std::runtime_error(fmt::format("linear response: none of the {} contacts carries stiffness (the specimen has "
                                         "lost its contacts; all {} particles float)", contacts, particles));
  if (std::none_of(comp.spans.begin(), comp.spans.end(), [](bool s) { return s; })) {
    const int largest = *std::max_element(comp.size.begin(), comp.size.end());
    throw std::runtime_error(fmt::format(
        "linear response: the contact network does not span the cell ({} clusters, the largest of {} of {} particles): "
        "it has no stiffness against a macroscopic strain", comp.spans.size(), largest, particles));
  }
  const int dims = *std::max_element(comp.directions.begin(), comp.directions.end());
  if (dims < 3)
    throw std::runtime_error(fmt::format(
        "linear response: the contact network spans the cell in {} direction{} only (a slab or a column of particles, "
        "cut by a plane without contacts): it has no stiffness against a strain across the cut", dims, dims == 1 ? "" : "s"));
  Dofs d;
  const auto np = static_cast<std::size_t>(particles);
  d.trans.assign(np, -1), d.rot.assign(np, -1);
  std::vector<bool> pinned(comp.spans.size(), false);
  for (std::size_t k = 0; k < comp.spans.size(); ++k) d.held_clusters += comp.spans[k] ? 0 : 1;
  d.rattlers = particles - static_cast<int>(comp.order.size());
  for (const int p : comp.order) {
    const auto i = static_cast<std::size_t>(p);
    const int c = comp.of[i];
    if (!comp.spans[static_cast<std::size_t>(c)]) {
      ++d.held;
      continue;
    }
    if (pinned[static_cast<std::size_t>(c)]) d.trans[i] = d.n, d.n += 3;
    pinned[static_cast<std::size_t>(c)] = true;
    d.rot[i] = d.n;
    d.n += 3;
  }
  return d;
}

}  // namespace asbal::freq
