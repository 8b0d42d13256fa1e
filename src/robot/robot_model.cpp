#include "acyclic/robot/robot_model.hpp"

#include <console_bridge/console.h>

#include <urdf_parser/urdf_parser.h>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <sstream>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/se3.hpp"

namespace acyclic {
namespace fs = std::filesystem;

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::Floating:
      return "floating";
    case JointType::Fixed:
      return "fixed";
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
  }
  return "?";
}

namespace {

// urdfdom reports parse errors through console_bridge only (and returns null): capture them so
// the InputError says what is wrong instead of printing to stderr.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (first.empty()) {
      first = text;
    } else if (context.empty() && text.find('[') != std::string::npos) {
      context = text;  // urdfdom's next message names the element ("... for joint [j1]")
    }
  }
  std::string first, context;
};
std::mutex& parserMutex() {
  static std::mutex m;
  return m;
}

Iso3 toIso(const urdf::Pose& p) {
  const Quat q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  return makeIso(Vec3(p.position.x, p.position.y, p.position.z), q.normalized());
}
Vec3 toVec(const urdf::Vector3& v) { return Vec3(v.x, v.y, v.z); }

std::string num(double v) { return formatNumber(v); }

bool isFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

/// Builds a RobotModel from a urdfdom tree (friend of RobotModel).
class RobotModelBuilder {
 public:
  RobotModelBuilder(RobotModel& m, const std::string& file, const UrdfOptions& o) : m_(m), file_(file), opt_(o) {}

  void build(const urdf::ModelInterface& urdf) {
    m_.name_ = urdf.getName();
    m_.urdfPath_ = file_;
    m_.floatingBase_ = opt_.floatingBase;
    auto root = urdf.getRoot();
    if (!root) throw InputError(file_, "", "URDF has no root link");
    Joint j0;
    j0.name = "root_joint";
    j0.type = opt_.floatingBase ? JointType::Floating : JointType::Fixed;
    j0.nq = opt_.floatingBase ? 7 : 0;
    j0.nv = opt_.floatingBase ? 6 : 0;
    m_.joints_.push_back(j0);
    nq_ = j0.nq;
    nv_ = j0.nv;
    if (urdf.links_.size() > static_cast<std::size_t>(limits::kMaxLinks))
      throw InputError(file_, "link",
                       std::to_string(urdf.links_.size()) + " links, above the limit of " +
                           std::to_string(limits::kMaxLinks) + " (resource policy, docs/reliability.md)");
    addTree(*root);
    m_.nq_ = nq_;
    m_.nv_ = nv_;
    finishInertias();
    for (int j = 0; j < m_.njoints(); ++j) m_.jointIndex_[m_.joints_[j].name] = j;
    for (int f = 0; f < m_.nframes(); ++f) m_.frameIndex_[m_.frames_[f].name] = f;
    m_.lower_.resize(m_.nq_);
    m_.upper_.resize(m_.nq_);
    if (m_.floatingBase_) {
      m_.lower_.head<3>().setConstant(-std::numeric_limits<double>::infinity());
      m_.upper_.head<3>().setConstant(std::numeric_limits<double>::infinity());
      m_.lower_.segment<4>(3).setConstant(-1.0);
      m_.upper_.segment<4>(3).setConstant(1.0);
    }
    for (int j = 1; j < m_.njoints(); ++j) {
      m_.lower_[m_.joints_[j].idxQ] = m_.joints_[j].lower;
      m_.upper_[m_.joints_[j].idxQ] = m_.joints_[j].upper;
    }
    warnVisuals();
  }

 private:
  // One link to add: its frame hangs off `body` at X_JF, below frame `parentFrame`; `joint` is
  // the URDF joint that leads to it (null for the root), a new model joint unless fixed.
  struct Pending {
    const urdf::Link* link = nullptr;
    const urdf::Joint* joint = nullptr;
    int body = 0, parentFrame = -1;
    Iso3 X_JF = Iso3::Identity();
  };

  // Depth-first over the tree, children in name order, with an explicit stack (no recursion
  // over user data: a chain of kMaxLinks links must not overflow the call stack). The visiting
  // order, hence every joint and frame index, is that of the recursive pre-order walk.
  void addTree(const urdf::Link& root) {
    std::vector<Pending> stack;
    stack.push_back(Pending{&root, nullptr, 0, -1, Iso3::Identity()});
    while (!stack.empty()) {
      Pending p = stack.back();
      stack.pop_back();
      int body = p.body;
      Iso3 X_JF = p.X_JF;
      if (p.joint && p.joint->type != urdf::Joint::FIXED) {
        body = addJoint(*p.joint, body, X_JF);
        X_JF = Iso3::Identity();
      }
      const int frameId = addFrame(*p.link, body, X_JF, p.parentFrame, p.joint ? p.joint->name : std::string());
      std::vector<urdf::JointSharedPtr> children(p.link->child_joints.begin(), p.link->child_joints.end());
      std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
      for (auto it = children.rbegin(); it != children.rend(); ++it) {
        const urdf::Joint& uj = **it;
        const urdf::Link& child = *findChild(*p.link, uj.child_link_name);
        const Iso3 X_LJ = toIso(uj.parent_to_joint_origin_transform);
        stack.push_back(Pending{&child, &uj, body, frameId, X_JF * X_LJ});
      }
    }
  }

