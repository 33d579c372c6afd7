#include "plot/figure.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <numbers>
#include <stdexcept>

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>
#include <cairo.h>
#include <fmt/core.h>
#include <unistd.h>

// Fontconfig (loaded by cairo's text) keeps its configuration for the life of the process; under
// LeakSanitizer that shows as a leak at exit in every program that draws text. Suppress only that
// (defined here so that any program that saves a plot links it).
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libfontconfig.so\n"; }
extern "C" const char* __lsan_default_options();
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }
#endif

namespace asbal::plot {

Series& Axes::add(std::string name, std::vector<double> x, std::vector<double> y, Style style) {
  if (x.size() != y.size())
    throw std::invalid_argument(
        fmt::format("plot series '{}': {} x values but {} y values", name, x.size(), y.size()));
  return series.emplace_back(Series{std::move(name), std::move(x), std::move(y), style});
}

namespace {

struct Rgb {
  double r, g, b;
};
// Distinct colours (the Tableau 10 palette).
constexpr Rgb palette[] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                           {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50},
                           {0.74, 0.74, 0.13}, {0.09, 0.75, 0.81}};

bool usable(double v, Scale s) { return std::isfinite(v) && (s == Scale::Linear || v > 0); }

struct AxisMap {
  Scale scale;
  double lo, hi;        // data range shown
  double p0, p1;        // device coordinates of lo and hi
  double f(double v) const { return scale == Scale::Log ? std::log10(v) : v; }
  double operator()(double v) const { return p0 + (f(v) - f(lo)) / (f(hi) - f(lo)) * (p1 - p0); }
};

std::pair<double, double> data_range(const Axes& ax, bool x_axis) {
  const Scale s = x_axis ? ax.xscale : ax.yscale;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& ser : ax.series)
    for (std::size_t i = 0; i < ser.x.size(); ++i) {
      const double v = x_axis ? ser.x[i] : ser.y[i], other = x_axis ? ser.y[i] : ser.x[i];
      if (!usable(v, s) || !usable(other, x_axis ? ax.yscale : ax.xscale)) continue;
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
  if (lo > hi) return s == Scale::Log ? std::pair{1.0, 10.0} : std::pair{0.0, 1.0};
  return nice_range(lo, hi, s);
}

// cairo draws nothing more on a surface after a string that is not UTF-8 (every later call fails):
// invalid bytes are drawn as U+FFFD instead.
std::string valid_utf8(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : c >= 0xC2 && c < 0xE0 ? 2 : c >= 0xE0 && c < 0xF0 ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
    if (len > 1 && i + len <= s.size()) {
      for (int k = 1; k < len; ++k)
        if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) len = 0;
      if (len) {
        const unsigned c1 = static_cast<unsigned char>(s[i + 1]);
        if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 >= 0xA0) || (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 >= 0x90))
          len = 0;
      }
    } else if (len > 1) {
      len = 0;
    }
    if (len == 0) {
      out += "\xEF\xBF\xBD";
      ++i;
    } else {
      out.append(s, i, static_cast<std::size_t>(len));
      i += static_cast<std::size_t>(len);
    }
  }
  return out;
}
void show_text(cairo_t* cr, const std::string& s) { cairo_show_text(cr, valid_utf8(s).c_str()); }
void text_extents(cairo_t* cr, const std::string& s, cairo_text_extents_t* e) {
  cairo_text_extents(cr, valid_utf8(s).c_str(), e);
}

void text_at(cairo_t* cr, const std::string& s, double x, double y, double ax, double ay) {
  cairo_text_extents_t e;
  text_extents(cr, s, &e);
  cairo_move_to(cr, x - ax * e.x_advance - e.x_bearing * 0, y + ay * e.height);
  show_text(cr, s);
}

