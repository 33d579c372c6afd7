// Small cairo line plots: a Figure holds one or more panels (stacked top to bottom), each an Axes
// with labels, linear or log scales and named series drawn as lines and/or markers in distinct
// colours, with a legend. Figure::save writes PNG, SVG, PostScript (.ps, .eps) or PDF by the file's
// extension, to a temporary file renamed into place.
//
//   asbal::plot::Figure fig;
//   fig.title = "Maxwell element";
//   auto& ax = fig.axes();
//   ax.xlabel = "time (s)"; ax.ylabel = "stress (Pa)";
//   ax.add("Maxwell (1)", t, sigma);
//   fig.save("out/maxwell.png");
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace asbal::plot {

enum class Scale { Linear, Log };  // log: base 10; non-positive values are left out
enum class Style { Line, Markers, LineAndMarkers };
enum class Corner { TopRight, TopLeft, BottomRight, BottomLeft };

struct Series {
  std::string name;  // legend entry; empty: not in the legend
  std::vector<double> x, y;
  Style style = Style::Line;
};

struct Axes {
  std::string xlabel, ylabel;
  Scale xscale = Scale::Linear, yscale = Scale::Linear;
  std::optional<std::pair<double, double>> xrange, yrange;  // unset: the data's, widened to ticks
  bool legend = true;  // of the named series, inside the frame
  Corner legend_corner = Corner::TopRight;
  std::vector<Series> series;

  // Throws std::invalid_argument when x and y differ in length.
  Series& add(std::string name, std::vector<double> x, std::vector<double> y, Style style = Style::Line);
};

struct Figure {
  std::string title;
  int width = 800, height = 600;  // pixels for PNG, points for the vector formats
  std::vector<Axes> panels = std::vector<Axes>(1);

  Axes& axes(std::size_t i = 0) { return panels.at(i); }
  Axes& add_panel() { return panels.emplace_back(); }
  // .png, .svg, .ps, .eps or .pdf; throws std::runtime_error naming the path on failure.
  void save(const std::string& path) const;
};

// Tick positions. linear_ticks: multiples of a 1, 2 or 5 × 10^k step inside [lo, hi], about
// `target` of them. log_ticks: the powers of ten inside [lo, hi] (every n-th decade when there are
// more than max_labels).
std::vector<double> linear_ticks(double lo, double hi, int target = 6);
std::vector<double> log_ticks(double lo, double hi, int max_labels = 10);
// The range an axis shows for data in [lo, hi]: widened to whole ticks (linear) or whole decades (log).
std::pair<double, double> nice_range(double lo, double hi, Scale scale, int target = 6);

}  // namespace asbal::plot
