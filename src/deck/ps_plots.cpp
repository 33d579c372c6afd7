#include "deck/ps_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include <cairo-ps.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/format.h>

namespace asbal::deck {
namespace {

constexpr double kW = 595, kH = 842, kMargin = 50;  // A4 in points

bool has(const PlotPage& p, const char* item) {
  return std::find(p.items.begin(), p.items.end(), item) != p.items.end();
}

// Scale of arrows and arcs: the 95th percentile, so that one rattler does not flatten the rest.
double p95(std::vector<double> v) {
  if (v.empty()) return 0;
  std::size_t k = (v.size() * 95) / 100;
  if (k >= v.size()) k = v.size() - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

void arrow(cairo_t* cr, double x, double y, double dx, double dy) {
  double len = std::hypot(dx, dy);
  if (len < 1e-9) return;
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + dx, y + dy);
  double ux = dx / len, uy = dy / len, h = std::min(4.0, 0.4 * len);
  cairo_move_to(cr, x + dx, y + dy);
  cairo_line_to(cr, x + dx - h * (ux + 0.5 * uy), y + dy - h * (uy - 0.5 * ux));
  cairo_move_to(cr, x + dx, y + dy);
  cairo_line_to(cr, x + dx - h * (ux - 0.5 * uy), y + dy - h * (uy + 0.5 * ux));
  cairo_stroke(cr);
}

void draw_page(cairo_t* cr, const PlotPage& p) {
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double lx = p.lx > 0 ? p.lx : 1, ly = p.ly > 0 ? p.ly : 1;
  double scale = std::min((kW - 2 * kMargin) / lx, (kH - 2 * kMargin - 120) / ly);
  double ox = (kW - scale * lx) / 2, oy = kMargin + 100 + scale * ly;  // page point of (0, 0)
  auto X = [&](double x) { return ox + scale * x; };
  auto Y = [&](double y) { return oy - scale * y; };

  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 12);
  std::string items;
  for (const auto& i : p.items) {
    if (!items.empty()) items += ' ';
    items += i;
  }
  cairo_move_to(cr, kMargin, kMargin);
  cairo_show_text(cr, p.heading.c_str());
  cairo_move_to(cr, kMargin, kMargin + 16);
  cairo_show_text(cr, fmt::format("PLOT {}   x-y view, cell {:.4g} x {:.4g}", items, p.lx, p.ly).c_str());

  double rmean = 0, fmax = 0;
  std::vector<double> vs, ds, rs;
  for (const auto& d : p.disks) {
    rmean += d.r / static_cast<double>(p.disks.size());
    vs.push_back(std::hypot(d.vx, d.vy));
    ds.push_back(std::hypot(d.dx, d.dy));
    rs.push_back(std::abs(d.rot_deg));
  }
  const double vmax = p95(vs), dmax = p95(ds), rot_scale = p95(rs);
  // arrows longer than 3 mean radii are drawn at that length
  auto clamp_arrow = [&](double x, double y, double dx, double dy) {
    double len = std::hypot(dx, dy), cap = 3 * scale * rmean;
    if (len > cap) dx *= cap / len, dy *= cap / len;
    arrow(cr, x, y, dx, dy);
  };
  for (const auto& f : p.forces) fmax = std::max(fmax, f.fn);
  std::vector<std::string> legend;

