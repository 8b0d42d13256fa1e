// Python bindings of acyclic (pybind11): module `acyclic`. Documented in docs/python.md.
//
// Ownership: a Problem is held by a shared_ptr and shares its robot description and scene with
// its copies (Problem.copy()); the Python objects of its parameters and scene keep it alive.
// Every call that plans, verifies or loads files releases the GIL, so Python threads planning
// different problems (or seeds) run in parallel; a problem's scene must not be edited while
// another thread plans on it (Scene's rule: edits never run concurrently with queries).
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl_bind.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/equilibrium/contact_set.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"
#include "acyclic/io/plan_io.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/planner_setup.hpp"
#include "acyclic/planner/replanning.hpp"
#include "acyclic/planner/verify.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_edit.hpp"
#include "acyclic/scene/scene_io.hpp"

namespace py = pybind11;
using namespace acyclic;

// States and contacts are Python sequences over the C++ vectors (r.states[i] is a view, not a
// copy of the whole plan).
PYBIND11_MAKE_OPAQUE(std::vector<acyclic::PlanState>)
PYBIND11_MAKE_OPAQUE(std::vector<acyclic::PlanContact>)

namespace {

using ProblemPtr = std::shared_ptr<Problem>;

/// Quaternion from Python's [x, y, z, w] (the project's order everywhere).
Quat pyQuatXyzw(const Eigen::Vector4d& q) {
  const double n = q.norm();
  if (!std::isfinite(n) || n < 1e-9) throw InputError("", "orientation", "expected a non-zero quaternion [x, y, z, w]");
  return Quat(q[3], q[0], q[1], q[2]).normalized();
}
Eigen::Vector4d xyzw(const Quat& q) { return Eigen::Vector4d(q.x(), q.y(), q.z(), q.w()); }

Iso3 poseFrom(const Vec3& position, const std::optional<Eigen::Vector4d>& orientation) {
  Iso3 X = Iso3::Identity();
  X.translation() = position;
  if (orientation) X.linear() = pyQuatXyzw(*orientation).toRotationMatrix();
  return X;
}

const char* obstacleKind(ObstacleKind k) {
  switch (k) {
    case ObstacleKind::Box:
      return "box";
    case ObstacleKind::Cylinder:
      return "cylinder";
    default:
      return "mesh";
  }
}

LogLevel levelFromString(const std::string& s) {
  if (s == "quiet") return LogLevel::Quiet;
  if (s == "warn") return LogLevel::Warn;
  if (s == "info") return LogLevel::Info;
  if (s == "debug") return LogLevel::Debug;
  throw InputError("", "level", "expected 'quiet', 'warn', 'info' or 'debug', got '" + s + "'");
}

/// The problem to plan: `p` itself, or a copy (sharing robot and scene) with another seed /
/// time limit, so that the caller's object is left as it was.
Problem planProblem(const Problem& p, std::optional<std::uint64_t> seed, std::optional<double> timeLimit) {
  Problem q = p;
  if (seed) q.parameters.seed = *seed;
  if (timeLimit) {
    if (!(*timeLimit > 0) || !std::isfinite(*timeLimit))
      throw InputError("", "time_limit", "expected a positive number of seconds");
    q.parameters.timeLimit = *timeLimit;
  }
  return q;
}

/// A Python log handler: calls the function with the GIL held; its exceptions are reported as
/// unraisable (they must not unwind through the planner). Destroyed with the GIL held.
struct PythonLogCallback {
  std::shared_ptr<py::function> fn;
  explicit PythonLogCallback(py::function f)
      : fn(new py::function(std::move(f)), [](py::function* p) {
          if (Py_IsInitialized()) {
            py::gil_scoped_acquire gil;
            delete p;
          }
        }) {}
  void operator()(LogLevel level, const std::string& message) const {
    if (!Py_IsInitialized()) return;
    py::gil_scoped_acquire gil;
    try {
      (*fn)(toString(level), message);
    } catch (py::error_already_set& e) {
      e.discard_as_unraisable("acyclic log handler");
    }
  }
};

}  // namespace

