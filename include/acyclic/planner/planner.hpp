#pragma once
/// @file
/// The whole planner (paper Section II): P1, the guide (guide/guide_planner.hpp) over the
/// reachability condition (eq. 5), its discretisation into key root configurations, then P2, the
/// contact sequence (contact/contact_sequence_planner.hpp, Algorithms 1-3). When P2 fails the
/// guide is discarded and a new one planned with a derived seed, at most max_replans times and
/// within the time limit.
///
/// Set-up per solve (or once, Planner::prepare): the limb volumes W^k (reachability/rom_builder.hpp,
/// ROM cache) and the limb sample databases (contact/limb_sample_database.hpp, sample cache). Deterministic: the same
/// problem and seed give the same Plan, apart from Plan::timings (and apart from runs stopped by
/// the time limit).
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acyclic/contact/contact_outcome.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/termination.hpp"
#include "acyclic/planner/plan.hpp"
#include "acyclic/planner/problem.hpp"
#include "acyclic/reachability/rom_parameters.hpp"

namespace acyclic {

/// Where planning failed and the outcome counts (the paper's Table III).
struct PlanDiagnostics {
  int guides = 0;                 ///< guides planned (1 + replans)
  int keyConfiguration = -1;      ///< P2: key configuration (of the last guide) that failed, -1: none
  std::string limb;               ///< P2: limb of the failure ("" when not limb-specific)
  std::string reason;             ///< one line
  ContactOutcomeCounts outcomes;  ///< every GenerateContact / MaintainContact of every attempt
};

struct PlanResult {
  PlanStatus status = PlanStatus::GuideFailed;
  Plan plan;            ///< solved: the plan; otherwise the last attempt as far as it got
  std::string message;  ///< one line for the user
  PlanDiagnostics diagnostics;
  bool solved() const { return status == PlanStatus::Solved; }
};

/// Where a solve is, for PlannerOptions::onProgress.
struct PlanProgress {
  enum class Phase {
    SetUp,     ///< the ROMs and sample databases are ready (loaded or built)
    Guide,     ///< a guide (P1) is being planned: `attempt`
    Contacts,  ///< P2 of guide `attempt` is at key configuration `keyConfiguration` of `keyConfigurations`
    Done       ///< solve returns (`status`)
  };
  Phase phase = Phase::SetUp;
  int attempt = 0;            ///< guide attempt (0: the first guide, then the replans; Done: the last one, -1: none)
  int keyConfiguration = -1;  ///< Contacts: the key configuration about to be reached (1 ..)
  int keyConfigurations = 0;  ///< Contacts: key configurations of the attempt's guide
  int states = 0;             ///< Contacts: states of the attempt so far
  PlanStatus status = PlanStatus::Solved;  ///< Done: the outcome
  double seconds = 0;                      ///< since the run started (load and set-up included)
};
/// "set_up", "guide", "contacts", "done".
const char* toString(PlanProgress::Phase phase);

struct PlannerOptions {
  RomParameters rom;               ///< W^k built from the URDF (the shipped ROMs use the defaults)
  std::string romCacheDir;         ///< "" : defaultRomCacheDir()
  std::string sampleCacheDir;      ///< "" : defaultSampleCacheDir()
  std::uint64_t databaseSeed = 0;  ///< the sample databases are offline data: one seed for all problems
  bool progress = false;           ///< progress of ROM and database builds (core/progress.hpp)
  /// Threads building the limbs' ROMs and sample databases (0: the hardware's). The set-up is
  /// the same for any value: each limb's samples come from its own seeded stream.
  int setupThreads = 0;
  /// When the run started: the time limit (parameters.time_limit) counts from here, and the
  /// plan's timings["load"] is the time from here to solve() (the CLI sets it before loading
  /// the problem, so `total` includes loading). Unset: from the start of solve().
  std::optional<std::chrono::steady_clock::time_point> start;
  /// Cancellation (OMPL's PlannerTerminationCondition is the model, core/termination.hpp):
  /// polled by every phase (set-up builds every 16 draws, the guide search through OMPL, P2
  /// before each key configuration attempt, between guides); when it fires, solve returns
  /// PlanStatus::Stopped with the plan as far as it got, and nothing half-built is cached.
  /// Callable from the planning threads. Default: never fires.
  TerminationCondition stop;
  /// Progress of a solve (PlanProgress): set-up done, each guide, each key configuration of P2,
  /// done. Calls are serialised (never two at once) but come from the planning threads when
  /// `threads` > 1; keep it short, it runs inside the planner. Unset: none.
  std::function<void(const PlanProgress&)> onProgress;
};

struct PlannerSetup;  // acyclic/planner/planner_setup.hpp

class Planner {
 public:
  explicit Planner(PlannerOptions options = {}) : options_(std::move(options)) {}
  /// Plans `problem`. Planning failures are statuses; bad input (inconsistent problem built in
  /// code) throws InputError.
  PlanResult solve(const Problem& problem) const;
  /// The set-up of `problem` (ROM and sample caches, as solve), limbs built in parallel.
  /// @throws Interrupted when `stop` fires first (nothing partial is cached).
  std::shared_ptr<const PlannerSetup> prepare(const Problem& problem, const TerminationCondition& stop = {}) const;
  /// The termination condition of `problem`'s time limit counted from options().start (or now).
  TerminationCondition timeLimitCondition(const Problem& problem) const;
  /// Plans `problem` with a set-up from prepare (timings["setup"] = 0). @throws InputError when
  /// the set-up does not fit the problem (PlannerSetup::fits).
  PlanResult solve(const Problem& problem, const PlannerSetup& setup) const;
  const PlannerOptions& options() const { return options_; }

 private:
  PlanResult solve(const Problem& problem, const PlannerSetup& setup, double setupSeconds, double loadSeconds) const;
  PlannerOptions options_;
};

/// The result of a run stopped by its time limit before planning (during loading or set-up):
/// status time_limit, no states, timings load / setup / total.
PlanResult timeLimitResult(const Problem& problem, const std::string& where, double loadSeconds, double setupSeconds);
/// The same for any status (Stopped: PlannerOptions::stop fired before planning).
PlanResult stoppedEarly(const Problem& problem, PlanStatus status, const std::string& message, double loadSeconds,
                        double setupSeconds);

/// The seed of guide attempt `attempt` (0: the problem's seed itself).
std::uint64_t guideSeed(std::uint64_t seed, int attempt);

}  // namespace acyclic