// Width of a label; log labels are "10" with a raised exponent.
double label_width(cairo_t* cr, const std::string& base, const std::string& sup, double size) {
  cairo_text_extents_t e;
  cairo_set_font_size(cr, size);
  text_extents(cr, base, &e);
  double w = e.x_advance;
  if (!sup.empty()) {
    cairo_set_font_size(cr, 0.7 * size);
    text_extents(cr, sup, &e);
    w += e.x_advance;
    cairo_set_font_size(cr, size);
  }
  return w;
}
// Draw base^sup with its horizontal anchor ax (0 left, 0.5 centre, 1 right) and baseline at y.
void label_at(cairo_t* cr, const std::string& base, const std::string& sup, double x, double y, double ax, double size) {
  const double w = label_width(cr, base, sup, size);
  cairo_set_font_size(cr, size);
  cairo_move_to(cr, x - ax * w, y);
  show_text(cr, base);
  if (!sup.empty()) {
    double cx, cy;
    cairo_get_current_point(cr, &cx, &cy);
    cairo_set_font_size(cr, 0.7 * size);
    cairo_move_to(cr, cx, cy - 0.45 * size);
    show_text(cr, sup);
    cairo_set_font_size(cr, size);
  }
}

struct TickLabels {
  std::vector<std::pair<std::string, std::string>> text;  // base, superscript
  int common_exponent = 0;                                // linear: labels are v / 10^e
};
TickLabels labels_for(const std::vector<double>& ticks, Scale s) {
  TickLabels out;
  if (s == Scale::Log) {
    for (double v : ticks) out.text.emplace_back("10", fmt::format("{}", static_cast<int>(std::lround(std::log10(v)))));
    return out;
  }
  double m = 0;
  for (double v : ticks) m = std::max(m, std::abs(v));
  if (m > 0 && (m >= 1e4 || m < 1e-2)) out.common_exponent = static_cast<int>(std::floor(std::log10(m)));
  const double scale = std::pow(10.0, -out.common_exponent);
  const double step = ticks.size() > 1 ? (ticks[1] - ticks[0]) * scale : 1;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  for (double v : ticks) {
    double w = v * scale;
    if (std::abs(w) < 1e-9 * step) w = 0;
    out.text.emplace_back(fmt::format("{:.{}f}", w, decimals), "");
  }
  return out;
}

std::vector<double> ticks_of(Scale s, double lo, double hi) {
  return s == Scale::Log ? log_ticks(lo, hi) : linear_ticks(lo, hi);
}

