// Running decks from Python: the same interpreter as `asbal run`, so the same outputs byte for byte.
#include <cstdlib>
#include <string>
#include <unordered_set>

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "deck/csv_writer.hpp"
#include "deck/interpreter.hpp"

namespace asbal::python {

py::dict measurement_dict(const dem::Measurement& m) {
  // Read back from the CSV row itself, so the names and the values are the CSV's.
  static const std::unordered_set<std::string> integers = {"cycle", "n_type1", "n_type2", "n_contacts", "n_force",
                                                           "n_sliding", "bonds_intact", "bonds_softening",
                                                           "bonds_broken"};
  const std::string row = deck::csv_row(m, 0);
  py::dict d;
  std::size_t at = 0;
  for (const auto& col : deck::csv_columns()) {
    const std::size_t end = std::min(row.find(',', at), row.size());
    const std::string cell = row.substr(at, end - at);
    at = end + 1;
    if (col.name == "deck_line") continue;
    const std::string key(col.name);
    if (integers.count(key)) d[key.c_str()] = std::strtol(cell.c_str(), nullptr, 10);
    else d[key.c_str()] = std::strtod(cell.c_str(), nullptr);
  }
  d["shear_step"] = m.shear_step;
  return d;
}

namespace {

deck::RunOptions options(const std::string& out, const std::string& name, int threads) {
  deck::RunOptions o;
  o.out_dir = out;
  o.name = name;
  o.quiet = true;
  o.threads = threads;
  return o;
}

py::dict summary_dict(const deck::RunSummary& r) {
  py::dict d;
  d["final"] = r.have_engine ? py::object(measurement_dict(r.final)) : py::object(py::none());
  d["csv"] = r.files.at(0);  // the interpreter writes NAME.csv first
  d["csv_rows"] = r.csv_rows;
  d["plot_pages"] = r.plot_pages;
  d["vtk_snapshots"] = r.vtk_snapshots;
  d["seconds"] = r.seconds;
  d["files"] = r.files;
  return d;
}

}  // namespace

void bind_deck(py::module_& m) {
  m.def(
      "run_deck",
      [](const std::string& path, const std::string& out, const std::string& name, int threads) {
        deck::RunOptions o = options(out, name, threads);
        deck::RunSummary r;
        {
          py::gil_scoped_release unlocked;
          r = deck::run_deck_file(path, o);
        }
        return summary_dict(r);
      },
      py::arg("path"), py::arg("out") = ".", py::arg("name") = "", py::arg("threads") = 0, R"doc(
Run a deck file as `asbal run PATH --out OUT` does: the same outputs (NAME.csv, .out, .log, plots,
ParaView and SAVE files) byte for byte. name: NAME of the outputs (default: the deck's file stem);
threads: engine threads (0: the engine's default; results do not depend on it).
Returns a dict: final (the last measurement, see Engine.measure; None without START), csv (path),
csv_rows, plot_pages, vtk_snapshots, seconds (wall clock), files (every output written).
Raises DeckError for a malformed deck (every error, FILE:LINE: ...) and RuntimeError for a failure
while running (FILE:LINE: <line>: <what>), with the messages of the CLI. The GIL is released.)doc");

  m.def(
      "run_deck_text",
      [](const std::string& text, const std::string& file_name, const std::string& out, const std::string& name,
         int threads) {
        deck::RunOptions o = options(out, name, threads);
        deck::RunSummary r;
        {
          py::gil_scoped_release unlocked;
          deck::Deck d = deck::parse_deck(text, file_name);
          deck::Interpreter in(d, o);
          r = in.run();
        }
        return summary_dict(r);
      },
      py::arg("text"), py::arg("file_name") = "deck.dat", py::arg("out") = ".", py::arg("name") = "",
      py::arg("threads") = 0, R"doc(
Run a deck given as text; file_name is what messages name (and the default NAME of the outputs).
Otherwise as run_deck.)doc");

  m.def(
      "check_deck",
      [](const std::string& path) {
        deck::Deck d = deck::parse_deck_file(path);
        std::vector<std::string> w;
        for (const auto& x : d.warnings) w.push_back(x.message);
        return w;
      },
      py::arg("path"), "Parse a deck without running it: its warnings as a list; raises DeckError listing every error.");

  m.def(
      "check_deck_text",
      [](const std::string& text, const std::string& file_name) {
        deck::Deck d = deck::parse_deck(text, file_name);
        std::vector<std::string> w;
        for (const auto& x : d.warnings) w.push_back(x.message);
        return w;
      },
      py::arg("text"), py::arg("file_name") = "deck.dat", "check_deck for a deck given as text.");

  m.def(
      "csv_columns",
      [] {
        std::vector<py::tuple> v;
        for (const auto& c : deck::csv_columns())
          v.push_back(py::make_tuple(std::string(c.name), std::string(c.unit), std::string(c.meaning)));
        return v;
      },
      "The columns of a run's NAME.csv (and the keys of a measurement) as (name, unit, meaning); units are the "
      "dissertation decks' (mm, s, Pa).");
}

}  // namespace asbal::python
