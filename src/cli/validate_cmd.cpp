#include "cli/commands.hpp"

namespace asbal::cli {

void add_validate_command(CLI::App& /*app*/) {}  // not yet written

}  // namespace asbal::cli
