#include "deck/post.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "deck/lexer.hpp"
#include "plot/figure.hpp"

namespace asbal::deck {

const std::vector<double>& Series::at(const std::string& name, const std::string& file) const {
  auto it = columns.find(name);
  if (it == columns.end()) throw std::runtime_error(fmt::format("{}: no column '{}' (not an asbal run CSV?)", file, name));
  return it->second;
}

Series read_csv_series(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open", path));
  Series s;
  std::string line;
  int n = 0;
  auto split = [](const std::string& l) {
    std::vector<std::string> v;
    std::size_t a = 0;
    for (;;) {
      std::size_t b = l.find(',', a);
      v.push_back(l.substr(a, b == std::string::npos ? std::string::npos : b - a));
      if (b == std::string::npos) break;
      a = b + 1;
    }
    return v;
  };
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto cells = split(line);
    if (s.names.empty()) {
      s.names = cells;
      for (const auto& c : cells) s.columns[c];
      continue;
    }
    if (cells.size() != s.names.size())
      throw std::runtime_error(fmt::format("{}:{}: {} fields, the header has {}", path, n, cells.size(), s.names.size()));
    for (std::size_t k = 0; k < cells.size(); ++k) {
      auto v = parse_real(cells[k]);
      if (!v) throw std::runtime_error(fmt::format("{}:{}: column '{}': expected a number, got '{}'", path, n, s.names[k], cells[k]));
      s.columns[s.names[k]].push_back(*v);
    }
  }
  if (s.names.empty()) throw std::runtime_error(fmt::format("{}: empty file", path));
  return s;
}

std::vector<std::size_t> post_rows(const Series& s, const PostOptions& o, const std::string& csv_path) {
  const auto& cycle = s.at("cycle", csv_path);
  double from = static_cast<double>(std::max(0L, o.from_cycle));
  if (o.from_cycle < 0 && s.columns.count("zero_cycle") && s.rows() > 0) from = s.columns.at("zero_cycle").back();
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < s.rows(); ++i)
    if (cycle[i] >= from) keep.push_back(i);
  if (keep.empty()) throw std::runtime_error(fmt::format("{}: no rows at or after cycle {}", csv_path, from));
  return keep;
}

std::vector<std::string> post_figures(const std::string& csv_path, const PostOptions& o) {
  Series s = read_csv_series(csv_path);
  std::filesystem::path p(csv_path);
  std::string dir = o.out_dir.empty() ? (p.parent_path().empty() ? "." : p.parent_path().string()) : o.out_dir;
  std::filesystem::create_directories(dir);
  std::string stem = (std::filesystem::path(dir) / p.stem()).string();

  const std::vector<std::size_t> keep = post_rows(s, o, csv_path);
  auto col = [&](const std::string& name, double scale) {
    const auto& c = s.at(name, csv_path);
    std::vector<double> v;
    for (auto i : keep) v.push_back(scale * c[i]);
    return v;
  };
  // compression positive on the x axis, percent, as the dissertation plots it
  std::vector<double> x = o.axial ? col("e33", -100) : col("ed", -100);
  std::string xlabel = o.axial ? "axial strain (%)" : "deviatoric strain (%)";
  std::string title = p.stem().string();

  std::vector<std::string> files;
  auto save = [&](const plot::Figure& f, const std::string& what) {
    for (const char* ext : {".png", ".svg"}) {
      std::string path = stem + "_" + what + ext;
      f.save(path);
      files.push_back(path);
    }
  };
  {
    plot::Figure f;
    f.title = title + ": deviatoric stress";
    f.axes().xlabel = xlabel;
    const bool signed_q = s.columns.count("qs") > 0;
    f.axes().ylabel = signed_q ? "deviatoric stress s1ms2 - s33 (kPa, axial compression positive)"
                               : "deviatoric stress q (kPa)";
    f.axes().add("q", x, signed_q ? col("qs", -1e-3) : col("q", 1e-3), plot::Style::LineAndMarkers);
    f.axes().legend = false;
    save(f, "q");
  }
  {
    plot::Figure f;
    f.title = title + ": volumetric strain";
    f.axes().xlabel = xlabel;
    f.axes().ylabel = "volumetric strain (%, dilation positive)";
    f.axes().add("ev", x, col("ev", 100), plot::Style::LineAndMarkers);
    f.axes().legend = false;
    save(f, "ev");
  }
  {
    plot::Figure f;
    f.title = title + ": VMA and coordination number";
    f.height = 800;
    f.axes().ylabel = "VMA";
    f.axes().add("VMA", x, col("vma", 1), plot::Style::LineAndMarkers);
    f.axes().legend = false;
    auto& b = f.add_panel();
    b.xlabel = xlabel;
    b.ylabel = "coordination number";
    b.add("coordination number", x, col("coord", 1), plot::Style::LineAndMarkers);
    b.legend = false;
    save(f, "vma_coord");
  }
  {
    plot::Figure f;
    f.title = title + ": contacts";
    f.axes().xlabel = xlabel;
    f.axes().ylabel = "number of contacts";
    auto t1 = col("n_type1", 1), t2 = col("n_type2", 1);
    std::vector<double> all(t1.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = t1[i] + t2[i];
    f.axes().add("Type I (dry)", x, t1, plot::Style::LineAndMarkers);
    f.axes().add("Type II (asphalt)", x, t2, plot::Style::LineAndMarkers);
    f.axes().add("all", x, all, plot::Style::Line);
    save(f, "contacts");
  }
  return files;
}

}  // namespace asbal::deck
