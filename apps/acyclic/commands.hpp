#pragma once
// Subcommands of the acyclic CLI. Each registers itself on the app and sets `run`, which
// returns the exit code: 0 success, 1 planning failure, 2 bad input.
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>

namespace acyclic::cli {

using Runner = std::function<int()>;

/// A 64-bit seed given on the command line: decimal digits only, at most 2^64 - 1 (CLI11 would
/// read "-5" as 18446744073709551611 and clamp 99999999999999999999).
inline CLI::Validator SeedValidator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        if (s.empty() || s.size() > 20 || s.find_first_not_of("0123456789") != std::string::npos)
          return "expected a seed: an integer in [0, 18446744073709551615], got '" + s.substr(0, 40) + "'";
        errno = 0;
        std::strtoull(s.c_str(), nullptr, 10);
        if (errno == ERANGE) return "seed " + s + " is above 18446744073709551615 (2^64 - 1)";
        return std::string();
      },
      "SEED");
}

/// A finite number in (0, max] (CLI::PositiveNumber lets "nan" through).
inline CLI::Validator FinitePositive(double max) {
  return CLI::Validator(
      [max](std::string& s) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || !std::isfinite(v) || !(v > 0) || v > max) {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%g", max);
          return "expected a finite number in (0, " + std::string(buf) + "], got '" + s.substr(0, 40) + "'";
        }
        return std::string();
      },
      "POSITIVE");
}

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
void registerExport(CLI::App& app, Runner& run);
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
/// Prints the contact outcome counts of a run and, when it failed, why and at which key
/// configuration (`guide` follows its number: "" or " of the new guide").
void printOutcomes(const PlanResult& r, const char* guide);
}  // namespace cli
}  // namespace acyclic
