// What a deck's temperature commands declare and what TEMPERATURE sets on the engine (docs/deck.md,
// "Temperature"): BMODEL / ISOTHERMS give a pair its binder's temperature dependence, COHLAW its binder
// cohesion's, EXPANSION the radii's; TEMPERATURE T sets them all (or the parts named) at T.
#pragma once

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "deck/commands.hpp"
#include "deck/temperature.hpp"
#include "dem/engine.hpp"

namespace asbal::deck {

class TemperatureSettings {
 public:
  // BMODEL / ISOTHERMS: `deck_dir` resolves a relative file name. Returns a line for NAME.log.
  std::string load(const dem::Engine& e, const Command& c, const std::string& deck_dir);
  void cohesion_law(const Command& c);                   // COHLAW
  void expansion(const Command& c);                      // EXPANSION
  void radius_given(int isize, double r) { r_ref_.at(static_cast<std::size_t>(isize - 1)) = r; }  // RADIUS
  // TEMPERATURE: everything computed first (a bad T changes nothing), then set. Returns a line for NAME.log.
  std::string apply(dem::Engine& e, const Command& c) const;
  void clear() { *this = TemperatureSettings{}; }        // NEW

 private:
  using Pair = std::pair<int, int>;  // isurf <= jsurf
  std::map<Pair, std::shared_ptr<const TemperatureBinder>> binders_;
  std::map<Pair, CohesionLaw> cohesion_;
  std::optional<ExpansionLaw> expansion_;
  std::array<double, dem::kTypes> r_ref_{};  // the RADIUS of each size type, at the expansion's Tref
};

}  // namespace asbal::deck
