#include "freq/coarse_space.hpp"

#include <numeric>

namespace asbal::freq {

namespace {
using Adjacency = std::vector<std::vector<std::pair<int, dem::Vec3>>>;
std::size_t at(int i) { return static_cast<std::size_t>(i); }
int root(std::vector<int>& up, int i) {
  while (up[at(i)] != i) i = up[at(i)] = up[at(up[at(i)])];
  return i;
}

// Aggregates grown breadth-first from the lowest unassigned sphere, a Type I cluster at a time.
std::vector<int> grow(const Dofs& d, const Adjacency& adj, std::vector<int>& up, int target, std::vector<int>& count) {
  const std::size_t np = d.rot.size();
  std::vector<std::vector<int>> members(np);
  for (std::size_t i = 0; i < np; ++i)
    if (d.rot[i] >= 0) members[at(root(up, static_cast<int>(i)))].push_back(static_cast<int>(i));
  std::vector<int> agg(np, -1), queue;
  for (std::size_t s = 0; s < np; ++s) {
    if (d.rot[s] < 0 || agg[s] >= 0) continue;
    const int id = static_cast<int>(count.size());
    count.push_back(0);
    queue.clear();
    auto take = [&](int i) {
      for (int j : members[at(root(up, i))]) agg[at(j)] = id, ++count.back(), queue.push_back(j);
    };
    take(static_cast<int>(s));
    for (std::size_t head = 0; head < queue.size() && count.back() < target; ++head)
      for (const auto& [j, branch] : adj[at(queue[head])])
        if (agg[at(j)] < 0 && count.back() < target) take(j);
  }
  return agg;
}

// Aggregates below a third of the target join their largest neighbour; labels made consecutive.
int merge_small(const Adjacency& adj, int target, std::vector<int>& count, std::vector<int>& agg) {
  const std::size_t na = count.size();
  std::vector<int> into(na);
  std::iota(into.begin(), into.end(), 0);
  auto find = [&](int a) {
    while (into[at(a)] != a) a = into[at(a)];
    return a;
  };
  std::vector<std::vector<int>> list(na);
  for (std::size_t i = 0; i < agg.size(); ++i)
    if (agg[i] >= 0) list[at(agg[i])].push_back(static_cast<int>(i));
  for (std::size_t a = 0; a < na; ++a) {
    if (3 * count[a] >= target) continue;
    int best = -1;
    for (int i : list[a])
      for (const auto& [j, branch] : adj[at(i)]) {
        const int b = find(agg[at(j)]);
        if (b != static_cast<int>(a) && (best < 0 || count[at(b)] > count[at(best)] || (count[at(b)] == count[at(best)] && b < best)))
          best = b;
      }
    if (best >= 0) into[a] = best, count[at(best)] += count[a], count[a] = 0;
  }
  std::vector<int> label(na, -1);
  int n = 0;
  for (std::size_t a = 0; a < na; ++a)
    if (find(static_cast<int>(a)) == static_cast<int>(a)) label[a] = n++;
  for (auto& g : agg)
    if (g >= 0) g = label[at(find(g))];
  return n;
}
}  // namespace

CoarseSpace rigid_aggregates(const Dofs& d, const std::vector<Edge>& edges, const std::vector<char>& stiff, int target) {
  const std::size_t np = d.rot.size();
  Adjacency adj(np);
  std::vector<int> up(np);
  std::iota(up.begin(), up.end(), 0);
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const Edge& e = edges[k];
    if (d.rot[at(e.a)] < 0 || d.rot[at(e.b)] < 0 || e.a == e.b) continue;
    adj[at(e.a)].push_back({e.b, e.branch});
    adj[at(e.b)].push_back({e.a, -e.branch});
    if (stiff[k]) {
      const int ra = root(up, e.a), rb = root(up, e.b);
      up[at(std::max(ra, rb))] = std::min(ra, rb);
    }
  }
  std::vector<int> count;
  std::vector<int> agg = grow(d, adj, up, target, count);
  CoarseSpace out;
  out.aggregates = merge_small(adj, target, count, agg);
  // the centres unwrapped along the branches within each aggregate, and the aggregate's mean
  std::vector<dem::Vec3> pos(np, dem::Vec3::Zero()), centre(at(out.aggregates), dem::Vec3::Zero());
  std::vector<int> members(at(out.aggregates), 0), stack;
  std::vector<char> seen(np, 0);
  for (std::size_t s = 0; s < np; ++s) {
    if (agg[s] < 0 || seen[s]) continue;
    seen[s] = 1, stack.assign(1, static_cast<int>(s));
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      centre[at(agg[at(i)])] += pos[at(i)], ++members[at(agg[at(i)])];
      for (const auto& [j, branch] : adj[at(i)])
        if (!seen[at(j)] && agg[at(j)] == agg[at(i)]) seen[at(j)] = 1, pos[at(j)] = pos[at(i)] + branch, stack.push_back(j);
    }
  }
  for (int a = 0; a < out.aggregates; ++a) centre[at(a)] /= members[at(a)];
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t i = 0; i < np; ++i) {
    if (agg[i] < 0) continue;
    const int c = 6 * agg[i];
    const dem::Vec3 r = pos[i] - centre[at(agg[i])];
    if (const int u = d.trans[i]; u >= 0) {  // u = t + θ × r
      for (int j = 0; j < 3; ++j) t.emplace_back(u + j, c + j, 1.0);
      t.emplace_back(u, c + 4, r.z()), t.emplace_back(u, c + 5, -r.y());
      t.emplace_back(u + 1, c + 5, r.x()), t.emplace_back(u + 1, c + 3, -r.z());
      t.emplace_back(u + 2, c + 3, r.y()), t.emplace_back(u + 2, c + 4, -r.x());
    }
    for (int j = 0; j < 3; ++j) t.emplace_back(d.rot[i] + j, c + 3 + j, 1.0);
  }
  // columns no unknown moves (the translation of an aggregate of one sphere whose translation is fixed)
  std::vector<int> col(at(6 * out.aggregates), -1);
  for (const auto& e : t)
    if (e.value() != 0) col[at(e.col())] = 0;
  int m = 0;
  for (auto& c : col)
    if (c == 0) c = m++;
  std::vector<Eigen::Triplet<double>> kept;
  for (const auto& e : t)
    if (e.value() != 0) kept.emplace_back(e.row(), col[at(e.col())], e.value());
  out.P.resize(d.n, m);
  out.P.setFromTriplets(kept.begin(), kept.end());
  out.of = std::move(agg);
  return out;
}

}  // namespace asbal::freq
