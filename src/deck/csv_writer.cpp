#include "deck/csv_writer.hpp"

#include <filesystem>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace asbal::deck {
namespace {

constexpr CsvColumn kColumns[] = {
    {"cycle", "-", "cycle count since START"},
    {"time", "s", "simulated time, sum of time steps"},
    {"lx", "mm", "cell edge x"},
    {"ly", "mm", "cell edge y"},
    {"lz", "mm", "cell edge z"},
    {"e11", "-", "cell strain x, sum of ed11*dt (negative in compression)"},
    {"e22", "-", "cell strain y"},
    {"e33", "-", "cell strain z"},
    {"ev", "-", "volumetric strain e11+e22+e33"},
    {"ed", "-", "deviatoric strain (2/3)(e33-e11)"},
    {"s11", "Pa", "stress xx, tension positive"},
    {"s22", "Pa", "stress yy"},
    {"s33", "Pa", "stress zz"},
    {"s12", "Pa", "stress xy"},
    {"s23", "Pa", "stress yz"},
    {"s31", "Pa", "stress zx"},
    {"s0", "Pa", "mean stress (s11+s22+s33)/3"},
    {"q", "Pa", "deviatoric stress |s33-(s11+s22)/2|"},
    {"sp1", "Pa", "principal stress, most compressive"},
    {"sp2", "Pa", "principal stress, intermediate"},
    {"sp3", "Pa", "principal stress, least compressive"},
    {"vma", "-", "voids in mineral aggregate 1 - V_spheres/V_cell"},
    {"coord", "-", "coordination number 2*(force-carrying contacts)/particles"},
    {"n_type1", "-", "Type I (dry, particle-particle) contacts"},
    {"n_type2", "-", "Type II (asphalt) contacts"},
    {"sliding", "-", "sliding fraction: sliding / force-carrying contacts"},
    {"ke", "mass*mm^2/s^2", "kinetic energy of the fluctuating motion (mass = DENSITY x mm^3)"},
    {"dt", "s", "time step"},
    {"n_contacts", "-", "contacts in the list (L <= Lmin)"},
    {"n_force", "-", "force-carrying contacts"},
    {"n_sliding", "-", "sliding contacts"},
    {"s1ms2", "Pa", "(s11+s22)/2"},
    {"ed11", "1/s", "current strain rate xx (servo-adjusted)"},
    {"ed22", "1/s", "current strain rate yy"},
    {"ed33", "1/s", "current strain rate zz"},
    {"ed12", "1/s", "current shear rate xy"},
    {"max_disp", "mm", "largest particle displacement since PLOT SAVE, relative to the affine field"},
    {"max_rot", "deg", "largest particle rotation since PLOT SAVE"},
    {"max_overlap", "-", "largest overlap / smaller radius"},
    {"deck_line", "-", "deck line of the command that wrote the row (0: end of run or SERIES)"},
    {"qs", "Pa", "signed deviatoric stress s33-(s11+s22)/2 (negative in axial compression)"},
    {"zero_cycle", "-", "cycle of the last ZERO STRAIN, from which the strains count (0: START)"},
    {"bonds_intact", "-", "BOND: binder bridges in contact range that are intact (0 without BOND)"},
    {"bonds_softening", "-", "BOND: bridges softening beyond their strength"},
    {"bonds_broken", "-", "BOND: broken bridges still in contact range (a pair that leaves range forgets)"},
};

}  // namespace

std::span<const CsvColumn> csv_columns() { return kColumns; }

std::string csv_header() {
  std::string s;
  for (const auto& c : kColumns) {
    if (!s.empty()) s += ',';
    s += c.name;
  }
  return s;
}

std::string csv_row(const dem::Measurement& m, int deck_line, long zero_cycle) {
  return fmt::format(
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},"
      "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}",
      m.cycle, m.time, m.lx, m.ly, m.lz, m.e11, m.e22, m.e33, m.ev, m.ed, m.s11, m.s22, m.s33, m.s12,
      m.s23, m.s31, m.s0, m.q, m.sp1, m.sp2, m.sp3, m.vma, m.coord, m.n_type1, m.n_type2,
      m.sliding_fraction, m.kinetic_energy, m.dt, m.n_contacts, m.n_force, m.n_sliding, m.s1ms2,
      m.ed11, m.ed22, m.ed33, m.ed12, m.max_rel_disp, m.max_rotation_deg, m.max_overlap_ratio,
      deck_line, m.q_signed, zero_cycle, m.n_bond_intact, m.n_bond_softening, m.n_bond_broken);
}

std::string csv_schema_json(const std::string& csv_file_name) {
  nlohmann::json fields = nlohmann::json::array();
  for (const auto& c : kColumns)
    fields.push_back({{"name", c.name}, {"type", "number"}, {"unit", c.unit}, {"description", c.meaning}});
  nlohmann::json j = {{"path", csv_file_name},
                      {"profile", "tabular-data-resource"},
                      {"format", "csv"},
                      {"units_note", "lengths, stresses and masses are in the deck's units; the units given are those "
                                     "of the dissertation's decks (mm, Pa, s)"},
                      {"schema", {{"fields", fields}}}};
  return j.dump(1) + "\n";
}

CsvWriter::CsvWriter(const std::string& path) : file_(path) {
  file_.append(csv_header() + "\n");
  write_file_atomic(schema_path(), csv_schema_json(std::filesystem::path(path).filename().string()));
}

void CsvWriter::row(const dem::Measurement& m, int deck_line, long zero_cycle) {
  file_.append(csv_row(m, deck_line, zero_cycle) + "\n");
  ++rows_;
}

}  // namespace asbal::deck