  int addFrame(const urdf::Link& link, int body, const Iso3& X_JF, int parentFrame, const std::string& parentJoint) {
    Frame f;
    f.name = link.name;
    f.joint = body;
    f.parentFrame = parentFrame;
    f.parentJointName = parentJoint;
    f.X_JF = X_JF;
    if (link.inertial) {
      const auto& in = *link.inertial;
      if (!std::isfinite(in.mass) || in.mass < 0)
        throw InputError(file_, "link '" + link.name + "' inertial", "mass must be finite and >= 0");
      const Iso3 X_FI = toIso(in.origin);
      Mat3 I;
      I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      if (!I.allFinite()) throw InputError(file_, "link '" + link.name + "' inertial", "inertia must be finite");
      if (!X_FI.matrix().allFinite())
        throw InputError(file_, "link '" + link.name + "' inertial origin", "expected finite numbers");
      f.mass = in.mass;
      f.com = X_FI.translation();
      f.inertia = X_FI.linear() * I * X_FI.linear().transpose();
    }
    if (!X_JF.matrix().allFinite())
      throw InputError(file_, "link '" + link.name + "'", "its placement (joint origins) is not finite");
    const int frameId = static_cast<int>(m_.frames_.size());
    m_.frames_.push_back(f);
    addCollisions(link, frameId);
    checkVisuals(link);
    return frameId;
  }

  // A movable joint below `body`, its origin at X_PJ in the body's frame. @return its index.
  int addJoint(const urdf::Joint& uj, int body, const Iso3& X_PJ) {
    Joint j;
    j.name = uj.name;
    j.parent = body;
    j.X_PJ = X_PJ;
    switch (uj.type) {
      case urdf::Joint::REVOLUTE:
        j.type = JointType::Revolute;
        break;
      case urdf::Joint::CONTINUOUS:
        j.type = JointType::Continuous;
        break;
      case urdf::Joint::PRISMATIC:
        j.type = JointType::Prismatic;
        break;
      case urdf::Joint::FLOATING:
        throw InputError(file_, "joint '" + uj.name + "'",
                         "floating joints inside the tree are not supported (only the root may float)");
      case urdf::Joint::PLANAR:
        throw InputError(file_, "joint '" + uj.name + "'", "planar joints are not supported");
      default:
        throw InputError(file_, "joint '" + uj.name + "'", "unknown joint type");
    }
    const Vec3 axis = toVec(uj.axis);
    if (!(axis.norm() > 1e-9) || !axis.allFinite())
      throw InputError(file_, "joint '" + uj.name + "' axis", "axis must be a non-zero vector");
    j.axis = axis.normalized();
    j.idxQ = nq_;
    j.idxV = nv_;
    j.nq = j.nv = 1;
    ++nq_;
    ++nv_;
    if (uj.limits) {
      if (j.type != JointType::Continuous) {
        j.lower = uj.limits->lower;
        j.upper = uj.limits->upper;
        if (!std::isfinite(j.lower) || !std::isfinite(j.upper))
          throw InputError(file_, "joint '" + uj.name + "' limit",
                           "lower and upper must be finite numbers, got " + num(j.lower) + " and " + num(j.upper));
        if (!(j.lower <= j.upper))
          throw InputError(file_, "joint '" + uj.name + "' limit",
                           "lower limit " + num(j.lower) + " exceeds upper " + num(j.upper));
      }
      if (uj.limits->velocity > 0 && std::isfinite(uj.limits->velocity)) j.velocityLimit = uj.limits->velocity;
      if (uj.limits->effort > 0 && std::isfinite(uj.limits->effort)) j.effortLimit = uj.limits->effort;
    } else if (j.type != JointType::Continuous) {
      throw InputError(file_, "joint '" + uj.name + "' limit", "revolute and prismatic joints need <limit>");
    }
    const int id = static_cast<int>(m_.joints_.size());
    j.childFrame = static_cast<int>(m_.frames_.size());
    m_.joints_.push_back(j);
    return id;
  }

  urdf::LinkConstSharedPtr findChild(const urdf::Link& link, const std::string& name) const {
    for (const auto& c : link.child_links)
      if (c->name == name) return c;
    throw InputError(file_, "joint child '" + name + "'", "link not found");
  }

