#pragma once
// Subcommands of the acyclic CLI. Each registers itself on the app and sets `run`, which
// returns the exit code: 0 success, 1 planning failure, 2 bad input.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>

namespace acyclic::cli {

using Runner = std::function<int()>;

/// Where the robots/scenes/problems shipped with acyclic live (source tree when run from
/// the build tree, the installed share/acyclic otherwise, or $ACYCLIC_DATA_DIR).
std::string dataDir();

void registerInfo(CLI::App& app, Runner& run);
void registerEquilibrium(CLI::App& app, Runner& run);
void registerRom(CLI::App& app, Runner& run);
void registerVerify(CLI::App& app, Runner& run);
void registerPlan(CLI::App& app, Runner& run);
void registerBench(CLI::App& app, Runner& run);
void registerView(CLI::App& app, Runner& run);
void registerCalibrate(CLI::App& app, Runner& run);
void registerCache(CLI::App& app, Runner& run);

}  // namespace acyclic::cli

namespace acyclic {
struct Problem;
struct PlanResult;
struct PlannerSetup;
namespace cli {
/// The plan file of edit `n` (1-based) beside `planPath`: "x.json" -> "x.editN.json".
std::string editPlanPath(const std::string& planPath, int n);
/// `acyclic plan` of a problem with scene edits, after the first plan `first` was written to
/// `planPath`: each edit applied at its state and a replan from it (planner/replanning.hpp),
/// every plan written, with the set-up `setup` the first plan was solved with.
/// @return 0 when every plan is solved, 1 otherwise.
int runEdits(Problem& problem, const PlanResult& first, const std::string& planPath, const std::string& html,
             std::shared_ptr<const PlannerSetup> setup);
}  // namespace cli
}  // namespace acyclic
