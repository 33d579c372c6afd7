#include "dem/packing.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace asbal::dem {

namespace {

void write_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw std::runtime_error(fmt::format("{}: cannot write", path));
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.flush();
    if (!f) {
      std::remove(tmp.c_str());
      throw std::runtime_error(fmt::format("{}: write failed", path));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(fmt::format("{}: cannot rename from {}: {}", path, tmp, ec.message()));
}

std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(fmt::format("{}: cannot open", path));
  std::vector<std::string> lines;
  for (std::string l; std::getline(f, l);) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    lines.push_back(std::move(l));
  }
  return lines;
}

// Whitespace- or comma-separated numbers of a line; throws naming file and line (1-based) otherwise.
std::vector<double> numbers(const std::string& line, const std::string& path, std::size_t lineno, const char* what) {
  std::vector<double> v;
  const char* p = line.data();
  const char* end = p + line.size();
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == ',')) ++p;
    if (p == end || *p == '#') break;
    double x = 0;
    const auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc{})
      throw std::runtime_error(fmt::format("{}:{}: expected {}, got '{}'", path, lineno, what, line));
    v.push_back(x);
    p = r.ptr;
  }
  return v;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace

double Packing::solid_fraction() const {
  double vs = 0;
  for (double r : radius) vs += (4.0 / 3.0) * M_PI * r * r * r;
  return vs / (cell.x() * cell.y() * cell.z());
}

Packing build_packing(const PackingProtocol& q, const PackingProgress& progress) {
  if (q.n < 2) throw std::invalid_argument("packing: needs at least 2 spheres");
  if (!(q.gas_fraction > 0 && q.gas_fraction < q.fraction && q.fraction < 0.74))
    throw std::invalid_argument(fmt::format("packing: expected 0 < gas fraction {} < fraction {} < 0.74",
                                            q.gas_fraction, q.fraction));
  if (q.compaction_cycles < 1 || q.relaxation_cycles < 0)
    throw std::invalid_argument("packing: needs at least one compaction cycle");
  const double vs = q.n * (4.0 / 3.0) * M_PI * q.radius * q.radius * q.radius;
  const double L = std::cbrt(vs / q.gas_fraction);
  Engine e(L, L, L, 0, q.n, q.seed);
  e.set_threads(q.threads);
  e.set_radius(1, q.radius);
  e.set_density(1, q.density);
  e.generate(q.n, 1, 1);
  e.set_normal(1, 1, q.kn, {});
  e.set_shear(1, 1, q.ks, {});
  e.set_friction(1, 1, q.friction, 0);
  e.set_fraction(q.time_fraction);
  e.set_damping(q.damp_frac, q.damp_freq, true, false);
  // The edges follow L ← L(1 + ė Δt) each cycle: the rate that ends exactly at the target fraction.
  const double dt = e.time_step();
  const double shrink = std::cbrt(q.gas_fraction / q.fraction);
  const double rate = std::expm1(std::log(shrink) / static_cast<double>(q.compaction_cycles)) / dt;
  auto report = [&](const char* stage) {
    return [&progress, stage](const Measurement& m) {
      if (progress) progress(stage, m);
    };
  };
  const long every_c = std::max(1L, q.compaction_cycles / 10);
  e.set_grid(rate, rate, rate, 0, 0, 0);
  e.cycle(q.compaction_cycles, {}, report("compaction"), every_c);
  e.set_grid(0, 0, 0, 0, 0, 0);
  if (q.relaxation_cycles > 0)
    e.cycle(q.relaxation_cycles, {}, report("relaxation"), std::max(1L, q.relaxation_cycles / 5));
  Packing p = packing_of(e);
  sort_spatially(p, 2 * q.radius);
  return p;
}

void sort_spatially(Packing& p, double box) {
  std::array<int, 3> n{};
  for (int k = 0; k < 3; ++k) n[k] = std::max(1, static_cast<int>(p.cell[k] / box));
  auto key = [&](const Vec3& x) {
    long id = 0;
    for (int k = 2; k >= 0; --k) id = id * n[k] + std::clamp(static_cast<int>(x[k] / p.cell[k] * n[k]), 0, n[k] - 1);
    return id;
  };
  std::vector<std::pair<long, int>> order(p.pos.size());
  for (int i = 0; i < p.size(); ++i) order[i] = {key(p.pos[i]), i};
  std::stable_sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  Packing q;
  q.cell = p.cell;
  q.pos.reserve(p.pos.size());
  q.radius.reserve(p.radius.size());
  for (const auto& [k, i] : order) {
    q.pos.push_back(p.pos[i]);
    q.radius.push_back(p.radius[i]);
  }
  p = std::move(q);
}

