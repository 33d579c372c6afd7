// docs/validation.md and its figures from a Validation: every result beside the published one
// (the published values, kept in report.cpp), the dissertation's figures redrawn from asbal's runs, and the
// hand-written discussion (validation/discussion.md) included as it is.
#pragma once

#include <string>
#include <vector>

#include "validation/validate.hpp"

namespace asbal::validation {

struct ReportFiles {
  std::string markdown;              // out_dir/validation.md
  std::vector<std::string> figures;  // out_dir/validation/*.png and *.svg
};

// `total_seconds`: how long the whole validation took up to the report (printed in it); the
// figures' own time is added. Files are written to temporary names and renamed.
ReportFiles write_report(const Validation& v, double total_seconds);

// The figures alone (report_figures.cpp); returns the files written.
std::vector<std::string> write_figures(const Validation& v, const std::string& figure_dir);

}  // namespace asbal::validation