  // Visual meshes are not used by the planner (the viewer draws collision geometry), but a
  // missing or empty one usually means a wrong package path: counted, then one warning line.
  void checkVisuals(const urdf::Link& link) {
    std::vector<urdf::VisualSharedPtr> elems = link.visual_array;
    if (elems.empty() && link.visual) elems.push_back(link.visual);
    for (const auto& v : elems) {
      if (!v || !v->geometry || v->geometry->type != urdf::Geometry::MESH) continue;
      const std::string& uri = static_cast<const urdf::Mesh&>(*v->geometry).filename;
      std::string path;
      try {
        path = resolveUri(uri, link.name);
      } catch (const InputError&) {
      }
      std::error_code ec;
      const bool bad = path.empty() || fs::file_size(path, ec) == 0 || ec;
      if (!bad) continue;
      if (badVisuals_++ == 0) firstBadVisual_ = "'" + uri + "' (link '" + link.name + "')";
    }
  }

 public:
  void warnVisuals() const {
    if (badVisuals_ > 0)
      ACYCLIC_WARN(file_ << ": " << badVisuals_ << " visual mesh(es) missing or empty, first " << firstBadVisual_
                         << " (visuals are not used for planning)");
  }

 private:
  int badVisuals_ = 0;
  std::string firstBadVisual_;

  void addCollisions(const urdf::Link& link, int frameId) {
    std::vector<urdf::CollisionSharedPtr> elems = link.collision_array;
    if (elems.empty() && link.collision) elems.push_back(link.collision);
    int k = 0;
    for (const auto& c : elems) {
      if (!c || !c->geometry) continue;
      CollisionElement e;
      e.frame = frameId;
      e.index = k;
      e.name = c->name.empty() ? link.name + "/" + std::to_string(k) : c->name;
      e.X_FG = toIso(c->origin);
      const std::string where = "link '" + link.name + "' collision " + std::to_string(k);
      switch (c->geometry->type) {
        case urdf::Geometry::BOX: {
          e.shape = GeometryShape::Box;
          e.size = toVec(static_cast<const urdf::Box&>(*c->geometry).dim);
          if (!(e.size.minCoeff() > 0)) throw InputError(file_, where, "box size must be positive");
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& cy = static_cast<const urdf::Cylinder&>(*c->geometry);
          e.shape = GeometryShape::Cylinder;
          e.size = Vec3(cy.radius, cy.length, 0);
          if (!(cy.radius > 0 && cy.length > 0))
            throw InputError(file_, where, "cylinder radius and length must be positive");
          break;
        }
        case urdf::Geometry::SPHERE: {
          e.shape = GeometryShape::Sphere;
          e.size = Vec3(static_cast<const urdf::Sphere&>(*c->geometry).radius, 0, 0);
          if (!(e.size.x() > 0)) throw InputError(file_, where, "sphere radius must be positive");
          break;
        }
        case urdf::Geometry::MESH: {
          const auto& me = static_cast<const urdf::Mesh&>(*c->geometry);
          e.shape = GeometryShape::Mesh;
          e.meshUri = me.filename;
          e.scale = toVec(me.scale);
          // A negative factor mirrors the mesh (Talos' right-side links: scale="1 -1 1").
          if (!e.scale.allFinite() || !(e.scale.cwiseAbs().minCoeff() > 0) || e.scale.cwiseAbs().maxCoeff() > 1e3)
            throw InputError(file_, where + " scale",
                             "expected 3 finite factors with 0 < |factor| <= 1000, got " + num(e.scale.x()) + " " +
                                 num(e.scale.y()) + " " + num(e.scale.z()));
          e.meshPath = resolveUri(me.filename, link.name);
          break;
        }
      }
      m_.collisionElements_.push_back(e);
      ++k;
    }
  }

  std::string resolveUri(const std::string& uri, const std::string& linkName) const {
    const std::string where = "link '" + linkName + "' collision mesh";
    const std::string pkg = "package://";
    const std::string file = "file://";
    if (uri.compare(0, pkg.size(), pkg) == 0) {
      std::string searched, found;
      try {
        found = findPackageFile(uri, opt_.packageDirs, &searched);
      } catch (const InputError& e) {
        throw InputError(file_, where, e.message());
      }
      if (!found.empty()) return found;
      const std::string name = uri.substr(pkg.size(), uri.find('/', pkg.size()) - pkg.size());
      throw InputError(file_, where,
                       "cannot resolve mesh URI '" + uri + "' (package '" + name + "' searched in: " + searched + ")");
    }
    std::string path = uri;
    if (uri.compare(0, file.size(), file) == 0) path = uri.substr(file.size());
    const std::string resolved = resolveRelativeTo(file_, path);
    if (!isFile(resolved))
      throw InputError(file_, where, "cannot resolve mesh URI '" + uri + "' (no file " + resolved + ")");
    return resolved;
  }

