// asbal sweep SPEC [...]: the sweep runner of the Python module, `python3 -m asbal.sweep`, run with the
// interpreter the module was built for and the module found beside this program (the build tree's
// python/ or the install prefix's), so that `asbal sweep` works wherever `asbal` does.
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "cli/commands.hpp"

namespace asbal::cli {

namespace fs = std::filesystem;

namespace {

#ifdef ASBAL_PYTHON_EXECUTABLE
[[noreturn]] void exec_sweep(const std::vector<std::string>& args) {
  std::error_code ec;
  const fs::path bin = fs::read_symlink("/proc/self/exe", ec).parent_path();
  for (const fs::path& dir : {bin / "python", bin.parent_path() / ASBAL_PYTHON_INSTALL_DIR}) {
    if (!ec && fs::exists(dir / "asbal" / "sweep.py")) {
      const char* old = std::getenv("PYTHONPATH");
      const std::string path = dir.string() + (old && *old ? std::string(":") + old : std::string());
      setenv("PYTHONPATH", path.c_str(), 1);
      break;
    }
  }
  std::vector<std::string> argv_s = {ASBAL_PYTHON_EXECUTABLE, "-m", "asbal.sweep"};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  throw std::runtime_error(fmt::format("sweep: cannot run {}: {}", ASBAL_PYTHON_EXECUTABLE, std::strerror(errno)));
}
#else
[[noreturn]] void exec_sweep(const std::vector<std::string>&) {
  throw std::runtime_error("sweep: this asbal was built without its Python module (ASBAL_PYTHON=OFF); "
                           "build with -DASBAL_PYTHON=ON, or run python3 -m asbal.sweep");
}
#endif

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto* s = app.add_subcommand("sweep", "Run a parameter sweep on Dask: python3 -m asbal.sweep SPEC "
                                        "[--scheduler tcp://HOST:PORT] ... (docs/python.md; sweep --help)");
  s->prefix_command();  // every argument after `sweep`, --help included, is the runner's
  s->set_help_flag();
  s->callback([s] { exec_sweep(s->remaining()); });
}

}  // namespace asbal::cli
