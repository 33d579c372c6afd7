// asbal: the command-line program over the asbal library.
#include <cstdio>
#include <exception>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/validators.hpp"

int main(int argc, char** argv) {
  CLI::App app{"asbal — discrete-element simulation of hot mix asphalt (after K.G. Chang's ASBAL, 1995)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "asbal 0.1.0");

  auto* rheology = app.add_subcommand(
      "rheology", "Binder rheology: viscoelastic elements, master curves, shift factors, Prony/Burgers fits");
  rheology->require_subcommand(1);
  asbal::cli::add_rheology_element_commands(*rheology);
  asbal::cli::add_rheology_binder_commands(*rheology);
  asbal::cli::add_run_command(app);
  asbal::cli::add_post_command(app);
  asbal::cli::add_bench_command(app);
  asbal::cli::add_validate_command(app);
  asbal::cli::add_specimen_command(app);
  asbal::cli::add_lab_command(app);
  asbal::cli::add_sweep_command(app);
  asbal::cli::refuse_non_finite(*rheology);
  asbal::cli::refuse_non_finite(*app.get_subcommand("specimen"));
  asbal::cli::refuse_non_finite(*app.get_subcommand("lab"));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    fmt::print(stderr, "asbal: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
