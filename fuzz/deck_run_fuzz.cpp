// libFuzzer target: a parsed deck runs on a small budget (cycles, particles, plain file names in a
// scratch folder) and either ends or throws std::exception with a message, never crashes or hangs.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include "deck/commands.hpp"
#include "deck/interpreter.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string dir =
      (std::filesystem::temp_directory_path() / ("asbal_deck_run_fuzz_" + std::to_string(getpid()))).string();
  std::string_view text(reinterpret_cast<const char*>(data), size);
  asbal::deck::Deck deck;
  try {
    deck = asbal::deck::parse_deck(text, "fuzz.dat");
  } catch (const asbal::deck::DeckError&) {
    return 0;
  }
  asbal::deck::RunOptions o;
  o.out_dir = dir;
  o.name = "fuzz";
  o.quiet = true;
  o.threads = 1;
  o.max_cycles = 500;
  o.max_particles = 64;
  o.plain_file_names = true;
  try {
    asbal::deck::Interpreter in(deck, o);
    in.run();
  } catch (const std::exception& e) {
    if (std::string_view(e.what()).empty()) __builtin_trap();  // every refusal says what
  }
  return 0;
}