  cairo_save(cr);
  cairo_rectangle(cr, X(0), Y(ly), scale * lx, scale * ly);
  cairo_clip(cr);
  if (has(p, "DISKS")) {
    double zmax = 0;
    for (const auto& d : p.disks) zmax = std::max(zmax, d.z);
    cairo_set_line_width(cr, 0.5);
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& d : p.disks)
        for (int i = -1; i <= 1; ++i)
          for (int j = -1; j <= 1; ++j) {
            double x = d.x + i * lx, y = d.y + j * ly;
            if (x + d.r < 0 || x - d.r > lx || y + d.r < 0 || y - d.r > ly) continue;
            cairo_new_path(cr);
            cairo_arc(cr, X(x), Y(y), scale * d.r, 0, 2 * std::numbers::pi);
            if (pass == 0) {
              double shade = 0.85 - 0.45 * (zmax > 0 ? d.z / zmax : 0);  // darker = higher z
              cairo_set_source_rgb(cr, shade, shade, shade);
              cairo_fill(cr);
            } else {
              cairo_set_source_rgb(cr, 0, 0, 0);
              cairo_stroke(cr);
            }
          }
  }
  if (has(p, "FORCES") && fmax > 0) {
    cairo_set_source_rgb(cr, 0.8, 0, 0);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
    for (const auto& f : p.forces) {
      if (f.fn <= 0) continue;
      cairo_set_line_width(cr, 0.3 + 4.0 * f.fn / fmax);
      cairo_move_to(cr, X(f.x1), Y(f.y1));
      cairo_line_to(cr, X(f.x2), Y(f.y2));
      cairo_stroke(cr);
    }
    legend.push_back(fmt::format("forces: line width 4.3 pt = {:.4g}", fmax));
  }
  cairo_set_line_width(cr, 0.8);
  if (has(p, "VELOCITY") && vmax > 0) {
    cairo_set_source_rgb(cr, 0, 0, 0.8);
    double k = scale * rmean / vmax;
    for (const auto& d : p.disks) clamp_arrow(X(d.x), Y(d.y), k * d.vx, -k * d.vy);
    legend.push_back(fmt::format("velocity: mean radius = {:.4g} (95th percentile)", vmax));
  }
  if (has(p, "RDISP") && dmax > 0) {
    cairo_set_source_rgb(cr, 0, 0.5, 0);
    double k = scale * rmean / dmax;
    for (const auto& d : p.disks) clamp_arrow(X(d.x), Y(d.y), k * d.dx, -k * d.dy);
    legend.push_back(fmt::format("displacement: mean radius = {:.4g} (95th percentile)", dmax));
  }
  if (has(p, "ROTATION")) {
    cairo_set_source_rgb(cr, 0.6, 0, 0.6);
    for (const auto& d : p.disks) {  // arc swept by the z rotation, full circle = the 95th percentile
      if (rot_scale <= 0) break;
      double a = 2 * std::numbers::pi * std::clamp(d.rot_deg / rot_scale, -1.0, 1.0);
      cairo_new_path(cr);
      if (a >= 0) cairo_arc_negative(cr, X(d.x), Y(d.y), 0.6 * scale * d.r, 0, -a);
      else cairo_arc(cr, X(d.x), Y(d.y), 0.6 * scale * d.r, 0, -a);
      cairo_stroke(cr);
    }
    legend.push_back(fmt::format("rotation about z: full circle = {:.4g} deg (95th percentile)", rot_scale));
  }
  cairo_restore(cr);
  if (has(p, "BOUND")) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 1.5);
    cairo_rectangle(cr, X(0), Y(ly), scale * lx, scale * ly);
    cairo_stroke(cr);
  }
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_font_size(cr, 9);
  for (std::size_t k = 0; k < legend.size(); ++k) {
    cairo_move_to(cr, kMargin, kMargin + 32 + 12 * static_cast<double>(k));
    cairo_show_text(cr, legend[k].c_str());
  }
}

void check(cairo_surface_t* s, const std::string& path) {
  if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error(fmt::format("{}: cannot write: {}", path, cairo_status_to_string(cairo_surface_status(s))));
}

void rename_into(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: cannot rename: {}", path, ec.message()));
  }
}

}  // namespace

PlotPage make_plot_page(const dem::Engine& e, const std::vector<std::string>& items, const std::string& heading) {
  PlotPage page;
  page.heading = heading;
  for (const auto& i : items)
    if (i != "SAVE") page.items.push_back(i);
  dem::Vec3 L = e.cell();
  page.lx = L.x();
  page.ly = L.y();
  const auto& p = e.particles();
  for (int i = 0; i < p.size(); ++i)
    page.disks.push_back({p.pos[i].x(), p.pos[i].y(), p.pos[i].z(), p.radius[i], p.vel[i].x(), p.vel[i].y(),
                          p.disp_since_save[i].x(), p.disp_since_save[i].y(),
                          p.rot_since_save[i].z() * 180 / std::numbers::pi});
  for (const auto& c : e.contacts())
    page.forces.push_back({p.pos[c.a].x(), p.pos[c.a].y(), p.pos[c.a].x() + c.branch.x(),
                           p.pos[c.a].y() + c.branch.y(), c.fn});
  return page;
}

PlotWriter::PlotWriter(std::string dir, std::string name) : dir_(std::move(dir)), name_(std::move(name)) {}

std::string PlotWriter::page_path(int page, const char* ext) const {
  return fmt::format("{}/{}_plot{:03d}.{}", dir_, name_, page, ext);
}

int PlotWriter::add(PlotPage page) {
  pages_.push_back(std::move(page));
  int n = pages();
  const PlotPage& p = pages_.back();
  {
    std::string path = page_path(n, "svg"), tmp = path + ".tmp";
    cairo_surface_t* s = cairo_svg_surface_create(tmp.c_str(), kW, kH);
    cairo_t* cr = cairo_create(s);
    draw_page(cr, p);
    cairo_destroy(cr);
    cairo_surface_finish(s);
    check(s, path);
    cairo_surface_destroy(s);
    rename_into(tmp, path);
  }
  {
    std::string path = page_path(n, "png"), tmp = path + ".tmp";
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(kW), static_cast<int>(kH));
    cairo_t* cr = cairo_create(s);
    draw_page(cr, p);
    cairo_destroy(cr);
    cairo_status_t st = cairo_surface_write_to_png(s, tmp.c_str());
    cairo_surface_destroy(s);
    if (st != CAIRO_STATUS_SUCCESS) throw std::runtime_error(fmt::format("{}: cannot write", path));
    rename_into(tmp, path);
  }
  {
    std::string path = ps_path(), tmp = path + ".tmp";
    cairo_surface_t* s = cairo_ps_surface_create(tmp.c_str(), kW, kH);
    cairo_t* cr = cairo_create(s);
    for (const auto& pg : pages_) {
      draw_page(cr, pg);
      cairo_show_page(cr);
    }
    cairo_destroy(cr);
    cairo_surface_finish(s);
    check(s, path);
    cairo_surface_destroy(s);
    rename_into(tmp, path);
  }
  return n;
}

}  // namespace asbal::deck