  void finishInertias() {
    const int n = m_.njoints();
    std::vector<double> mass(n, 0.0);
    std::vector<Vec3> mc(n, Vec3::Zero());
    std::vector<Mat3> Io(n, Mat3::Zero());  // about the body origin
    double total = 0;
    for (const auto& f : m_.frames_) {
      if (f.mass <= 0) continue;
      const Vec3 c = f.X_JF * f.com;
      const Mat3 R = f.X_JF.linear();
      mass[f.joint] += f.mass;
      mc[f.joint] += f.mass * c;
      Io[f.joint] += R * f.inertia * R.transpose() + f.mass * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
      total += f.mass;
    }
    for (int j = 0; j < n; ++j) {
      auto& J = m_.joints_[j];
      J.mass = mass[j];
      if (mass[j] > 0) {
        J.com = mc[j] / mass[j];
        J.inertia = Io[j] - mass[j] * (J.com.squaredNorm() * Mat3::Identity() - J.com * J.com.transpose());
      }
    }
    m_.totalMass_ = total;
  }

  RobotModel& m_;
  std::string file_;
  const UrdfOptions& opt_;
  int nq_ = 0, nv_ = 0;
};

RobotModel RobotModel::fromUrdf(const std::string& path, const UrdfOptions& options) {
  const std::string xml = readFile(path);  // InputError "PATH: file not found"
  return fromUrdfString(xml, path, options);
}

RobotModel RobotModel::fromUrdfString(const std::string& xml, const std::string& name, const UrdfOptions& options) {
  urdf::ModelInterfaceSharedPtr urdf;
  std::string parserMessage;
  {
    std::lock_guard<std::mutex> lock(parserMutex());
    CapturingHandler handler;
    console_bridge::OutputHandler* previous = console_bridge::getOutputHandler();
    console_bridge::useOutputHandler(&handler);
    try {
      urdf = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      if (handler.first.empty()) handler.first = e.what();
      urdf.reset();
    }
    console_bridge::useOutputHandler(previous);
    parserMessage = handler.first;
    if (!handler.context.empty()) parserMessage += " (" + handler.context + ")";
  }
  // urdfdom logs some errors and still returns a model (a mass "nan" becomes 0, the inertial
  // dropped): any logged error is a malformed URDF, not a silent default.
  if (!urdf || !parserMessage.empty())
    throw InputError(name, "",
                     "malformed URDF: " + (parserMessage.empty() ? std::string("parser failed") : parserMessage));
  RobotModel model;
  RobotModelBuilder(model, name, options).build(*urdf);
  return model;
}

int RobotModel::jointId(const std::string& name) const {
  auto it = jointIndex_.find(name);
  if (it != jointIndex_.end()) return it->second;
  for (const auto& f : frames_)
    if (f.parentJointName == name)
      throw InputError("", "",
                       "joint '" + name + "' of robot '" + name_ + "' is a fixed joint (merged into its parent body)");
  throw InputError("", "", "unknown joint '" + name + "' in robot '" + name_ + "'");
}

int RobotModel::frameId(const std::string& name) const {
  auto it = frameIndex_.find(name);
  if (it != frameIndex_.end()) return it->second;
  throw InputError("", "", "unknown frame (link) '" + name + "' in robot '" + name_ + "'");
}

bool RobotModel::isAncestor(int ancestor, int j) const {
  while (j >= 0) {
    if (j == ancestor) return true;
    j = joints_[j].parent;
  }
  return false;
}

std::vector<int> RobotModel::subtree(int joint) const {
  std::vector<int> out;
  for (int j = 1; j < njoints(); ++j)
    if (isAncestor(joint, j)) out.push_back(j);
  return out;
}

std::string RobotModel::qName(int i) const {
  static const char* root[] = {"root_x", "root_y", "root_z", "root_qx", "root_qy", "root_qz", "root_qw"};
  if (floatingBase_ && i < 7) return root[i];
  for (const auto& j : joints_)
    if (j.nq == 1 && j.idxQ == i) return j.name;
  return "q[" + std::to_string(i) + "]";
}

void RobotModel::setJointLimits(int id, double lower, double upper) {
  if (id <= 0 || id >= njoints() || joints_[static_cast<std::size_t>(id)].nq != 1)
    throw InputError("", "", "expected a moving joint with one value");
  if (!(lower <= upper) || !std::isfinite(lower) || !std::isfinite(upper))
    throw InputError("", "", "expected finite limits with lower <= upper");
  Joint& j = joints_[static_cast<std::size_t>(id)];
  j.lower = lower;
  j.upper = upper;
  lower_[j.idxQ] = lower;
  upper_[j.idxQ] = upper;
}

}  // namespace acyclic
