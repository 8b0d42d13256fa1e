// acyclic command-line planner. Exit codes: 0 success, 1 planning failure, 2 bad input
// (one line on stderr naming the file, the field and what was expected).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>

#include "acyclic/core/error.hpp"
#include "acyclic/core/log.hpp"
#include "commands.hpp"

namespace acyclic::cli {

std::string dataDir() {
  if (const char* env = std::getenv("ACYCLIC_DATA_DIR")) return env;
  std::error_code ec;
  if (std::filesystem::is_directory(ACYCLIC_SOURCE_DATA_DIR, ec)) return ACYCLIC_SOURCE_DATA_DIR;
  return ACYCLIC_INSTALL_DATA_DIR;
}

}  // namespace acyclic::cli

int main(int argc, char** argv) {
  using namespace acyclic;
  CLI::App app{"acyclic: acyclic multi-contact planner for legged robots (Tonneau et al., T-RO 2018)", "acyclic"};
  app.set_version_flag("--version", std::string("acyclic ") + ACYCLIC_VERSION);
  int verbosity = 0;
  app.add_flag("-v,--verbose", verbosity, "More output on stderr (-v info, -vv debug)");
  app.require_subcommand(1);
  app.fallthrough();

  cli::Runner run;
  cli::registerInfo(app, run);
  cli::registerEquilibrium(app, run);
  cli::registerRom(app, run);
  cli::registerVerify(app, run);
  cli::registerPlan(app, run);
  cli::registerBench(app, run);
  cli::registerView(app, run);
  cli::registerCalibrate(app, run);
  cli::registerCache(app, run);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "acyclic: error: %s (see 'acyclic --help')\n", e.what());
    return 2;
  }
  setLogLevel(verbosity >= 2 ? LogLevel::Debug : verbosity == 1 ? LogLevel::Info : LogLevel::Warn);
  try {
    return run ? run() : 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "acyclic: error: %s\n", e.what());
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "acyclic: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "acyclic: internal error: %s\n", e.what());
    return 3;
  }
}
