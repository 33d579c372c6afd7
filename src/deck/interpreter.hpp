// Runs a parsed deck: a table from commands to engine calls (interpreter.cpp, kHandlers), plus
// the run outputs (NAME.csv, NAME.out, NAME.log, NAME.ps and pages, ParaView files, SAVE files).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "deck/commands.hpp"
#include "deck/out_writer.hpp"
#include "dem/engine.hpp"

namespace asbal::deck {

inline constexpr std::uint64_t kDefaultSeed = 1995;

struct RunOptions {
  std::string out_dir = ".";  // every output, and relative SAVE/RESTART names, go here
  std::string name;           // NAME of the outputs; default: the deck's file stem
  bool quiet = false;         // only warnings and errors on the console
  bool progress = false;      // a progress line during CYCLE (a terminal)
  int threads = 0;            // engine threads; 0 = the engine's default
  // Raised (to the signal's number) by a SIGINT/SIGTERM handler: the run ends after the cycle in
  // progress, writes the final CSV row and a log line, and run() returns with stop_signal set.
  const std::atomic<int>* stop = nullptr;
  // Budgets for a run of untrusted decks (the fuzz target): the deck's cycles and particles at most.
  long max_cycles = 0;        // 0: no limit but the parser's (10^9 a CYCLE)
  long max_particles = 0;     // 0: dem::kMaxParticles
  bool plain_file_names = false;  // SAVE/RESTART take plain names in out_dir only (no '/')
};

// What a run's outputs may grow to, checked before the first command runs (the deck's SERIES and
// PARAVIEW intervals against its CYCLEs): NAME.csv about 0.6 kB a row, a ParaView snapshot about
// 135 bytes a particle and 120 a contact (docs/limits.md).
inline constexpr long kMaxCsvRows = 10'000'000;
inline constexpr long kMaxSnapshots = 100'000;

struct RunSummary {
  dem::Measurement final;
  bool have_engine = false;
  long csv_rows = 0;
  int plot_pages = 0;
  int vtk_snapshots = 0;
  double seconds = 0;
  int stop_signal = 0;        // the signal that ended the run early (0: it ran to its end)
  std::vector<std::string> files;  // outputs written
};

class Interpreter {
 public:
  Interpreter(const Deck& deck, RunOptions options);
  ~Interpreter();
  Interpreter(const Interpreter&) = delete;
  Interpreter& operator=(const Interpreter&) = delete;

  // Runs every command in order; errors are rethrown as "FILE:LINE: <line>: <what>" after
  // being written to NAME.log.
  RunSummary run();

  // The engine after run() (null before START or after NEW).
  const dem::Engine* engine() const;

  struct Session;

 private:
  std::unique_ptr<Session> s_;
};

// Run a deck file with the options; prints warnings to stderr.
RunSummary run_deck_file(const std::string& path, RunOptions options);

}  // namespace asbal::deck
