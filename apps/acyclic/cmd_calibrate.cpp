// `acyclic calibrate PROBLEM.yaml [--scales 1,1.1,...] [--samples N] [--seed N] [--json FILE]`:
// the calibration of s of the reachability condition (paper Table I, planner/calibration.hpp):
// sensitivity and specificity per s over N root configurations drawn in the problem's bounds,
// as a Markdown table on stdout and, with --json, as JSON. Progress on a terminal. Exit 0, or
// 2 on bad input.
#include <nlohmann/json.hpp>

#include <cstdio>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/calibration.hpp"
#include "commands.hpp"

namespace acyclic::cli {

void registerCalibrate(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand(
      "calibrate",
      "Calibrate s of the reachability condition (paper Table I): sensitivity and specificity per s over random "
      "root configurations in the problem's bounds");
  static std::string problemFile, jsonFile, scales = "1,1.1,1.15,1.2,1.25,1.5";
  static int samples = 10000;
  static std::uint64_t seed = 0;
  sub->add_option("PROBLEM", problemFile, "problem file (YAML): robot, scene, bounds, limbs, required limbs")
      ->required();
  sub->add_option("--scales", scales, "comma-separated values of s, each >= 1")->capture_default_str();
  sub->add_option("--samples", samples, "root configurations drawn uniformly in the problem's bounds (paper: 10000)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  sub->add_option("--seed", seed, "seed of the root configurations")->capture_default_str()->check(SeedValidator());
  sub->add_option("--json", jsonFile, "also write the results as JSON to this file");
  sub->footer(
      "Ground truth per configuration: reference posture at the root, trunk collision-free, and GenerateContact "
      "places a kinematically valid, supported, collision-free contact for every required limb in turn (any one "
      "planned limb when the problem requires none; equilibrium counted apart). Sensitivity = share of the "
      "configurations satisfying eq. 5 with s "
      "for which a contact configuration is generated; specificity = share of the others for which none is. "
      "See docs/reachability.md.");
  sub->callback([&run]() {
    run = []() {
      if (!jsonFile.empty()) checkWritable(jsonFile, "--json");
      CalibrationOptions options;
      options.scales.clear();
      std::size_t at = 0;
      while (at <= scales.size()) {
        const std::size_t comma = std::min(scales.find(',', at), scales.size());
        const std::string item = scales.substr(at, comma - at);
        std::size_t used = 0;
        double v = 0;
        try {
          v = std::stod(item, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (item.empty() || used != item.size())
          throw InputError("--scales", "scales", "expected comma-separated numbers, got '" + scales + "'");
        if (!(v >= 1.0)) throw InputError("--scales", "scales", "expected values >= 1, got " + item);
        options.scales.push_back(v);
        at = comma + 1;
      }
      options.samples = samples;
      options.seed = seed;
      options.progress = true;
      options.planner.progress = true;
      const Problem problem = loadProblem(problemFile);
      const CalibrationResult r = calibrate(problem, options);
      std::printf(
          "%s: %d root configurations (seed %llu), %ld with a contact configuration generated (%ld of them also in "
          "robust static equilibrium; %ld rejected for a trunk collision), %.1f s\n\n",
          r.problem.c_str(), r.samples, static_cast<unsigned long long>(r.seed), r.generated, r.inEquilibrium,
          r.trunkCollisions, r.seconds);
      std::printf("| s |");
      for (const CalibrationRow& row : r.rows) std::printf(" %g |", row.scale);
      std::printf("\n|---|");
      for (std::size_t i = 0; i < r.rows.size(); ++i) std::printf("---|");
      std::printf("\n| sensitivity |");
      for (const CalibrationRow& row : r.rows) std::printf(" %.1f%% |", 100 * row.sensitivity());
      std::printf("\n| specificity |");
      for (const CalibrationRow& row : r.rows) std::printf(" %.1f%% |", 100 * row.specificity());
      std::printf("\n| in C_reach (generated) |");
      for (const CalibrationRow& row : r.rows) std::printf(" %ld (%ld) |", row.inReach, row.generatedInReach);
      std::printf("\n| outside (none generated) |");
      for (const CalibrationRow& row : r.rows) std::printf(" %ld (%ld) |", row.outOfReach, row.noneOutOfReach);
      std::printf("\n| outside but generated: W0 hits / limbs miss |");
      for (const CalibrationRow& row : r.rows)
        std::printf(" %ld / %ld |", row.generatedTrunkCollision, row.generatedNoLimbTouch);
      std::printf(
          "\n| in C_reach but none generated: trunk hits / no candidates / kinematic / unsupported / collision |");
      for (const CalibrationRow& row : r.rows)
        std::printf(" %ld / %ld / %ld / %ld / %ld |", row.missedTrunkCollision, row.missed.noCandidates,
                    row.missed.kinematic, row.missed.unsupported, row.missed.collision);
      std::printf("\n");
      if (!jsonFile.empty()) {
        nlohmann::ordered_json j;
        j["problem"] = r.problem;
        j["problem_file"] = problemFile;
        j["samples"] = r.samples;
        j["seed"] = r.seed;
        j["generated"] = r.generated;
        j["in_equilibrium"] = r.inEquilibrium;
        j["trunk_collisions"] = r.trunkCollisions;
        j["rows"] = nlohmann::ordered_json::array();
        for (const CalibrationRow& row : r.rows)
          j["rows"].push_back({{"scale", row.scale},
                               {"in_reach", row.inReach},
                               {"generated_in_reach", row.generatedInReach},
                               {"out_of_reach", row.outOfReach},
                               {"none_out_of_reach", row.noneOutOfReach},
                               {"generated_out_trunk_collision", row.generatedTrunkCollision},
                               {"generated_out_no_limb_touch", row.generatedNoLimbTouch},
                               {"missed_in_reach",
                                {{"trunk_collision", row.missedTrunkCollision},
                                 {"no_candidates", row.missed.noCandidates},
                                 {"kinematic", row.missed.kinematic},
                                 {"unsupported", row.missed.unsupported},
                                 {"collision", row.missed.collision}}},
                               {"sensitivity", row.sensitivity()},
                               {"specificity", row.specificity()}});
        j["seconds"] = r.seconds;
        writeFileAtomic(jsonFile, j.dump(1) + "\n");
        std::printf("\nwritten to %s\n", jsonFile.c_str());
      }
      return 0;
    };
  });
}

}  // namespace acyclic::cli