Packing tile_packing(const Packing& p, int k) {
  if (k < 1) throw std::invalid_argument("tile_packing: k must be positive");
  Packing t;
  t.cell = p.cell * k;
  t.pos.reserve(static_cast<std::size_t>(p.size()) * k * k * k);
  for (int cz = 0; cz < k; ++cz)
    for (int cy = 0; cy < k; ++cy)
      for (int cx = 0; cx < k; ++cx)
        for (int i = 0; i < p.size(); ++i) {
          t.pos.push_back(p.pos[i] + Vec3(cx * p.cell.x(), cy * p.cell.y(), cz * p.cell.z()));
          t.radius.push_back(p.radius[i]);
        }
  return t;
}

Packing packing_of(const Engine& e) {
  Packing p;
  p.cell = e.cell();
  p.pos.assign(e.particles().pos.begin(), e.particles().pos.end());
  p.radius.assign(e.particles().radius.begin(), e.particles().radius.end());
  return p;
}

Engine engine_from_packing(const Packing& p, double density, std::uint64_t seed) {
  if (p.size() == 0) throw std::invalid_argument("packing: no spheres to load");
  std::vector<double> sizes = p.radius;
  std::sort(sizes.begin(), sizes.end(), std::greater<>());
  sizes.erase(std::unique(sizes.begin(), sizes.end()), sizes.end());
  if (sizes.size() > static_cast<std::size_t>(kTypes))
    throw std::invalid_argument(fmt::format("packing: {} distinct radii, at most {} size types", sizes.size(), kTypes));
  Engine e(p.cell.x(), p.cell.y(), p.cell.z(), 0, p.size(), seed);
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    e.set_radius(static_cast<int>(k) + 1, sizes[k]);
    e.set_density(static_cast<int>(k) + 1, density);
  }
  for (int i = 0; i < p.size(); ++i) {
    const auto it = std::find(sizes.begin(), sizes.end(), p.radius[i]);
    e.create(p.pos[i], static_cast<int>(it - sizes.begin()) + 1, 1);
  }
  return e;
}

void write_packing_csv(const Packing& p, const std::string& path) {
  fmt::memory_buffer b;
  fmt::format_to(std::back_inserter(b), "# cell {} {} {}\nx,y,z,r\n", p.cell.x(), p.cell.y(), p.cell.z());
  for (int i = 0; i < p.size(); ++i)
    fmt::format_to(std::back_inserter(b), "{},{},{},{}\n", p.pos[i].x(), p.pos[i].y(), p.pos[i].z(), p.radius[i]);
  write_atomic(path, fmt::to_string(b));
}

Packing read_packing_csv(const std::string& path) {
  const auto lines = read_lines(path);
  if (lines.empty() || !lines[0].starts_with("# cell "))
    throw std::runtime_error(fmt::format("{}:1: expected '# cell lx ly lz'", path));
  Packing p;
  const auto c = numbers(lines[0].substr(7), path, 1, "three cell edges");
  if (c.size() != 3 || !(c[0] > 0 && c[1] > 0 && c[2] > 0))
    throw std::runtime_error(fmt::format("{}:1: expected three positive cell edges after '# cell'", path));
  p.cell = {c[0], c[1], c[2]};
  if (lines.size() < 2 || trim(lines[1]) != "x,y,z,r")
    throw std::runtime_error(fmt::format("{}:2: expected the header 'x,y,z,r'", path));
  for (std::size_t k = 2; k < lines.size(); ++k) {
    if (trim(lines[k]).empty()) continue;
    const auto v = numbers(lines[k], path, k + 1, "x,y,z,r");
    if (v.size() != 4 || !(v[3] > 0))
      throw std::runtime_error(fmt::format("{}:{}: expected x,y,z,r with r > 0, got '{}'", path, k + 1, lines[k]));
    p.pos.emplace_back(v[0], v[1], v[2]);
    p.radius.push_back(v[3]);
  }
  return p;
}

