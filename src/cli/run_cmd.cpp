#include "cli/commands.hpp"

namespace asbal::cli {

void add_run_command(CLI::App& /*app*/) {}  // not yet written

}  // namespace asbal::cli
