// libFuzzer target: parse_deck must either return a deck or throw DeckError, never crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "deck/commands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    asbal::deck::Deck d = asbal::deck::parse_deck(text, "fuzz.dat");
    for (const auto& c : d.commands) (void)c.spec();
  } catch (const asbal::deck::DeckError&) {
  }
  return 0;
}
