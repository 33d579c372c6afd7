// PLOT pages (x–y view): BOUND, DISKS, FORCES, RDISP, ROTATION, VELOCITY. Every page goes to
// NAME.ps (multi-page PostScript, rewritten whole after each page) and to NAME_plotNNN.svg/.png.
#pragma once

#include <string>
#include <vector>

#include "dem/engine.hpp"

namespace asbal::deck {

struct PlotPage {
  std::string heading;
  std::vector<std::string> items;  // canonical PLOT keywords (SAVE excluded)
  double lx = 0, ly = 0;
  struct Disk { double x, y, z, r, vx, vy, dx, dy, rot_deg; };
  struct Force { double x1, y1, x2, y2, fn; };
  std::vector<Disk> disks;
  std::vector<Force> forces;
};

PlotPage make_plot_page(const dem::Engine& e, const std::vector<std::string>& items, const std::string& heading);

class PlotWriter {
 public:
  PlotWriter(std::string dir, std::string name);
  // Writes NAME_plotNNN.svg and .png and rewrites NAME.ps; returns the page number (1-based).
  int add(PlotPage page);
  int pages() const { return static_cast<int>(pages_.size()); }
  std::string ps_path() const { return dir_ + "/" + name_ + ".ps"; }
  std::string page_path(int page, const char* ext) const;

 private:
  std::string dir_, name_;
  std::vector<PlotPage> pages_;
};

}  // namespace asbal::deck
