// Deck templates of validation/*.dat: a deck with {{NAME}} fields (NAME of A–Z, 0–9, _) that the
// validation driver fills in, and a cut of a deck after a number of cycles (the --quick runs).
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace asbal::validation {

using Fields = std::map<std::string, std::string>;

// The whole file; throws std::runtime_error naming the path when it cannot be read.
std::string read_text_file(const std::string& path);

// Every {{NAME}} replaced by fields[NAME]. Throws std::runtime_error "source:line: ..." for a field
// the map lacks, and naming the field for a map entry the template never uses.
std::string fill_template(std::string_view text, const Fields& fields, const std::string& source);

// The deck up to the line where `max_cycles` CYCLE cycles have run (the last CYCLE shortened to
// fit), then STOP. max_cycles <= 0 keeps the deck whole.
std::string cut_after_cycles(std::string_view deck, long max_cycles);

}  // namespace asbal::validation
