#include "cli/commands.hpp"

namespace asbal::cli {

void add_rheology_element_commands(CLI::App& /*rheology*/) {}  // not yet written

}  // namespace asbal::cli
