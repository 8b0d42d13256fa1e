#pragma once
/// @file
/// Self-contained HTML viewer of a contact plan (issue 8): one file that opens offline in any
/// browser, rendering with three.js inlined at export time (read from Debian's libjs-three).
/// It shows the scene obstacles (world meshes), the robot's collision geometry posed by
/// forward kinematics at every state of the plan (paper Section II: the sequence of states in
/// static equilibrium), the active contacts with their normals and friction cones (half-angle
/// atan(mu), paper Section V-C, eq. 7), the guide path (P1), a slider and play/pause through
/// the states, the broken/made limb of each transition and an orbit camera.
///
/// Geometry is embedded once per mesh (base64 little-endian Float32 vertices in its own frame
/// G, Uint32 triangle indices); each state stores only one pose X_WG per robot geometry
/// (7 floats: position, quaternion xyzw), so a 100-state plan stays a few MB.
/// The page format and its self-check (document title and body attributes) are described in
/// docs/viewer.md.
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/planner/plan.hpp"
#include "acyclic/planner/problem.hpp"
#include "acyclic/reachability/reachability_volumes.hpp"

namespace acyclic {

struct HtmlViewerOptions {
  /// three.js (the non-module build, e.g. three.min.js) to inline. Empty: $ACYCLIC_THREE_JS,
  /// then /usr/share/javascript/three/three.min.js, then .../three.js.
  std::string threeJsPath;
  bool frictionCones = true;  ///< show the friction cones initially (a checkbox toggles them)
  bool guide = true;          ///< show the guide path initially
  double coneHeight = 0.12;   ///< friction cone height [m]
  std::string title;          ///< page title; empty: "acyclic: PROBLEM (N states)"
  /// Reachable volumes to embed (not owned; null: none): the trunk volume W0 scaled by the
  /// problem's s (eq. 5) and every limb's W^k, posed at each state's root configuration.
  const ReachabilityVolumes* volumes = nullptr;
  bool showVolumes = false;  ///< show them initially (a checkbox toggles them)
};

/// The three.js file used for `options` (see HtmlViewerOptions::threeJsPath).
/// @throws Error naming the paths tried and the Debian package (libjs-three) when none exists.
std::string findThreeJs(const HtmlViewerOptions& options = {});

/// The viewer page as HTML text. Poses come from forwardKinematics of each state's q.
/// @throws InputError when a state's configuration does not have the robot model's size;
/// Error when three.js cannot be found.
std::string planToHtml(const Problem& problem, const Plan& plan, const HtmlViewerOptions& options = {});

/// Writes planToHtml atomically. @throws Error naming the file when it cannot be written.
void writePlanHtml(const Problem& problem, const Plan& plan, const std::string& path,
                   const HtmlViewerOptions& options = {});

}  // namespace acyclic