void write_lammps_data(const Packing& p, double density, const std::string& path) {
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out, "LAMMPS data file: asbal packing of {} spheres (atom_style sphere, SI units)\n\n", p.size());
  fmt::format_to(out, "{} atoms\n1 atom types\n\n", p.size());
  fmt::format_to(out, "0 {} xlo xhi\n0 {} ylo yhi\n0 {} zlo zhi\n\n", p.cell.x(), p.cell.y(), p.cell.z());
  fmt::format_to(out, "Atoms # sphere\n\n");
  for (int i = 0; i < p.size(); ++i)
    fmt::format_to(out, "{} 1 {} {} {} {} {}\n", i + 1, 2 * p.radius[i], density, p.pos[i].x(), p.pos[i].y(),
                   p.pos[i].z());
  write_atomic(path, fmt::to_string(b));
}

Packing read_lammps_data(const std::string& path, double* density) {
  const auto lines = read_lines(path);
  long natoms = -1;
  double lo[3] = {0, 0, 0};
  Packing p;
  bool have_box[3] = {false, false, false};
  std::size_t k = 1;  // the first line is a title
  for (; k < lines.size(); ++k) {
    const std::string l = trim(lines[k]);
    if (l.empty()) continue;
    if (l.starts_with("Atoms")) break;
    const auto hash = l.find('#');
    const std::string body = trim(hash == std::string::npos ? l : l.substr(0, hash));
    if (body.ends_with(" atoms")) {
      natoms = static_cast<long>(numbers(body.substr(0, body.size() - 6), path, k + 1, "the atom count").at(0));
    } else {
      for (int d = 0; d < 3; ++d) {
        const std::string key = fmt::format(" {}lo {}hi", "xyz"[d], "xyz"[d]);
        if (body.ends_with(key)) {
          const auto v = numbers(body.substr(0, body.size() - key.size()), path, k + 1, "lo hi");
          if (v.size() != 2 || !(v[1] > v[0]))
            throw std::runtime_error(fmt::format("{}:{}: expected 'lo hi' with hi > lo", path, k + 1));
          lo[d] = v[0];
          p.cell[d] = v[1] - v[0];
          have_box[d] = true;
        }
      }
    }
  }
  if (natoms < 0) throw std::runtime_error(fmt::format("{}: no 'N atoms' line in the header", path));
  if (!have_box[0] || !have_box[1] || !have_box[2])
    throw std::runtime_error(fmt::format("{}: the header lacks one of the xlo xhi, ylo yhi, zlo zhi lines", path));
  if (k == lines.size()) throw std::runtime_error(fmt::format("{}: no Atoms section", path));
  std::vector<std::pair<long, std::size_t>> order;  // LAMMPS may write atoms in any order
  std::vector<std::array<double, 5>> atoms;          // d rho x y z
  for (++k; k < lines.size() && static_cast<long>(atoms.size()) < natoms; ++k) {
    if (trim(lines[k]).empty()) continue;
    const auto v = numbers(lines[k], path, k + 1, "id type diameter density x y z");
    if ((v.size() != 7 && v.size() != 10) || !(v[2] > 0))
      throw std::runtime_error(fmt::format("{}:{}: expected 'id type diameter density x y z [ix iy iz]' with "
                                           "diameter > 0, got '{}'", path, k + 1, lines[k]));
    order.emplace_back(static_cast<long>(v[0]), atoms.size());
    atoms.push_back({v[2], v[3], v[4], v[5], v[6]});
  }
  if (static_cast<long>(atoms.size()) != natoms)
    throw std::runtime_error(fmt::format("{}: expected {} atoms, found {}", path, natoms, atoms.size()));
  std::sort(order.begin(), order.end());
  for (const auto& [id, i] : order) {
    const auto& a = atoms[i];
    p.radius.push_back(a[0] / 2);
    p.pos.emplace_back(a[2] - lo[0], a[3] - lo[1], a[4] - lo[2]);
  }
  if (density) *density = atoms.empty() ? 0 : atoms[order.front().second][1];
  return p;
}

}  // namespace asbal::dem
