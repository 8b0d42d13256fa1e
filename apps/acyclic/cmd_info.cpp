#include "commands.hpp"

namespace acyclic::cli {
void registerInfo(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("info", "Summary of a robot description or a scene file (YAML)");
  static std::string file;
  sub->add_option("FILE", file, "robot description (ROBOT.yaml) or scene (SCENE.yaml)");
  sub->callback([&run]() {
    run = []() {
      std::printf("acyclic info: robot and scene modules not built yet\n");
      return 2;
    };
  });
}
}  // namespace acyclic::cli
