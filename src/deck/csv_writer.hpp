// NAME.csv: the time series of a run, one row per PRINT (and per SERIES interval) and one at the end.
#pragma once

#include <cstdio>
#include <span>
#include <string>
#include <string_view>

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
std::string csv_row(const dem::Measurement& m, int deck_line);

// Appends rows, flushing each, so a run stopped by an error leaves a valid file.
class CsvWriter {
 public:
  explicit CsvWriter(const std::string& path);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  void row(const dem::Measurement& m, int deck_line);
  long rows() const { return rows_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  long rows_ = 0;
};

}  // namespace asbal::deck
