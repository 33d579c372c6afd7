#include "deck/out_writer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

namespace asbal::deck {
namespace {

const char* type_name(dem::ContactType t) {
  switch (t) {
    case dem::ContactType::TypeI: return "I";
    case dem::ContactType::TypeII: return "II";
    default: return "-";
  }
}

std::string print_balls(const dem::Engine& e, const Window& w) {
  const auto& p = e.particles();
  std::string s = " BALLS\n";
  s += fmt::format("  {:>6} {:>3} {:>3} {:>9} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11} {:>11}\n", "addr",
                   "sz", "sf", "radius", "x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz");
  int listed = 0;
  for (int i = 0; i < p.size(); ++i) {
    if (!w.contains(p.pos[i])) continue;
    ++listed;
    s += fmt::format("  {:>6} {:>3} {:>3} {:>9.4g} {:>11.5g} {:>11.5g} {:>11.5g} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e} {:>11.4e}\n",
                     i + 1, p.size_type[i], p.surf_type[i], p.radius[i], p.pos[i].x(), p.pos[i].y(),
                     p.pos[i].z(), p.vel[i].x(), p.vel[i].y(), p.vel[i].z(), p.spin[i].x(), p.spin[i].y(),
                     p.spin[i].z());
  }
  s += fmt::format("  {} of {} particles listed\n", listed, p.size());
  return s;
}

std::string print_contacts(const dem::Engine& e, const Window& w, bool all, bool gap_only) {
  const auto& p = e.particles();
  std::string s = fmt::format(" CONTACTS{}\n", all ? " (all)" : gap_only ? " (gap)" : " (force-carrying)");
  if (gap_only)
    s += fmt::format("  {:>6} {:>6} {:>12} {:>12}\n", "a", "b", "gap L", "fn");
  else
    s += fmt::format("  {:>6} {:>6} {:>4} {:>3} {:>12} {:>12} {:>12} {:>8} {:>8} {:>8}\n", "a", "b", "type",
                     "sl", "gap L", "fn", "|fs|", "nx", "ny", "nz");
  int listed = 0;
  for (const auto& c : e.contacts()) {
    bool carries = c.fn != 0 || c.fs.squaredNorm() != 0;
    if (!all && !carries) continue;
    if (!w.contains(p.pos[c.a])) continue;
    ++listed;
    if (gap_only)
      s += fmt::format("  {:>6} {:>6} {:>12.4e} {:>12.4e}\n", c.a + 1, c.b + 1, c.gap, c.fn);
    else
      s += fmt::format("  {:>6} {:>6} {:>4} {:>3} {:>12.4e} {:>12.4e} {:>12.4e} {:>8.4f} {:>8.4f} {:>8.4f}\n", c.a + 1,
                       c.b + 1, type_name(c.type), c.sliding ? "S" : "", c.gap, c.fn, c.fs.norm(), c.normal.x(),
                       c.normal.y(), c.normal.z());
  }
  s += fmt::format("  {} of {} contacts listed\n", listed, e.contact_count());
  return s;
}

// Contact histogram: orientation of force-carrying contact normals, angle from the z axis.
std::string print_chist(const dem::Engine& e) {
  std::array<int, 9> bins{};
  int n = 0;
  for (const auto& c : e.contacts()) {
    if (c.fn == 0 && c.fs.squaredNorm() == 0) continue;
    double ang = std::acos(std::min(1.0, std::abs(c.normal.z()))) * 180 / std::numbers::pi;
    bins[static_cast<std::size_t>(std::min(8.0, std::floor(ang / 10)))]++;
    ++n;
  }
  std::string s = " CHIST  force-carrying contact normals by angle from the z axis\n";
  for (std::size_t k = 0; k < bins.size(); ++k)
    s += fmt::format("  {:>2}-{:>2} deg {:>6}  {}\n", 10 * k, 10 * k + 10, bins[k],
                     std::string(n ? static_cast<std::size_t>(50.0 * bins[k] / n) : 0, '*'));
  return s;
}

// ENTRIES: particles per box of an nbox grid over the cell (the engine's own cell list is internal).
std::string print_entries(const dem::Engine& e, int nbox) {
  const auto& p = e.particles();
  dem::Vec3 L = e.cell();
  int nb = std::max(1, static_cast<int>(std::lround(std::cbrt(std::max(1, nbox)))));
  std::vector<int> count(static_cast<std::size_t>(nb * nb * nb), 0);
  for (int i = 0; i < p.size(); ++i) {
    int ix[3];
    for (int d = 0; d < 3; ++d)
      ix[d] = std::clamp(static_cast<int>(std::floor(p.pos[i][d] / L[d] * nb)), 0, nb - 1);
    count[static_cast<std::size_t>((ix[2] * nb + ix[1]) * nb + ix[0])]++;
  }
  std::string s = fmt::format(" ENTRIES  particle centres per box, {0}x{0}x{0} boxes\n", nb);
  for (int k = 0; k < nb; ++k) {
    s += fmt::format("  z box {}:\n", k + 1);
    for (int j = nb - 1; j >= 0; --j) {
      s += "   ";
      for (int i = 0; i < nb; ++i) s += fmt::format("{:>4}", count[static_cast<std::size_t>((k * nb + j) * nb + i)]);
      s += "\n";
    }
  }
  return s;
}

std::string print_map(const dem::Engine& e) {
  return fmt::format(" MAP\n  particles {} of capacity {}\n  contacts  {}\n  state     {} bytes serialized\n",
                     e.particle_count(), e.capacity(), e.contact_count(), e.serialize().size());
}

// PARTITIONS: the stress tensor split by contact type, sigma_ij = -(1/V) sum F_i (Ra+Rb) n_j.
std::string print_partitions(const dem::Engine& e) {
  const auto& p = e.particles();
  dem::Vec3 L = e.cell();
  double V = L.x() * L.y() * L.z();
  Eigen::Matrix3d s1 = Eigen::Matrix3d::Zero(), s2 = Eigen::Matrix3d::Zero();
  for (const auto& c : e.contacts()) {
    Eigen::Matrix3d t = -(c.force_on_b * c.normal.transpose()) * (p.radius[c.a] + p.radius[c.b]) / V;
    (c.type == dem::ContactType::TypeI ? s1 : s2) += t;
  }
  auto row = [](const char* name, const Eigen::Matrix3d& m) {
    return fmt::format("  {:<18} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e} {:>12.5e}\n", name, m(0, 0),
                       m(1, 1), m(2, 2), 0.5 * (m(0, 1) + m(1, 0)), 0.5 * (m(1, 2) + m(2, 1)),
                       0.5 * (m(2, 0) + m(0, 2)));
  };
  std::string s = " PARTITIONS  stress by contact type (branch (Ra+Rb)n)\n";
  s += fmt::format("  {:<18} {:>12} {:>12} {:>12} {:>12} {:>12} {:>12}\n", "", "s11", "s22", "s33", "s12", "s23", "s31");
  s += row("Type I (dry)", s1) + row("Type II (asphalt)", s2) + row("total", s1 + s2);
  return s;
}

}  // namespace

std::string print_grid(const dem::Measurement& m) {
  return fmt::format(
      " GRID\n  cell          lx {:>12.6g}  ly {:>12.6g}  lz {:>12.6g}   shear step {:.6g}\n"
      "  strain rate  ed11 {:>12.5e} ed22 {:>12.5e} ed33 {:>12.5e}   ed12 {:.5e}\n"
      "  strain        e11 {:>12.5e}  e22 {:>12.5e}  e33 {:>12.5e}\n"
      "  volumetric strain {:.5e}   deviatoric strain (2/3)(e33-e11) {:.5e}\n",
      m.lx, m.ly, m.lz, m.shear_step, m.ed11, m.ed22, m.ed33, m.ed12, m.e11, m.e22, m.e33, m.ev, m.ed);
}

std::string print_info(const dem::Engine& e, const dem::Measurement& m) {
  return fmt::format(
      " INFO\n  cycle {}   time {:.6g} s   time step {:.5g} s\n"
      "  particles {}   contacts {} (force-carrying {}: Type I {}, Type II {}; sliding {})\n"
      "  coordination number {:.4f}   sliding fraction {:.4f}   VMA {:.4f}\n"
      "  kinetic energy {:.5e}   max relative displacement {:.5g}   max rotation {:.5g} deg\n"
      "  max overlap / radius {:.4g}\n",
      m.cycle, m.time, m.dt, e.particle_count(), m.n_contacts, m.n_force, m.n_type1, m.n_type2, m.n_sliding,
      m.coord, m.sliding_fraction, m.vma, m.kinetic_energy, m.max_rel_disp, m.max_rotation_deg,
      m.max_overlap_ratio);
}

std::string print_stress(const dem::Measurement& m) {
  return fmt::format(
      " STRESS (tension positive)\n"
      "  s11 {:>12.5e}  s12 {:>12.5e}  s31 {:>12.5e}\n"
      "  s12 {:>12.5e}  s22 {:>12.5e}  s23 {:>12.5e}\n"
      "  s31 {:>12.5e}  s23 {:>12.5e}  s33 {:>12.5e}\n"
      "  S0 {:.5e}   S1MS2 {:.5e}   deviatoric stress q {:.5e}\n"
      "  principal {:.5e} {:.5e} {:.5e}\n",
      m.s11, m.s12, m.s31, m.s12, m.s22, m.s23, m.s31, m.s23, m.s33, m.s0, m.s1ms2, m.q, m.sp1, m.sp2, m.sp3);
}

std::string print_block(const dem::Engine& e, const std::vector<std::string>& items, const Window& w,
                        int nbox, const std::string& heading) {
  dem::Measurement m = e.measure();
  std::string s = fmt::format("\n ===== {} =====\n", heading);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::string& it = items[i];
    if (it == "GRID") s += print_grid(m);
    else if (it == "INFO") s += print_info(e, m);
    else if (it == "STRESS") s += print_stress(m);
    else if (it == "BALLS") s += print_balls(e, w);
    else if (it == "CONTACTS") {
      std::string opt = i + 1 < items.size() ? items[i + 1] : "";
      s += print_contacts(e, w, opt == "ALL", opt == "GAP");
    } else if (it == "CHIST") s += print_chist(e);
    else if (it == "ENTRIES") s += print_entries(e, nbox);
    else if (it == "MAP") s += print_map(e);
    else if (it == "PARTITIONS") s += print_partitions(e);
  }
  return s;
}

}  // namespace asbal::deck
