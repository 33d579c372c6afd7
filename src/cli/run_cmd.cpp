// asbal run DECK: run an ASBAL input deck (docs/deck.md) and write its outputs.
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "deck/interpreter.hpp"

namespace asbal::cli {

namespace {

std::atomic<int> g_stop{0};  // the signal that asked the run to stop
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  g_stop.store(sig);
  std::signal(sig, SIG_DFL);  // a second one ends the program at once
}

// SIGINT and SIGTERM end a run after the cycle in progress, with its final row and a log line.
void catch_stop_signals() {
  struct sigaction a {};
  a.sa_handler = on_stop_signal;
  sigemptyset(&a.sa_mask);
  sigaction(SIGINT, &a, nullptr);
  sigaction(SIGTERM, &a, nullptr);
}

}  // namespace

void add_run_command(CLI::App& app) {
  struct Args {
    std::string deck, out = ".";
    bool quiet = false;
    int threads = 0;
  };
  auto args = std::make_shared<Args>();
  auto* run = app.add_subcommand("run", "Run an ASBAL input deck (NAME.dat) and write NAME.csv, .out, .log, plots, ParaView files");
  run->footer(
      "Exit status: 0 the deck ran to its end; 1 an error (the message names FILE:LINE, the outputs written so far "
      "stay whole); 130 stopped by SIGINT, 143 by SIGTERM (after the cycle in progress: the final CSV row and a "
      "log line are written; a second signal ends the program at once).");
  run->add_option("deck", args->deck, "the input deck")->required()->check(CLI::ExistingFile);
  run->add_option("--out", args->out, "directory for the outputs and for relative SAVE/RESTART files (default: .)");
  run->add_flag("--quiet,-q", args->quiet, "print nothing but warnings and errors");
  run->add_option("--threads", args->threads, "engine threads (0: the engine's default)")->check(CLI::NonNegativeNumber);
  run->callback([args] {
    deck::RunOptions o;
    o.out_dir = args->out;
    o.quiet = args->quiet;
    o.threads = args->threads;
    o.progress = !args->quiet && isatty(fileno(stderr));
    o.stop = &g_stop;
    catch_stop_signals();
    deck::RunSummary r = deck::run_deck_file(args->deck, o);
    if (r.stop_signal) {
      fmt::print(stderr, "asbal: stopped by {} at cycle {}; the outputs hold the run up to it\n",
                 r.stop_signal == SIGINT ? "SIGINT" : "SIGTERM", r.final.cycle);
      std::exit(128 + r.stop_signal);
    }
    if (args->quiet) return;
    if (r.have_engine) {
      const auto& m = r.final;
      fmt::print("cycle {}  time {:.6g} s  ({:.1f} s of computing)\n", m.cycle, m.time, r.seconds);
      fmt::print("  cell      {:.5g} x {:.5g} x {:.5g}\n", m.lx, m.ly, m.lz);
      fmt::print("  stress    s11 {:.5g}  s22 {:.5g}  s33 {:.5g}  S0 {:.5g}  q {:.5g}\n", m.s11, m.s22, m.s33, m.s0, m.q);
      fmt::print("  strain    e11 {:.5g}  e22 {:.5g}  e33 {:.5g}  ev {:.5g}  ed {:.5g}\n", m.e11, m.e22, m.e33, m.ev, m.ed);
      fmt::print("  VMA {:.4f}   coordination number {:.4f}   Type I {}  Type II {}  sliding {:.4f}\n", m.vma,
                 m.coord, m.n_type1, m.n_type2, m.sliding_fraction);
    }
    fmt::print("outputs in {}:", args->out);
    int shown = 0;
    for (const auto& f : r.files) {
      if (f.ends_with(".png") || f.ends_with(".svg")) continue;
      fmt::print("{}{}", shown++ ? ", " : " ", std::filesystem::path(f).filename().string());
    }
    if (r.plot_pages) fmt::print(" (+ {} plot pages as .svg and .png)", r.plot_pages);
    fmt::print("\n");
  });
}

}  // namespace asbal::cli
