#include "rheology/binder_model.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

namespace asbal::rheology {

using json = nlohmann::json;

namespace {

// The line of every value of a JSON text, by its path ("/prony/3/E_Pa"), for messages.
class LineMap : public nlohmann::json_sax<json> {
 public:
  explicit LineMap(const std::string& text) : text_(text) {}
  int line_of(const std::string& path) const {
    auto it = lines_.find(path);
    return it == lines_.end() ? 0 : it->second;
  }
  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { stack_.push_back({value_path(), -1, ""}); return true; }
  bool key(string_t& k) override { stack_.back().key = k; return true; }
  bool end_object() override { stack_.pop_back(); return true; }
  bool start_array(std::size_t) override { stack_.push_back({value_path(), 0, ""}); return true; }
  bool end_array() override { stack_.pop_back(); return true; }
  bool parse_error(std::size_t pos, const std::string&, const nlohmann::detail::exception&) override {
    error_line = line_at(pos);
    return false;
  }
  int error_line = 0;

 private:
  struct Level {
    std::string base;
    long index;  // −1: an object
    std::string key;
  };
  std::string path() const {
    if (stack_.empty()) return "";
    const auto& l = stack_.back();
    return l.base + "/" + (l.index < 0 ? l.key : std::to_string(l.index));
  }
  bool value() {
    value_path();
    return true;
  }
  std::string value_path() {
    const std::string p = path();
    if (!stack_.empty()) {
      // the position of the value: the line of the key (objects) or the next item (arrays)
      lines_[path()] = stack_.back().index < 0 ? line_of_key(stack_.back().key) : line_of_key("");
      if (stack_.back().index >= 0) ++stack_.back().index;
    }
    return p;
  }
  // The first line at or after the scan position that names the key; the scan moves forward, so
  // repeated keys in different objects resolve in document order.
  int line_of_key(const std::string& k) {
    if (!k.empty()) {
      const auto at = text_.find("\"" + k + "\"", scan_);
      if (at != std::string::npos) scan_ = at + k.size() + 2;
    } else {
      while (scan_ < text_.size() && (text_[scan_] == ' ' || text_[scan_] == '\n' || text_[scan_] == '\t' ||
                                      text_[scan_] == '\r' || text_[scan_] == ',' || text_[scan_] == '['))
        ++scan_;
    }
    return line_at(scan_);
  }
  int line_at(std::size_t pos) const {
    int line = 1;
    for (std::size_t i = 0; i < pos && i < text_.size(); ++i) line += text_[i] == '\n';
    return line;
  }
  const std::string& text_;
  std::vector<Level> stack_;
  std::map<std::string, int> lines_;
  std::size_t scan_ = 0;
};

struct Reader {
  const json& root;
  const LineMap& lines;
  const std::string& source;

  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    const int line = lines.line_of(path);
    throw std::runtime_error(line ? fmt::format("{}:{}: {}: {}", source, line, path, what)
                                  : fmt::format("{}: {}: {}", source, path, what));
  }
  const json& at(const json& obj, const std::string& base, const std::string& key) const {
    if (!obj.is_object() || !obj.contains(key)) fail(base.empty() ? "/" : base, fmt::format("expected a key '{}'", key));
    return obj.at(key);
  }
  double number(const json& obj, const std::string& base, const std::string& key, bool positive) const {
    const auto& v = at(obj, base, key);
    if (!v.is_number()) fail(base + "/" + key, "expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || (positive && !(x > 0)))
      fail(base + "/" + key, fmt::format("expected a {}number, got {}", positive ? "positive " : "finite ", x));
    return x;
  }
};

}  // namespace

PronySeries BinderModel::prony_at(double T_C) const { return shifted(prony, shift, reference_C, T_C); }

Burgers BinderModel::burgers_at(double T_C) const {
  const double a = std::pow(10.0, log_shift(T_C));
  return {burgers.E1, burgers.eta1 * a, burgers.E2, burgers.eta2 * a};
}

std::complex<double> BinderModel::complex_modulus(double omega_rad_s, double T_C) const {
  if (kind == Kind::prony) return prony_at(T_C).complex_modulus(omega_rad_s);
  return burgers_at(T_C).complex_modulus(omega_rad_s);
}

BinderModel parse_binder_model(const std::string& text, const std::string& source) {
  LineMap lines(text);
  if (!json::sax_parse(text, &lines))
    throw std::runtime_error(fmt::format("{}:{}: not valid JSON", source, lines.error_line));
  const json root = json::parse(text);
  const Reader r{root, lines, source};
  if (!root.is_object() || root.value("format", "") != "asbal-binder")
    r.fail("/format", "expected \"format\": \"asbal-binder\"");
  if (root.value("version", 0) != 1) r.fail("/version", "expected version 1");
  BinderModel m;
  m.reference_C = r.number(root, "", "reference_C", false);
  m.source = root.value("source", "");
  const auto kind = r.at(root, "", "kind");
  if (kind == "prony") {
    m.kind = BinderModel::Kind::prony;
    const auto& terms = r.at(root, "", "prony");
    if (!terms.is_array() || terms.empty()) r.fail("/prony", "expected an array of terms");
    if (terms.size() > static_cast<std::size_t>(kMaxPronyTerms))
      r.fail("/prony", fmt::format("{} terms exceed the limit of {}", terms.size(), kMaxPronyTerms));
    for (std::size_t i = 0; i < terms.size(); ++i) {
      const std::string base = fmt::format("/prony/{}", i);
      m.prony.terms.push_back({r.number(terms[i], base, "E_Pa", true), r.number(terms[i], base, "tau_s", true)});
    }
  } else if (kind == "burgers") {
    m.kind = BinderModel::Kind::burgers;
    const auto& b = r.at(root, "", "burgers");
    m.burgers = {r.number(b, "/burgers", "E1_Pa", true), r.number(b, "/burgers", "eta1_Pa_s", true),
                 r.number(b, "/burgers", "E2_Pa", true), r.number(b, "/burgers", "eta2_Pa_s", true)};
  } else {
    r.fail("/kind", "expected \"prony\" or \"burgers\"");
  }
  const auto& sh = r.at(root, "", "shift");
  const auto& law = r.at(sh, "/shift", "law");
  if (!law.is_string()) r.fail("/shift/law", "expected a string");
  try {
    m.shift.kind = parse_shift_kind(law.get<std::string>());
  } catch (const std::invalid_argument& e) {
    r.fail("/shift/law", e.what());
  }
  m.shift.Td_C = r.number(sh, "/shift", "Td_C", false);
  if (m.shift.kind == ShiftKind::wlf || m.shift.kind == ShiftKind::wlf_arrhenius)
    m.shift.C1 = r.number(sh, "/shift", "C1", false), m.shift.C2 = r.number(sh, "/shift", "C2_C", true);
  if (m.shift.kind == ShiftKind::arrhenius || m.shift.kind == ShiftKind::wlf_arrhenius) {
    m.shift.Ea_J_per_mol = r.number(sh, "/shift", "Ea_J_per_mol", true);
    if (sh.contains("R_J_per_molK")) m.shift.R_J_per_molK = r.number(sh, "/shift", "R_J_per_molK", true);
  }
  if (m.shift.kind == ShiftKind::free) {
    const auto& pts = r.at(sh, "/shift", "free");
    if (!pts.is_array()) r.fail("/shift/free", "expected an array of {\"T_C\", \"log_a\"}");
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const std::string base = fmt::format("/shift/free/{}", i);
      m.shift.table.push_back({r.number(pts[i], base, "T_C", false), r.number(pts[i], base, "log_a", false)});
    }
  }
  try {
    m.shift.validate();
    (void)m.log_shift(m.reference_C);
  } catch (const std::exception& e) {
    r.fail("/shift", e.what());
  }
  return m;
}