void draw_panel(cairo_t* cr, const Axes& ax, double x0, double y0, double w, double h, double fs) {
  const auto xr = ax.xrange ? *ax.xrange : data_range(ax, true);
  const auto yr = ax.yrange ? *ax.yrange : data_range(ax, false);
  const auto xt = ticks_of(ax.xscale, xr.first, xr.second), yt = ticks_of(ax.yscale, yr.first, yr.second);
  const auto xl = labels_for(xt, ax.xscale), yl = labels_for(yt, ax.yscale);
  double label_w = 0;  // the widest y tick label sets the left margin
  for (const auto& [base, sup] : yl.text) label_w = std::max(label_w, label_width(cr, base, sup, 0.9 * fs));
  cairo_set_font_size(cr, fs);
  const double left = x0 + 2.4 * fs + label_w, right = x0 + w - 1.6 * fs, top = y0 + 1.8 * fs, bottom = y0 + h - 3.6 * fs;
  if (right <= left || bottom <= top) return;
  const AxisMap mx{ax.xscale, xr.first, xr.second, left, right}, my{ax.yscale, yr.first, yr.second, bottom, top};
  if (!(mx.f(xr.second) > mx.f(xr.first)) || !(my.f(yr.second) > my.f(yr.first))) return;

  // Grid (with log minor lines), frame.
  cairo_set_line_width(cr, 0.5);
  auto grid = [&](const AxisMap& m, const std::vector<double>& ticks, bool vertical) {
    std::vector<std::pair<double, double>> lines;  // value, grey
    for (double v : ticks) lines.emplace_back(v, 0.85);
    if (m.scale == Scale::Log && m.f(m.hi) - m.f(m.lo) <= 12)
      for (double d = std::pow(10.0, std::floor(m.f(m.lo))); d < m.hi; d *= 10)
        for (int k = 2; k <= 9; ++k)
          if (k * d > m.lo && k * d < m.hi) lines.emplace_back(k * d, 0.94);
    for (auto [v, grey] : lines) {
      cairo_set_source_rgb(cr, grey, grey, grey);
      const double p = m(v);
      if (vertical) cairo_move_to(cr, p, top), cairo_line_to(cr, p, bottom);
      else cairo_move_to(cr, left, p), cairo_line_to(cr, right, p);
      cairo_stroke(cr);
    }
  };
  grid(mx, xt, true);
  grid(my, yt, false);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_stroke(cr);

  // Tick labels and the axis labels.
  for (std::size_t i = 0; i < xt.size(); ++i) {
    cairo_move_to(cr, mx(xt[i]), bottom), cairo_line_to(cr, mx(xt[i]), bottom - 0.4 * fs), cairo_stroke(cr);
    label_at(cr, xl.text[i].first, xl.text[i].second, mx(xt[i]), bottom + 1.3 * fs, 0.5, 0.9 * fs);
  }
  for (std::size_t i = 0; i < yt.size(); ++i) {
    cairo_move_to(cr, left, my(yt[i])), cairo_line_to(cr, left + 0.4 * fs, my(yt[i])), cairo_stroke(cr);
    label_at(cr, yl.text[i].first, yl.text[i].second, left - 0.4 * fs, my(yt[i]) + 0.35 * fs, 1.0, 0.9 * fs);
  }
  if (xl.common_exponent) label_at(cr, "×10", fmt::format("{}", xl.common_exponent), right, bottom + 2.6 * fs, 1.0, 0.8 * fs);
  if (yl.common_exponent) label_at(cr, "×10", fmt::format("{}", yl.common_exponent), left, top - 0.8 * fs, 0.5, 0.8 * fs);
  cairo_set_font_size(cr, fs);
  text_at(cr, ax.xlabel, 0.5 * (left + right), bottom + 2.9 * fs, 0.5, 0);
  cairo_save(cr);
  cairo_translate(cr, left - label_w - 1.2 * fs, 0.5 * (top + bottom));
  cairo_rotate(cr, -std::numbers::pi / 2);
  text_at(cr, ax.ylabel, 0, 0, 0.5, 0);
  cairo_restore(cr);

  // Series, clipped to the frame.
  cairo_save(cr);
  cairo_rectangle(cr, left, top, right - left, bottom - top);
  cairo_clip(cr);
  for (std::size_t k = 0; k < ax.series.size(); ++k) {
    const auto& s = ax.series[k];
    const Rgb c = palette[k % std::size(palette)];
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    if (s.style != Style::Markers) {
      cairo_set_line_width(cr, 0.13 * fs);
      bool pen = false;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!usable(s.x[i], ax.xscale) || !usable(s.y[i], ax.yscale)) {
          pen = false;
          continue;
        }
        if (pen) cairo_line_to(cr, mx(s.x[i]), my(s.y[i]));
        else cairo_move_to(cr, mx(s.x[i]), my(s.y[i]));
        pen = true;
      }
      cairo_stroke(cr);
    }
    if (s.style != Style::Line) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!usable(s.x[i], ax.xscale) || !usable(s.y[i], ax.yscale)) continue;
        cairo_new_sub_path(cr);
        cairo_arc(cr, mx(s.x[i]), my(s.y[i]), 0.25 * fs, 0, 2 * std::numbers::pi);
      }
      cairo_fill(cr);
    }
  }
  cairo_restore(cr);

  // Legend, top right inside the frame.
  std::vector<std::size_t> named;
  for (std::size_t k = 0; k < ax.series.size(); ++k)
    if (!ax.series[k].name.empty()) named.push_back(k);
  if (!ax.legend || named.empty()) return;
  cairo_set_font_size(cr, 0.85 * fs);
  double tw = 0;
  for (auto k : named) {
    cairo_text_extents_t e;
    text_extents(cr, ax.series[k].name, &e);
    tw = std::max(tw, e.x_advance);
  }
  const double row = 1.2 * fs, bw = tw + 3.2 * fs, bh = row * static_cast<double>(named.size()) + 0.5 * fs;
  const bool at_left = ax.legend_corner == Corner::TopLeft || ax.legend_corner == Corner::BottomLeft;
  const bool at_top = ax.legend_corner == Corner::TopLeft || ax.legend_corner == Corner::TopRight;
  const double bx = at_left ? left + 0.5 * fs : right - bw - 0.5 * fs;
  const double by = at_top ? top + 0.5 * fs : bottom - bh - 0.5 * fs;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, bx, by, bw, bh);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.6, 0.6, 0.6);
  cairo_set_line_width(cr, 0.5);
  cairo_stroke(cr);
  for (std::size_t j = 0; j < named.size(); ++j) {
    const auto& s = ax.series[named[j]];
    const Rgb c = palette[named[j] % std::size(palette)];
    const double yy = by + 0.25 * fs + row * (static_cast<double>(j) + 0.5);
    cairo_set_source_rgb(cr, c.r, c.g, c.b);
    cairo_set_line_width(cr, 0.13 * fs);
    if (s.style != Style::Markers) cairo_move_to(cr, bx + 0.4 * fs, yy), cairo_line_to(cr, bx + 2.2 * fs, yy), cairo_stroke(cr);
    if (s.style != Style::Line) cairo_arc(cr, bx + 1.3 * fs, yy, 0.25 * fs, 0, 2 * std::numbers::pi), cairo_fill(cr);
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_move_to(cr, bx + 2.7 * fs, yy + 0.3 * fs);
    show_text(cr, s.name);
  }
}

