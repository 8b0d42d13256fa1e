#pragma once
/// @file
/// The outcome of one contact generation or maintenance (GenerateContact / MaintainContact of
/// the paper's Algorithm 1) and their counts over a plan (Table III). Light: the planner's
/// diagnostics (planner.hpp) carry the counts without the contact layer's headers.

namespace acyclic {

enum class ContactStatus { Success, NoCandidates, Kinematic, Unsupported, Collision, Equilibrium };
/// "success", "no_candidates", "kinematic", "unsupported", "collision", "equilibrium".
const char* toString(ContactStatus status);

/// Outcome counts (the paper's Table III and its finer reasons).
struct ContactOutcomeCounts {
  long success = 0, noCandidates = 0, kinematic = 0, unsupported = 0, collision = 0, equilibrium = 0;
  void record(ContactStatus status, long n = 1);
  long total() const { return success + noCandidates + kinematic + unsupported + collision + equilibrium; }
  ContactOutcomeCounts& operator+=(const ContactOutcomeCounts& o);
};

}  // namespace acyclic