BinderModel read_binder_model(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open the binder model file", path));
  constexpr std::uintmax_t kMaxBytes = 1u << 20;
  std::error_code ec;
  if (std::filesystem::file_size(path, ec) > kMaxBytes)
    throw std::runtime_error(fmt::format("{}: a binder model file is at most 1 MiB", path));
  std::ostringstream s;
  s << in.rdbuf();
  return parse_binder_model(s.str(), path);
}

std::string binder_model_json(const BinderModel& m) {
  nlohmann::ordered_json j{{"format", "asbal-binder"}, {"version", 1},
                           {"kind", m.kind == BinderModel::Kind::prony ? "prony" : "burgers"},
                           {"reference_C", m.reference_C}, {"modulus", "extensional"}};
  if (m.kind == BinderModel::Kind::prony) {
    auto terms = nlohmann::ordered_json::array();
    for (const auto& t : m.prony.terms) terms.push_back({{"E_Pa", t.strength_Pa}, {"tau_s", t.time_s}});
    j["prony"] = terms;
  } else {
    j["burgers"] = {{"E1_Pa", m.burgers.E1}, {"eta1_Pa_s", m.burgers.eta1}, {"E2_Pa", m.burgers.E2},
                    {"eta2_Pa_s", m.burgers.eta2}};
  }
  nlohmann::ordered_json sh{{"law", std::string(to_string(m.shift.kind))}, {"Td_C", m.shift.Td_C}};
  if (m.shift.kind == ShiftKind::wlf || m.shift.kind == ShiftKind::wlf_arrhenius)
    sh["C1"] = m.shift.C1, sh["C2_C"] = m.shift.C2;
  if (m.shift.kind == ShiftKind::arrhenius || m.shift.kind == ShiftKind::wlf_arrhenius)
    sh["Ea_J_per_mol"] = m.shift.Ea_J_per_mol, sh["R_J_per_molK"] = m.shift.R_J_per_molK;
  if (m.shift.kind == ShiftKind::free) {
    auto pts = nlohmann::ordered_json::array();
    for (const auto& p : m.shift.table) pts.push_back({{"T_C", p.T_C}, {"log_a", p.log_a}});
    sh["free"] = pts;
  }
  j["shift"] = sh;
  j["source"] = m.source;
  return j.dump(2) + "\n";
}

void write_binder_model(const BinderModel& m, const std::string& path) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("{}: cannot open for writing", tmp));
    out << binder_model_json(m);
    out.close();
    if (!out) throw std::runtime_error(fmt::format("{}: write failed", tmp));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp);
    throw std::runtime_error(fmt::format("{}: cannot rename into place: {}", path, ec.message()));
  }
}

}  // namespace asbal::rheology