void render(cairo_t* cr, const Figure& fig) {
  const double W = fig.width, H = fig.height;
  const double fs = std::clamp(std::min(W, H) / 45.0, 8.0, 18.0);  // base font size
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  double y = 0.4 * fs;
  if (!fig.title.empty()) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, 1.2 * fs);
    text_at(cr, fig.title, 0.5 * W, y + 1.0 * fs, 0.5, 0);
    y += 1.8 * fs;
  }
  const double ph = (H - y) / static_cast<double>(std::max<std::size_t>(fig.panels.size(), 1));
  for (std::size_t i = 0; i < fig.panels.size(); ++i) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_font_size(cr, fs);
    draw_panel(cr, fig.panels[i], 0, y + ph * static_cast<double>(i), W, ph, fs);
  }
}

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};

}  // namespace

void Figure::save(const std::string& path) const {
  namespace fs = std::filesystem;
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png" && ext != ".svg" && ext != ".ps" && ext != ".eps" && ext != ".pdf")
    throw std::runtime_error(fmt::format("{}: cannot save a plot with extension '{}' (use .png, .svg, .ps, .eps or .pdf)", path, ext));
  if (width <= 0 || height <= 0) throw std::runtime_error(fmt::format("{}: plot size {}x{} is not positive", path, width, height));
  const std::string tmp = fmt::format("{}.tmp{}", path, static_cast<long>(::getpid()));
  const double w = width, h = height;
  std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface;
  if (ext == ".png") surface.reset(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height));
  else if (ext == ".svg") surface.reset(cairo_svg_surface_create(tmp.c_str(), w, h));
  else if (ext == ".pdf") surface.reset(cairo_pdf_surface_create(tmp.c_str(), w, h));
  else {
    surface.reset(cairo_ps_surface_create(tmp.c_str(), w, h));
    if (ext == ".eps") cairo_ps_surface_set_eps(surface.get(), 1);
  }
  cairo_status_t st = cairo_surface_status(surface.get());
  if (st == CAIRO_STATUS_SUCCESS) {
    std::unique_ptr<cairo_t, ContextDeleter> cr(cairo_create(surface.get()));
    render(cr.get(), *this);
    st = cairo_status(cr.get());
  }
  if (st == CAIRO_STATUS_SUCCESS) {
    if (ext == ".png") st = cairo_surface_write_to_png(surface.get(), tmp.c_str());
    cairo_surface_finish(surface.get());
    if (st == CAIRO_STATUS_SUCCESS) st = cairo_surface_status(surface.get());
  }
  surface.reset();
  std::error_code ec;
  if (st != CAIRO_STATUS_SUCCESS) {
    fs::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: cannot write the plot: {}", path, cairo_status_to_string(st)));
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    fs::remove(tmp, ec);
    throw std::runtime_error(fmt::format("{}: cannot write the plot: {}", path, why));
  }
}

}  // namespace asbal::plot
