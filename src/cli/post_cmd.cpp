// asbal post NAME.csv: dissertation-style figures from a run's time series.
#include <memory>
#include <string>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "deck/post.hpp"

namespace asbal::cli {

void add_post_command(CLI::App& app) {
  struct Args {
    std::string csv;
    deck::PostOptions o;
  };
  auto args = std::make_shared<Args>();
  auto* post = app.add_subcommand("post", "Figures (PNG and SVG) from a run's NAME.csv: deviatoric stress, volumetric "
                                          "strain, VMA and coordination number, contact counts");
  post->add_option("csv", args->csv, "the run's NAME.csv")->required()->check(CLI::ExistingFile);
  post->add_option("--out", args->o.out_dir, "directory for the figures (default: the CSV's)");
  post->add_flag("--axial", args->o.axial, "axial strain (-e33) on the x axis instead of deviatoric strain");
  post->add_option("--from-cycle", args->o.from_cycle, "only rows at or after this cycle (default: from the last ZERO STRAIN, the CSV's zero_cycle)")
      ->check(CLI::NonNegativeNumber);
  post->callback([args] {
    auto files = deck::post_figures(args->csv, args->o);
    for (const auto& f : files) fmt::print("{}\n", f);
  });
}

}  // namespace asbal::cli
