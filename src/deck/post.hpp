// asbal post: the dissertation-style figures from a run's NAME.csv (Figures 3.5–3.8 kind):
// deviatoric stress, volumetric strain, VMA and coordination number, and contact counts against
// deviatoric (or axial) strain, each as PNG and SVG.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace asbal::deck {

// A CSV time series by column name.
struct Series {
  std::vector<std::string> names;
  std::map<std::string, std::vector<double>> columns;
  std::size_t rows() const { return columns.empty() ? 0 : columns.begin()->second.size(); }
  const std::vector<double>& at(const std::string& name, const std::string& file) const;
};

// Throws std::runtime_error naming file and line for a malformed row.
Series read_csv_series(const std::string& path);

struct PostOptions {
  std::string out_dir;        // default: the CSV's directory
  bool axial = false;         // x axis: axial strain -e33 instead of deviatoric strain -ed
  // Rows with cycle >= from_cycle (e.g. the start of the test); -1: from the last ZERO STRAIN (the
  // CSV's zero_cycle), so that compaction and test are not drawn as one curve.
  long from_cycle = -1;
};

// The rows post_figures draws: those at or after o.from_cycle, or the last ZERO STRAIN.
std::vector<std::size_t> post_rows(const Series& s, const PostOptions& o, const std::string& csv_path);

// Writes NAME_q (the signed deviatoric stress s1ms2 - s33 where the CSV has it: loading and
// unloading apart), NAME_ev, NAME_vma_coord, NAME_contacts (.png and .svg); returns the files.
std::vector<std::string> post_figures(const std::string& csv_path, const PostOptions& o);

}  // namespace asbal::deck
