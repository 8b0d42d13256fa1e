// acyclic command-line planner. Exit codes: 0 success, 1 planning failure, 2 bad input
// (one line on stderr naming the file, the field and what was expected).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/log.hpp"
#include "commands.hpp"

namespace acyclic::cli {

std::string dataDir() {
  if (const char* env = std::getenv("ACYCLIC_DATA_DIR")) return env;
  std::error_code ec;
  if (std::filesystem::is_directory(ACYCLIC_SOURCE_DATA_DIR, ec)) return ACYCLIC_SOURCE_DATA_DIR;
  return ACYCLIC_INSTALL_DATA_DIR;
}

namespace {
// A message as one line of bounded length.
std::string oneLine(const std::string& text) {
  std::string out = quoteCapped(text, 2 * limits::kMaxMessageLength);
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}

int outOfMemory() {
  // An input within the resource policy that still needs more memory than there is: a clear
  // failure (exit 1), not an internal error.
  std::fprintf(stderr,
               "acyclic: error: out of memory (the input needs more memory than is available; see the resource "
               "policy in docs/reliability.md)\n");
  return 1;
}
}  // namespace

}  // namespace acyclic::cli

int main(int argc, char** argv) {
  using namespace acyclic;
  using cli::oneLine;
  using cli::outOfMemory;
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
  cli::registerExport(app, run);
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
    // The first word that is not an option names the subcommand: say so when it is unknown
    // (CLI11 would report "The following argument was not expected").
    for (int i = 1; i < argc; ++i) {
      const std::string word = argv[i];
      if (word.empty() || word[0] == '-') continue;
      bool known = false;
      std::string names;
      for (const CLI::App* sub : app.get_subcommands({})) {
        known |= sub->get_name() == word;
        names += (names.empty() ? "" : ", ") + sub->get_name();
      }
      if (!known) {
        std::fprintf(stderr, "acyclic: error: unknown subcommand '%s' (expected one of: %s; see 'acyclic --help')\n",
                     quoteCapped(word, 100).c_str(), names.c_str());
        return 2;
      }
      break;
    }
    std::fprintf(stderr, "acyclic: error: %s (see 'acyclic --help')\n",
                 quoteCapped(e.what(), limits::kMaxMessageLength).c_str());
    return 2;
  }
  setLogLevel(verbosity >= 2 ? LogLevel::Debug : verbosity == 1 ? LogLevel::Info : LogLevel::Warn);
  try {
    return run ? run() : 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "acyclic: error: %s\n", oneLine(e.what()).c_str());
    return 2;
  } catch (const Error& e) {
    std::fprintf(stderr, "acyclic: error: %s\n", oneLine(e.what()).c_str());
    return 1;
  } catch (const std::bad_alloc&) {
    return outOfMemory();
  } catch (const std::length_error&) {  // a container asked for more than max_size()
    return outOfMemory();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "acyclic: internal error: %s\n", e.what());
    return 3;
  }
}
