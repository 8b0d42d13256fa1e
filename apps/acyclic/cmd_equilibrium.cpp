#include "commands.hpp"

namespace acyclic::cli {
// Placeholder until the equilibrium module lands: refuses with exit 2 rather than pretending.
void registerEquilibrium(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("equilibrium", "Robust static equilibrium of contact cases (JSON)");
  static std::string file;
  sub->add_option("CASES", file, "cases file in the format of shared/equilibrium/cases.json")->required();
  sub->callback([&run]() {
    run = []() {
      std::fprintf(stderr, "acyclic: error: equilibrium is not built yet\n");
      return 2;
    };
  });
}
}  // namespace acyclic::cli