PYBIND11_MODULE(acyclic, m) {
  m.doc() =
      "acyclic: acyclic multi-contact plans for legged robots (Tonneau et al., T-RO 2018).\n\n"
      "p = acyclic.load_problem('data/problems/hyq_rubble.yaml'); p.parameters.seed = 3\n"
      "r = acyclic.plan(p)  # r.status, r.states[i].q (numpy), r.states[i].contacts, r.timings\n"
      "acyclic.verify(p, r.plan).ok\n\n"
      "Documented in docs/python.md. Planning, verifying and loading release the GIL.";
#ifdef ACYCLIC_VERSION
  m.attr("__version__") = ACYCLIC_VERSION;
#endif

  // ---- errors: acyclic.Error (RuntimeError) and acyclic.InputError (Error) with file / field / message
  static py::exception<Error> errorType(m, "Error", PyExc_RuntimeError);
  static py::exception<InputError> inputErrorType(m, "InputError", errorType.ptr());
  errorType.doc() = "A failure inside acyclic (not bad input): a file that cannot be written, ...";
  inputErrorType.doc() =
      "Bad input: a file, field or value the user gave. Attributes: file, field, message (str; empty when "
      "unknown); str(e) is 'FILE: FIELD: MESSAGE' as the CLI prints it.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object inst = py::handle(inputErrorType.ptr())(py::str(e.what()));
      inst.attr("file") = e.file();
      inst.attr("field") = e.field();
      inst.attr("message") = e.message();
      PyErr_SetObject(inputErrorType.ptr(), inst.ptr());
    } catch (const Error& e) {
      PyErr_SetString(errorType.ptr(), e.what());
    }
  });

  // ---- logging
  m.def(
      "set_log_level", [](const std::string& level) { setLogLevel(levelFromString(level)); }, py::arg("level"),
      "Log level of the library: 'quiet' (default), 'warn', 'info' or 'debug'.");
  m.def(
      "log_level", []() { return std::string(toString(logLevel())); }, "The current log level (str).");
  m.def(
      "set_log_handler",
      [](std::optional<py::function> fn) {
        std::shared_ptr<LogHandler> h;
        if (fn) h = std::make_shared<CallbackLogHandler>(PythonLogCallback(std::move(*fn)));
        py::gil_scoped_release nogil;  // a planning thread may hold the log mutex, waiting for the GIL
        setLogHandler(std::move(h));
      },
      py::arg("handler"),
      "Sends the library's log messages to handler(level: str, message: str) instead of stderr, called with the GIL "
      "held, one call at a time, from the thread that logs. None drops every message; use_default_log_handler() "
      "restores stderr. Messages above log_level() are not sent.");
  m.def(
      "use_default_log_handler",
      []() {
        py::gil_scoped_release nogil;
        setLogHandler(defaultLogHandler());
      },
      "Restores the default log handler (one line per message on stderr).");
  // The Python handler must not outlive the interpreter.
  py::module_::import("atexit").attr("register")(py::cpp_function([]() {
    py::gil_scoped_release nogil;
    setLogHandler(defaultLogHandler());
  }));

  // ---- robots
  py::class_<RobotDescription, std::shared_ptr<RobotDescription>>(
      m, "Robot", "A robot description (URDF + limbs, docs/robot-description.md). Read-only.")
      .def_property_readonly("name", [](const RobotDescription& r) { return r.name; })
      .def_property_readonly("file", [](const RobotDescription& r) { return r.file; })
      .def_property_readonly("urdf", [](const RobotDescription& r) { return r.urdfPath; })
      .def_property_readonly(
          "nq", [](const RobotDescription& r) { return r.model.nq(); }, "configuration size")
      .def_property_readonly(
          "limbs",
          [](const RobotDescription& r) {
            std::vector<std::string> names;
            for (const Limb& l : r.limbs) names.push_back(l.name);
            return names;
          },
          "limb names, in the description's order")
      .def_property_readonly(
          "joints",
          [](const RobotDescription& r) {
            std::vector<std::string> names;
            for (int j = 0; j < r.model.njoints(); ++j) names.push_back(r.model.joint(j).name);
            return names;
          },
          "joint names (joint 0 is the root joint)")
      .def_property_readonly(
          "default_configuration", [](const RobotDescription& r) { return VecX(r.defaultConfiguration()); },
          "q of the default reference posture (numpy, size nq): [x y z qx qy qz qw, joints]")
      .def(
          "posture", [](const RobotDescription& r, const std::string& name) { return VecX(r.posture(name).q); },
          py::arg("name"), "q of a named reference posture (numpy)")
      .def("__repr__", [](const RobotDescription& r) {
        return "<acyclic.Robot '" + r.name + "', nq " + std::to_string(r.model.nq()) + ", " +
               std::to_string(r.limbs.size()) + " limbs>";
      });
  m.def(
      "load_robot",
      [](const std::string& path) {
        py::gil_scoped_release nogil;
        return std::make_shared<RobotDescription>(loadRobotDescription(path));
      },
      py::arg("path"), "Loads a robot description (YAML beside a URDF). Raises InputError on bad input.");

  // ---- scenes
  py::class_<Obstacle>(m, "Obstacle", "One obstacle of a scene (a copy: edit the scene through Scene methods).")
      .def_property_readonly("name", &Obstacle::name)
      .def_property_readonly("kind", [](const Obstacle& o) { return std::string(obstacleKind(o.kind())); })
      .def_property_readonly(
          "size", [](const Obstacle& o) { return Vec3(o.primitiveSize()); },
          "box: full size; cylinder: (2r, 2r, length); mesh: size of the local bounds")
      .def_property_readonly(
          "position", [](const Obstacle& o) { return Vec3(o.pose().translation()); }, "X_WO translation (numpy)")
      .def_property_readonly(
          "orientation", [](const Obstacle& o) { return xyzw(Quat(o.pose().linear())); },
          "X_WO rotation as a quaternion [x, y, z, w] (numpy)")
      .def_property_readonly("triangles", &Obstacle::triangleCount)
      .def_property_readonly(
          "bounds", [](const Obstacle& o) { return std::make_pair(Vec3(o.bounds().min()), Vec3(o.bounds().max())); },
          "world bounds (min, max)")
      .def_property_readonly("contact", &Obstacle::contact, "usable as a contact surface");
  py::class_<Scene, std::shared_ptr<Scene>>(
      m, "Scene",
      "The obstacles the robot moves among (docs/scene-format.md). Edits (add_box, add_cylinder, move, remove) "
      "update the broad phase incrementally; then replan from a state (acyclic.replan). Do not edit a scene while "
      "another thread plans on it.")
      .def(py::init([]() { return std::make_shared<Scene>(); }), "An empty scene.")
      .def("__len__", &Scene::size)
      .def("__contains__", &Scene::contains)
      .def_property_readonly(
          "names",
          [](const Scene& s) {
            std::vector<std::string> names;
            for (std::size_t i = 0; i < s.size(); ++i) names.push_back(s.obstacle(i).name());
            return names;
          },
          "obstacle names in index order")
      .def(
          "obstacle", [](const Scene& s, const std::string& name) { return Obstacle(s.obstacle(name)); },
          py::arg("name"), "The named obstacle (a copy). Raises InputError for an unknown name.")
      .def(
          "add_box",
          [](Scene& s, const std::string& name, const Vec3& size, const Vec3& position,
             const std::optional<Eigen::Vector4d>& orientation, std::optional<double> friction, bool contact) {
            Obstacle o = Obstacle::box(name, size, poseFrom(position, orientation));
            o.setFriction(friction);
            o.setContact(contact);
            applyEdit(s, SceneEdit::add(std::move(o)));
          },
          py::arg("name"), py::arg("size"), py::arg("position"), py::arg("orientation") = py::none(),
          py::arg("friction") = py::none(), py::arg("contact") = true,
          "Adds a box of full size `size` centred at `position` (orientation: quaternion [x, y, z, w]). Raises "
          "InputError for a duplicate name or a bad size.")
      .def(
          "add_cylinder",
          [](Scene& s, const std::string& name, double radius, double length, const Vec3& position,
             const std::optional<Eigen::Vector4d>& orientation, std::optional<double> friction, bool contact) {
            Obstacle o = Obstacle::cylinder(name, radius, length, poseFrom(position, orientation));
            o.setFriction(friction);
            o.setContact(contact);
            applyEdit(s, SceneEdit::add(std::move(o)));
          },
          py::arg("name"), py::arg("radius"), py::arg("length"), py::arg("position"),
          py::arg("orientation") = py::none(), py::arg("friction") = py::none(), py::arg("contact") = true,
          "Adds a cylinder along its z axis, centred at `position`.")
      .def(
          "move",
          [](Scene& s, const std::string& name, const Vec3& position,
             const std::optional<Eigen::Vector4d>& orientation) {
            const Quat q = orientation ? pyQuatXyzw(*orientation) : Quat(s.obstacle(name).pose().linear());
            Iso3 X = Iso3::Identity();
            X.linear() = q.toRotationMatrix();
            X.translation() = position;
            applyEdit(s, SceneEdit::move(name, X));
          },
          py::arg("name"), py::arg("position"), py::arg("orientation") = py::none(),
          "Moves an obstacle to a new pose (orientation kept when not given).")
      .def(
          "remove", [](Scene& s, const std::string& name) { applyEdit(s, SceneEdit::remove(name)); }, py::arg("name"),
          "Removes an obstacle. Raises InputError for an unknown name.")
      .def(
          "copy", [](const Scene& s) { return std::make_shared<Scene>(s.clone()); },
          "A copy to edit (obstacles copied, their bounding-volume hierarchies shared).")
      .def("__repr__", [](const Scene& s) {
        return "<acyclic.Scene, " + std::to_string(s.size()) + " obstacles, " + std::to_string(s.triangleCount()) +
               " triangles>";
      });
  m.def(
      "load_scene",
      [](const std::string& path) {
        py::gil_scoped_release nogil;
        return std::make_shared<Scene>(loadScene(path));
      },
      py::arg("path"), "Loads a scene file (YAML, docs/scene-format.md).");

  // ---- problems
  py::class_<ProblemParameters>(m, "Parameters",
                                "Planner parameters of a problem (docs/problem-format.md, `parameters:`).")
      .def_readwrite("scale", &ProblemParameters::scale, "s of eq. 5")
      .def_readwrite("step", &ProblemParameters::step, "guide discretisation step (m)")
      .def_readwrite("friction", &ProblemParameters::friction, "default friction coefficient")
      .def_readwrite("robustness", &ProblemParameters::robustness, "threshold on r = k b0 (N)")
      .def_readwrite("samples", &ProblemParameters::samples, "limb samples per database")
      .def_readwrite("octree_resolution", &ProblemParameters::octreeResolution)
      .def_readwrite("epsilon", &ProblemParameters::epsilon)
      .def_readwrite("max_tries", &ProblemParameters::maxTries)
      .def_readwrite("time_limit", &ProblemParameters::timeLimit, "whole planning time limit (s)")
      .def_readwrite("guide_time_limit", &ProblemParameters::guideTimeLimit)
      .def_readwrite("max_replans", &ProblemParameters::maxReplans)
      .def_readwrite("seed", &ProblemParameters::seed, "seeds every random choice")
      .def_readwrite("threads", &ProblemParameters::threads)
      .def_readwrite("simplify_guide", &ProblemParameters::simplifyGuide)
      .def_readwrite("validation_resolution", &ProblemParameters::validationResolution)
      .def_readwrite("terrain_orientation", &ProblemParameters::terrainOrientation)
      .def_readwrite("key_repairs", &ProblemParameters::keyRepairs, "P2 repaired keys per guide (0: off)")
      .def_readwrite("motion", &ProblemParameters::motion,
                     "P3: plan the whole-body motion of every transition (docs/motion.md)")
      .def_readonly("trunk_limb_links", &ProblemParameters::trunkLimbLinks,
                    "applied when the problem file is loaded (W0 of the problem's copy of the robot)");

  py::class_<Problem, ProblemPtr>(m, "Problem",
                                  "A planning problem (docs/problem-format.md): robot, scene, start, goal, parameters.")
      .def_readwrite("name", &Problem::name)
      .def_property_readonly("file", [](const Problem& p) { return p.file; })
      .def_property_readonly("robot",
                             [](const Problem& p) { return std::const_pointer_cast<RobotDescription>(p.robot); })
      .def_property(
          "scene", [](const Problem& p) { return std::const_pointer_cast<Scene>(p.scene); },
          [](Problem& p, std::shared_ptr<Scene> s) {
            if (!s) throw InputError("", "scene", "expected a Scene");
            p.scene = std::move(s);
          },
          "The scene (shared with copies of the problem). apply_edit gives the problem an edited copy; editing "
          "this object in place changes it for every problem sharing it.")
      .def_property(
          "parameters", [](Problem& p) -> ProblemParameters& { return p.parameters; },
          [](Problem& p, const ProblemParameters& v) { p.parameters = v; }, py::return_value_policy::reference_internal,
          "The parameters, edited in place: p.parameters.seed = 3")
      .def_property_readonly(
          "limbs",
          [](const Problem& p) {
            std::vector<std::string> names;
            for (int l : p.limbs) names.push_back(p.robot->limbs.at(static_cast<std::size_t>(l)).name);
            return names;
          },
          "names of the limbs used")
      .def_property_readonly(
          "start", [](const Problem& p) { return std::make_pair(p.start.position, xyzw(p.start.orientation)); },
          "start root (position, quaternion [x, y, z, w])")
      .def_property_readonly(
          "goal", [](const Problem& p) { return std::make_pair(p.goal.position, xyzw(p.goal.orientation)); },
          "goal root (position, quaternion [x, y, z, w])")
      .def_property_readonly(
          "edit_count", [](const Problem& p) { return p.edits.size(); }, "number of scene edits of the file")
      .def_property_readonly(
          "edit_names",
          [](const Problem& p) {
            std::vector<std::string> names;
            for (const ProblemEdit& e : p.edits) names.push_back(e.name);
            return names;
          },
          "names of the problem file's scene edits (`edits:`), in order")
      .def(
          "edit_state",
          [](const Problem& p, int i, const Plan& plan) {
            if (i < 0 || i >= static_cast<int>(p.edits.size()))
              throw InputError(
                  p.file, "edits",
                  "no edit " + std::to_string(i) + " (the problem has " + std::to_string(p.edits.size()) + ")");
            return editState(p.edits[static_cast<std::size_t>(i)], plan);
          },
          py::arg("edit"), py::arg("plan"),
          "The state of `plan` at which edit `edit` (0-based) of the file applies (-1: none).")
      .def(
          "apply_edit",
          [](Problem& p, int i) {
            if (i < 0 || i >= static_cast<int>(p.edits.size()))
              throw InputError(
                  p.file, "edits",
                  "no edit " + std::to_string(i) + " (the problem has " + std::to_string(p.edits.size()) + ")");
            p.scene = edited(*p.scene, p.edits[static_cast<std::size_t>(i)].operations);
          },
          py::arg("edit"),
          "Gives the problem its scene with edit `edit` (0-based) of the problem file applied (a new scene: copies "
          "of the problem keep the old one).")
      .def(
          "copy", [](const Problem& p) { return std::make_shared<Problem>(p); },
          "A copy with its own parameters, sharing the robot and the scene (for threads planning other seeds).")
      .def("__repr__", [](const Problem& p) {
        return "<acyclic.Problem '" + p.name + "', robot '" + p.robot->name + "', seed " +
               std::to_string(p.parameters.seed) + ">";
      });
  m.def(
      "load_problem",
      [](const std::string& path) {
        py::gil_scoped_release nogil;
        return std::make_shared<Problem>(loadProblem(path));
      },
      py::arg("path"),
      "Loads a problem file (YAML, docs/problem-format.md), its robot and scene. Raises InputError (file, field, "
      "message) on bad input.");

  // ---- plans
  py::class_<PlanContact>(m, "Contact", "An active contact of a state.")
      .def_readonly("limb", &PlanContact::limb)
      .def_property_readonly(
          "position", [](const PlanContact& c) { return Vec3(c.placement.translation()); }, "contact point (numpy)")
      .def_property_readonly(
          "rotation", [](const PlanContact& c) { return Mat3(c.placement.linear()); },
          "contact frame in world (3x3, z = surface normal)")
      .def_property_readonly(
          "placement", [](const PlanContact& c) { return Eigen::Matrix4d(c.placement.matrix()); },
          "contact frame in world (4x4 homogeneous)")
      .def_readonly("normal", &PlanContact::normal)
      .def_readonly("friction", &PlanContact::friction)
      .def_readonly("obstacle", &PlanContact::obstacle, "supporting obstacle name")
      .def("__repr__", [](const PlanContact& c) { return "<acyclic.Contact " + c.limb + " on '" + c.obstacle + "'>"; });
  py::bind_vector<std::vector<PlanContact>>(m, "ContactList", "The contacts of a state (a sequence of Contact).");
  py::class_<PlanState>(m, "State", "One whole-body state of a plan.")
      .def_property_readonly(
          "q", [](const PlanState& s) { return VecX(s.q); }, "configuration (numpy, size nq)")
      .def_property_readonly("root_position", [](const PlanState& s) { return Vec3(s.root.position); })
      .def_property_readonly(
          "root_orientation", [](const PlanState& s) { return xyzw(s.root.orientation); }, "[x, y, z, w]")
      .def_property_readonly("com", [](const PlanState& s) { return Vec3(s.com); })
      .def_readonly("b0", &PlanState::b0, "LP (10) robustness (N)")
      .def_readonly("robustness", &PlanState::robustness, "r = k b0 (N)")
      .def_readonly("contacts", &PlanState::contacts, "list of Contact")
      .def_property_readonly("limbs_in_contact",
                             [](const PlanState& s) {
                               std::vector<std::string> names;
                               for (const PlanContact& c : s.contacts) names.push_back(c.limb);
                               return names;
                             })
      .def_readonly("broke", &PlanState::broke, "limb whose contact was broken since the previous state ('' none)")
      .def_readonly("made", &PlanState::made, "limb whose contact was made since the previous state ('' none)");
  py::bind_vector<std::vector<PlanState>>(m, "StateList", "The states of a plan (a sequence of State).");
  py::class_<Motion>(m, "Motion", "P3: the whole-body motion of a plan (docs/motion.md), samples every dt seconds.")
      .def_readonly("dt", &Motion::dt, "seconds between two samples")
      .def_property_readonly("duration", &Motion::duration, "seconds")
      .def_property_readonly(
          "times",
          [](const Motion& mo) {
            return VecX(VecX::LinSpaced(static_cast<Eigen::Index>(mo.q.size()), 0.0, mo.duration()));
          },
          "sample times (numpy, k dt)")
      .def_property_readonly(
          "q",
          [](const Motion& mo) {
            MatX out(static_cast<Eigen::Index>(mo.q.size()), mo.q.empty() ? 0 : mo.q.front().size());
            for (std::size_t k = 0; k < mo.q.size(); ++k) out.row(static_cast<Eigen::Index>(k)) = mo.q[k].transpose();
            return out;
          },
          "configurations (numpy, samples x nq, the robot model's layout)")
      .def_property_readonly(
          "transitions",
          [](const Motion& mo) {
            py::list out;
            for (const TransitionMotion& t : mo.transitions) {
              py::list phases;
              for (const MotionPhase& ph : t.phases)
                phases.append(py::dict(py::arg("kind") = toString(ph.kind), py::arg("begin") = ph.begin,
                                       py::arg("end") = ph.end, py::arg("limb") = ph.limb, py::arg("held") = ph.held,
                                       py::arg("contacts_of") = ph.contactsOf));
              out.append(py::dict(py::arg("from") = t.from, py::arg("to") = t.to, py::arg("begin") = t.begin,
                                  py::arg("end") = t.end, py::arg("phases") = phases));
            }
            return out;
          },
          "per transition: from, to, begin, end (sample indices) and its phases (docs/plan-format.md, Motion)")
      .def("__len__", [](const Motion& mo) { return mo.q.size(); });
  py::class_<Plan>(m, "Plan", "A contact plan (docs/plan-format.md).")
      .def_readonly("problem", &Plan::problem)
      .def_readonly("robot", &Plan::robot)
      .def_readonly("seed", &Plan::seed)
      .def_property_readonly("status", [](const Plan& p) { return std::string(toString(p.status)); })
      .def_readonly("states", &Plan::states, "list of State")
      .def_readonly("timings", &Plan::timings, "seconds per stage (dict)")
      .def_readonly("counters", &Plan::counters, "outcome counts and sizes (dict)")
      .def_readonly("motion", &Plan::motion, "the whole-body motion (empty without parameters.motion)")
      .def("__len__", [](const Plan& p) { return p.states.size(); });

  py::class_<ContactOutcomeCounts>(m, "OutcomeCounts", "Table III outcome counts.")
      .def_readonly("success", &ContactOutcomeCounts::success)
      .def_readonly("kinematic", &ContactOutcomeCounts::kinematic)
      .def_readonly("collision", &ContactOutcomeCounts::collision)
      .def_readonly("equilibrium", &ContactOutcomeCounts::equilibrium)
      .def_readonly("unsupported", &ContactOutcomeCounts::unsupported)
      .def_readonly("no_candidates", &ContactOutcomeCounts::noCandidates)
      .def_property_readonly("total", &ContactOutcomeCounts::total);
  py::class_<PlanDiagnostics>(m, "Diagnostics", "Where planning failed, and the outcome counts.")
      .def_readonly("guides", &PlanDiagnostics::guides, "guides planned (1 + replans)")
      .def_readonly("key_configuration", &PlanDiagnostics::keyConfiguration, "P2 key configuration that failed (-1)")
      .def_readonly("limb", &PlanDiagnostics::limb)
      .def_readonly("reason", &PlanDiagnostics::reason)
      .def_readonly("outcomes", &PlanDiagnostics::outcomes);
  py::class_<PlanResult>(m, "PlanResult", "What acyclic.plan returns.")
      .def_property_readonly(
          "status", [](const PlanResult& r) { return std::string(toString(r.status)); },
          "'solved', 'guide_failed', 'contact_planning_failed', 'time_limit', 'invalid_start', 'invalid_goal'")
      .def_property_readonly("solved", &PlanResult::solved)
      .def_readonly("message", &PlanResult::message)
      .def_readonly("plan", &PlanResult::plan, "the plan (the last attempt as far as it got when not solved)")
      .def_property_readonly(
          "states", [](const PlanResult& r) -> const std::vector<PlanState>& { return r.plan.states; },
          py::return_value_policy::reference_internal, "r.plan.states")
      .def_property_readonly(
          "timings", [](const PlanResult& r) { return r.plan.timings; }, "r.plan.timings (seconds)")
      .def_property_readonly(
          "motion", [](const PlanResult& r) -> const Motion& { return r.plan.motion; },
          py::return_value_policy::reference_internal, "r.plan.motion")
      .def_readonly("diagnostics", &PlanResult::diagnostics)
      .def("__repr__", [](const PlanResult& r) {
        return std::string("<acyclic.PlanResult ") + toString(r.status) + ", " + std::to_string(r.plan.states.size()) +
               " states>";
      });

  // ---- planning
  py::class_<PlannerSetup, std::shared_ptr<PlannerSetup>>(
      m, "Setup",
      "The robot-dependent set-up of planning (limb volumes, sample databases): acyclic.prepare(p). Reuse it for "
      "every plan of the same robot (and from several threads) to skip its loading.")
      .def_readonly("seconds", &PlannerSetup::seconds, "time it took to load or build");
  m.def(
      "prepare",
      [](const Problem& p) {
        py::gil_scoped_release nogil;
        return std::const_pointer_cast<PlannerSetup>(Planner().prepare(p));
      },
      py::arg("problem"), "The set-up of `problem` (loaded from the caches, built on first use).");
  m.def(
      "plan",
      [](const Problem& p, std::optional<std::uint64_t> seed, std::optional<double> timeLimit,
         std::shared_ptr<PlannerSetup> setup) {
        const Problem q = planProblem(p, seed, timeLimit);
        py::gil_scoped_release nogil;
        const Planner planner;
        return setup ? planner.solve(q, *setup) : planner.solve(q);
      },
      py::arg("problem"), py::kw_only(), py::arg("seed") = py::none(), py::arg("time_limit") = py::none(),
      py::arg("setup") = py::none(),
      "Plans `problem` (Planner::solve) with the GIL released. seed / time_limit (s) override the problem's for "
      "this call only; setup (acyclic.prepare) skips the set-up. Planning failures are statuses "
      "(r.status, r.diagnostics); bad input raises InputError.");
  m.def(
      "_plan_timed",
      [](const Problem& p, std::optional<std::uint64_t> seed, std::shared_ptr<PlannerSetup> setup) {
        const Problem q = planProblem(p, seed, std::nullopt);
        py::gil_scoped_release nogil;
        const Planner planner;
        const auto t0 = std::chrono::steady_clock::now();
        PlanResult r = setup ? planner.solve(q, *setup) : planner.solve(q);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return std::make_pair(std::move(r), seconds);
      },
      py::arg("problem"), py::kw_only(), py::arg("seed") = py::none(), py::arg("setup") = py::none(),
      "For python/bench_python.py: plan(problem, seed=, setup=) and the seconds of the C++ Planner::solve call "
      "alone, (PlanResult, seconds): the rest of the Python call's wall time is the binding's overhead.");
  m.def(
      "replan",
      [](const Problem& p, const Plan& current, int state, std::optional<std::uint64_t> seed,
         std::optional<double> timeLimit, std::shared_ptr<PlannerSetup> setup) {
        const Problem q = planProblem(p, seed, timeLimit);
        py::gil_scoped_release nogil;
        const auto replanner = setup ? std::make_unique<Replanner>(q, setup) : std::make_unique<Replanner>(q);
        return replanner->replan(current, state);
      },
      py::arg("problem"), py::arg("plan"), py::arg("state"), py::kw_only(), py::arg("seed") = py::none(),
      py::arg("time_limit") = py::none(), py::arg("setup") = py::none(),
      "Replans from state `state` of `plan` to the goal in the problem's scene as it is now (after edits), keeping "
      "states 0..state (docs/replanning.md).");

  // ---- verify, plan files
  py::class_<Violation>(m, "Violation")
      .def_readonly("state", &Violation::state, "state index, -1 for the whole plan")
      .def_readonly("check", &Violation::check)
      .def_readonly("message", &Violation::message)
      .def("__repr__", [](const Violation& v) {
        return "<acyclic.Violation state " + std::to_string(v.state) + ": " + v.check + ": " + v.message + ">";
      });
  py::class_<VerifyReport>(m, "VerifyReport")
      .def_property_readonly("ok", &VerifyReport::ok, "no violation")
      .def_readonly("violations", &VerifyReport::violations)
      .def_readonly("states_checked", &VerifyReport::statesChecked)
      .def("__bool__", &VerifyReport::ok);
  m.def(
      "verify",
      [](const Problem& p, const Plan& plan, double contactTolerance, double normalTolerance, double supportAngle) {
        VerifyOptions o;
        o.contactTolerance = contactTolerance;
        o.normalTolerance = normalTolerance;
        o.supportAngle = supportAngle;
        py::gil_scoped_release nogil;
        return verifyPlan(p, plan, o);
      },
      py::arg("problem"), py::arg("plan"), py::kw_only(),
      py::arg("contact_tolerance") = VerifyOptions{}.contactTolerance,
      py::arg("normal_tolerance") = VerifyOptions{}.normalTolerance,
      py::arg("support_angle") = VerifyOptions{}.supportAngle,
      "Re-checks a plan independently of the planner, as `acyclic verify` (docs/plan-format.md), against the "
      "problem's scene as it is now. Completeness is plan.status == 'solved'.");
  m.def(
      "plan_to_json", [](const Plan& plan, const Problem& p) { return planToJson(plan, p.robot->model); },
      py::arg("plan"), py::arg("problem"), "The plan file text (what `acyclic plan -o` writes).");
  m.def(
      "write_plan",
      [](const Plan& plan, const Problem& p, const std::string& path) { writePlan(plan, p.robot->model, path); },
      py::arg("plan"), py::arg("problem"), py::arg("path"),
      "Writes the plan file (atomically), byte for byte what `acyclic plan -o` writes for the same seed (timings "
      "aside).");
  m.def(
      "read_plan",
      [](const std::string& path, const Problem& p) {
        py::gil_scoped_release nogil;
        return readPlan(path, p);
      },
      py::arg("path"), py::arg("problem"), "Reads a plan file for `problem`'s robot.");

  // ---- equilibrium
  py::class_<EquilibriumResult>(m, "EquilibriumResult")
      .def_property_readonly("status", [](const EquilibriumResult& r) { return std::string(toString(r.status)); })
      .def_readonly("equilibrium", &EquilibriumResult::equilibrium)
      .def_readonly("b0", &EquilibriumResult::b0, "LP (10) robustness (N)")
      .def_readonly("robustness", &EquilibriumResult::robustness, "r = k b0 (N)")
      .def_readonly("beta", &EquilibriumResult::beta, "generator coefficients (N), when Optimal")
      .def_readonly("dual", &EquilibriumResult::dual)
      .def_readonly("iterations", &EquilibriumResult::iterations);
  m.def(
      "static_equilibrium",
      [](const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& points,
         const Eigen::Ref<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>& normals, py::object mu,
         const Vec3& com, double mass, const Vec3& gravity, const std::string& backend, int generatorsPerContact) {
        if (points.rows() != normals.rows())
          throw InputError("", "normals",
                           "expected as many normals as points (" + std::to_string(points.rows()) + "), got " +
                               std::to_string(normals.rows()));
        VecX mus(points.rows());
        if (py::isinstance<py::float_>(mu) || py::isinstance<py::int_>(mu)) {
          mus.setConstant(mu.cast<double>());
        } else {
          mus = mu.cast<VecX>();
          if (mus.size() != points.rows())
            throw InputError("", "mu", "expected one friction coefficient or one per point");
        }
        ContactSet contacts(generatorsPerContact);
        for (Eigen::Index i = 0; i < points.rows(); ++i)
          contacts.addPoint(points.row(i).transpose(), normals.row(i).transpose(), mus[i]);
        EquilibriumRequest request;
        request.com = com;
        request.mass = mass;
        request.gravity = gravity;
        request.backend = backendFromString(backend);
        request.wantPrimal = true;
        StaticEquilibrium solver(contacts);
        return solver.solve(request);
      },
      py::arg("points"), py::arg("normals"), py::arg("mu"), py::arg("com"), py::arg("mass"),
      py::arg("gravity") = Vec3(0, 0, -9.81), py::arg("backend") = "dense", py::arg("generators_per_contact") = 4,
      "Robust static equilibrium (docs/equilibrium.md) of point contacts: points and normals are (m, 3) arrays "
      "(world frame, normals pointing into the robot), mu a float or one per point, com (3,), mass in kg. backend "
      "'dense' (default), 'clp' or 'clp_dual'.");
}
