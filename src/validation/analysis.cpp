#include "validation/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include <fmt/core.h>

namespace asbal::validation {

std::size_t Curve::index_at(long c) const {
  for (std::size_t k = 0; k < cycle.size(); ++k)
    if (static_cast<long>(cycle[k]) == c) return k;
  throw std::runtime_error(fmt::format("no row at cycle {}", c));
}

Curve test_curve(const deck::Series& s, long start, const std::string& source) {
  const auto& cyc = s.at("cycle", source);
  const auto &ed = s.at("ed", source), &e33 = s.at("e33", source), &ev = s.at("ev", source);
  const auto &q = s.at("q", source), &s11 = s.at("s11", source), &s22 = s.at("s22", source), &s33 = s.at("s33", source);
  const auto &vma = s.at("vma", source), &coord = s.at("coord", source), &t1 = s.at("n_type1", source),
             &t2 = s.at("n_type2", source), &sl = s.at("sliding", source), &disp = s.at("max_disp", source),
             &rot = s.at("max_rot", source);
  std::map<long, std::size_t> row;  // last row of each cycle
  for (std::size_t k = 0; k < cyc.size(); ++k)
    if (static_cast<long>(cyc[k]) >= start) row[static_cast<long>(cyc[k])] = k;
  if (row.empty() || row.begin()->first != start)
    throw std::runtime_error(fmt::format("{}: no row at cycle {} (the start of the test)", source, start));
  const std::size_t k0 = row.begin()->second;
  Curve c;
  for (const auto& [cy, k] : row) {
    c.cycle.push_back(static_cast<double>(cy));
    c.dev_strain_pct.push_back(std::abs(ed[k] - ed[k0]) * 100);
    c.axial_strain_pct.push_back(std::abs(e33[k] - e33[k0]) * 100);
    c.vol_strain_pct.push_back((ev[k] - ev[k0]) * 100);
    c.q_kPa.push_back(q[k] / 1000);
    c.sz_kPa.push_back(-s33[k] / 1000);
    c.lateral_kPa.push_back(-(s11[k] + s22[k]) / 2000);
    c.vma.push_back(vma[k]);
    c.coord.push_back(coord[k]);
    c.type1.push_back(t1[k]);
    c.type2.push_back(t2[k]);
    c.sliding.push_back(sl[k]);
    c.disp_mm.push_back(disp[k]);
    c.rot_deg.push_back(rot[k]);
  }
  return c;
}

Curve slice(const Curve& c, long start, long end) {
  return keep_rows(c, [=](long cy) { return cy >= start && (end < 0 || cy <= end); });
}

Curve keep_rows(const Curve& c, const std::function<bool(long cycle)>& keep) {
  Curve o;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!keep(static_cast<long>(c.cycle[k]))) continue;
    o.cycle.push_back(c.cycle[k]);
    o.dev_strain_pct.push_back(c.dev_strain_pct[k]);
    o.axial_strain_pct.push_back(c.axial_strain_pct[k]);
    o.vol_strain_pct.push_back(c.vol_strain_pct[k]);
    o.q_kPa.push_back(c.q_kPa[k]);
    o.sz_kPa.push_back(c.sz_kPa[k]);
    o.lateral_kPa.push_back(c.lateral_kPa[k]);
    o.vma.push_back(c.vma[k]);
    o.coord.push_back(c.coord[k]);
    o.type1.push_back(c.type1[k]);
    o.type2.push_back(c.type2[k]);
    o.sliding.push_back(c.sliding[k]);
    o.disp_mm.push_back(c.disp_mm[k]);
    o.rot_deg.push_back(c.rot_deg[k]);
  }
  return o;
}

Peak peak_of(const Curve& c, const std::vector<double>& y, const std::vector<double>& x) {
  if (y.empty()) throw std::runtime_error("peak of an empty curve");
  const auto it = std::max_element(y.begin(), y.end());
  const auto k = static_cast<std::size_t>(it - y.begin());
  return {*it, x[k], static_cast<long>(c.cycle[k])};
}

double initial_slope(const std::vector<double>& x, const std::vector<double>& y, double x_max) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k] > x_max) break;
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
    ++n;
  }
  const double d = n * sxx - sx * sx;
  if (n < 2 || d == 0) return std::numeric_limits<double>::quiet_NaN();
  return (n * sxy - sx * sy) / d;
}

Stat stat_of(const std::vector<double>& v) {
  Stat s;
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  for (double x : v) s.mean += x;
  s.n = static_cast<int>(v.size());
  s.mean /= s.n;
  return s;
}

Curve mean_curve(const std::vector<const Curve*>& curves) {
  Curve m;
  if (curves.empty()) return m;
  const Curve& first = *curves.front();
  for (std::size_t k = 0; k < first.size(); ++k) {
    const long cy = static_cast<long>(first.cycle[k]);
    std::vector<std::size_t> idx;
    for (const Curve* c : curves) {
      std::size_t j = 0;
      while (j < c->size() && static_cast<long>(c->cycle[j]) != cy) ++j;
      if (j == c->size()) break;
      idx.push_back(j);
    }
    if (idx.size() != curves.size()) continue;
    auto avg = [&](auto member) {
      double s = 0;
      for (std::size_t i = 0; i < curves.size(); ++i) s += ((*curves[i]).*member)[idx[i]];
      return s / static_cast<double>(curves.size());
    };
    m.cycle.push_back(first.cycle[k]);
    m.dev_strain_pct.push_back(avg(&Curve::dev_strain_pct));
    m.axial_strain_pct.push_back(avg(&Curve::axial_strain_pct));
    m.vol_strain_pct.push_back(avg(&Curve::vol_strain_pct));
    m.q_kPa.push_back(avg(&Curve::q_kPa));
    m.sz_kPa.push_back(avg(&Curve::sz_kPa));
    m.lateral_kPa.push_back(avg(&Curve::lateral_kPa));
    m.vma.push_back(avg(&Curve::vma));
    m.coord.push_back(avg(&Curve::coord));
    m.type1.push_back(avg(&Curve::type1));
    m.type2.push_back(avg(&Curve::type2));
    m.sliding.push_back(avg(&Curve::sliding));
    m.disp_mm.push_back(avg(&Curve::disp_mm));
    m.rot_deg.push_back(avg(&Curve::rot_deg));
  }
  return m;
}

}  // namespace asbal::validation
