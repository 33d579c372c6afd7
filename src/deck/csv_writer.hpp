// NAME.csv: the time series of a run, one row per PRINT (and per SERIES interval) and one at the end.
#pragma once

#include <cstdio>
#include <span>
#include <string>
#include <string_view>

#include <memory>

#include "deck/file_util.hpp"
#include "dem/engine.hpp"

namespace asbal::deck {

struct CsvColumn {
  std::string_view name;
  std::string_view unit;     // in the deck's units (docs/deck.md)
  std::string_view meaning;
};

// The columns, in order; the first 28 are the fixed header of docs/deck.md.
std::span<const CsvColumn> csv_columns();
std::string csv_header();
// zero_cycle: the cycle of the last ZERO STRAIN (0: START), from which the strains count.
std::string csv_row(const dem::Measurement& m, int deck_line, long zero_cycle = 0);
// NAME.csv.json: the columns' names, units and meanings (a Frictionless Table Schema), which tools
// read beside the CSV; `length_unit` etc. are the deck's units.
std::string csv_schema_json(const std::string& csv_file_name);

// Appends whole rows, each written at once, so a run stopped by an error, a full disk or a signal
// leaves a valid file; writes NAME.csv.json beside it.
class CsvWriter {
 public:
  explicit CsvWriter(const std::string& path);
  void row(const dem::Measurement& m, int deck_line, long zero_cycle);
  long rows() const { return rows_; }
  const std::string& path() const { return file_.path(); }
  std::string schema_path() const { return file_.path() + ".json"; }

 private:
  AppendFile file_;
  long rows_ = 0;
};

}  // namespace asbal::deck
