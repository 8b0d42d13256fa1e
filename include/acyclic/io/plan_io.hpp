#pragma once
/// @file
/// Plan files (JSON; format in docs/plan-format.md). Writing is atomic (temporary file +
/// rename): a failed or interrupted write leaves the previous file intact.
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/planner/plan.hpp"
#include "acyclic/planner/problem.hpp"
#include "acyclic/robot/robot_model.hpp"

namespace acyclic {

/// The plan as JSON text (configurations written as joint name → value maps of `model`).
/// Numbers are written with round-trip precision, keys in a fixed order: the same plan gives
/// the same text byte for byte.
std::string planToJson(const Plan& plan, const RobotModel& model);
/// Writes planToJson atomically. @throws Error naming the file when it cannot be written.
void writePlan(const Plan& plan, const RobotModel& model, const std::string& path);
/// writePlan with `problem`'s robot model.
void writePlan(const Plan& plan, const Problem& problem, const std::string& path);

/// Reads a plan file against a robot model (configurations by joint name).
/// @throws InputError naming the file and field: malformed JSON, missing fields, unknown
/// joints, non-finite numbers, a configuration missing a joint.
Plan readPlan(const std::string& path, const RobotModel& model);
Plan readPlanFromString(const std::string& text, const std::string& name, const RobotModel& model);
/// readPlan against `problem`'s robot, also checking that every root (states, guide, key
/// configurations) has as many extra root joint values as the robot has extra root joints.
/// @throws InputError naming the file and field when the plan does not fit the problem.
Plan readPlan(const std::string& path, const Problem& problem);

/// A plan file's motion as a table (docs/plan-format.md, "Motion"), read without the robot:
/// one row per sample, `time` (k dt, s) then the `configuration` entries.
struct MotionTable {
  double dt = 0;
  std::vector<std::string> columns;  ///< "time", then the configuration names
  std::vector<std::vector<double>> rows;
};
/// @throws InputError naming the file and field: not a plan, no `motion` section (a plan made
/// without parameters.motion), rows of the wrong size, non-finite numbers.
MotionTable readMotionTable(const std::string& text, const std::string& name);
/// The table as CSV: a header line, then one line per sample (round-trip precision).
std::string motionTableCsv(const MotionTable& table);

}  // namespace acyclic
