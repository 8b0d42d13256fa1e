#include "acyclic/contact/heuristic.hpp"

#include <algorithm>
#include <cmath>

#include "acyclic/core/error.hpp"

namespace acyclic {

double ManipulabilityHeuristic::score(const LimbSampleDatabase& db, int sample, const HeuristicContext&) const {
  return db.manipulability(sample);
}

double EfortHeuristic::score(const LimbSampleDatabase& db, int sample, const HeuristicContext& c) const {
  // rho: the direction the contact should push the robot along, opposite to the motion
  // (SCENARIOS.md, Appendix B eq. 14); the normal when the root did not move.
  const double dn = c.motion.norm();
  const Vec3 rho = dn > 1e-12 ? Vec3(-c.motion / dn) : c.normal;
  const double t = rho.dot(db.jjt(sample) * rho);
  if (!(t > 1e-300)) return 0.0;  // singular along rho: nothing is transmitted
  return (c.mu * c.normal.dot(rho)) / std::sqrt(t);
}

double ReferencePostureHeuristic::score(const LimbSampleDatabase& db, int sample, const HeuristicContext&) const {
  const double* q = db.joints(sample);
  double s = 0;
  for (int j = 0; j < db.jointCount() && j < reference_.size(); ++j)
    s += (q[j] - reference_[j]) * (q[j] - reference_[j]);
  return -s;
}

const std::vector<std::string>& heuristicNames() {
  static const std::vector<std::string> names{"manipulability", "efort", "reference"};
  return names;
}

std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const LimbVector& reference, const std::string& file,
                                         const std::string& field) {
  if (name == "manipulability") return std::make_unique<ManipulabilityHeuristic>();
  if (name == "efort") return std::make_unique<EfortHeuristic>();
  if (name == "reference") return std::make_unique<ReferencePostureHeuristic>(reference);
  checkHeuristicName(name, file, field);  // throws: not one of the three
  return nullptr;
}

void checkHeuristicName(const std::string& name, const std::string& file, const std::string& field) {
  const std::vector<std::string>& names = heuristicNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return;
  std::string allowed;
  for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError(file, field, "unknown heuristic '" + name + "', expected one of: " + allowed);
}

}  // namespace acyclic
