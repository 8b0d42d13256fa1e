#include "acyclic/guide/terrain_orientation.hpp"

#include <algorithm>
#include <cmath>

#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/scene/scene_query.hpp"

namespace acyclic {

struct TerrainOrientation::Impl {
  const Scene* scene = nullptr;
  std::vector<Vec3> effectors;  // per leg: the effector point in the root frame, reference posture
  std::vector<SurfaceFilter> filters;
  Vec3 lower, upper;
  SceneQueryData sq;
  NearestPointRequest req;
  NearestPointResult res;
  std::vector<Vec3> points;
};

TerrainOrientation::TerrainOrientation(const RobotDescription& d, const Scene& scene, const std::vector<int>& limbs,
                                       const std::vector<SurfaceFilter>& filters, const Vec3& rpyLower,
                                       const Vec3& rpyUpper)
    : m_(std::make_unique<Impl>()) {
  m_->scene = &scene;
  m_->lower = rpyLower;
  m_->upper = rpyUpper;
  VecX q = d.defaultConfiguration();
  setRootPlacement(d.model, q, Iso3::Identity());
  RobotData data(d.model);
  forwardKinematics(d.model, data, q);
  for (int k : limbs) {
    const auto K = static_cast<std::size_t>(k);
    if (K >= filters.size() || !(filters[K].maxAngle < 3.14159)) continue;  // a hand, not a leg
    const Limb& limb = d.limbs[K];
    m_->effectors.push_back(framePoint(data, limb.effectorFrame, limb.effectorOffset));
    m_->filters.push_back(filters[K]);
  }
  if (m_->effectors.size() < 3) m_->effectors.clear();
  m_->req.filter.contactOnly = true;
  m_->req.maxDistance = 0.6;  // a support farther than this from the leg's rest point is not under it
  m_->points.reserve(m_->effectors.size());
}

TerrainOrientation::~TerrainOrientation() = default;

int TerrainOrientation::legs() const { return static_cast<int>(m_->effectors.size()); }

bool TerrainOrientation::project(RootConfiguration& r) {
  Impl& m = *m_;
  if (m.effectors.empty()) return false;
  const Vec3 rpy = rpyFromRotation(r.orientation.toRotationMatrix());
  const Mat3 yaw = Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()).toRotationMatrix();
  m.points.clear();
  for (std::size_t i = 0; i < m.effectors.size(); ++i) {
    m.req.surface = m.filters[i];
    // Where the leg rests with a level trunk of this yaw.
    if (nearestSurfacePoint(*m.scene, r.position + yaw * m.effectors[i], m.req, m.res, m.sq))
      m.points.push_back(m.res.point);
  }
  if (m.points.size() < 3) return false;
  // Plane z = a + b x + c y through the points (least squares, in the yaw frame about their mean).
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : m.points) mean += p;
  mean /= static_cast<double>(m.points.size());
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Vec3 rhs = Vec3::Zero();
  for (const Vec3& p : m.points) {
    const Vec3 l = yaw.transpose() * (p - mean);
    const Vec3 row(1, l.x(), l.y());
    A += row * row.transpose();
    rhs += row * l.z();
  }
  A(0, 0) += 1e-9;
  const Vec3 abc = A.ldlt().solve(rhs);
  if (!abc.allFinite()) return false;
  const Vec3 n = Vec3(-abc.y(), -abc.z(), 1).normalized();  // up axis in the yaw frame
  // R = Rz(yaw) Ry(pitch) Rx(roll) has z axis (sin p cos r, -sin r, cos p cos r) in the yaw frame.
  const double roll = std::clamp(-std::asin(std::clamp(n.y(), -1.0, 1.0)), m.lower.x(), m.upper.x());
  const double pitch = std::clamp(std::atan2(n.x(), n.z()), m.lower.y(), m.upper.y());
  r.orientation = Quat(rotationFromRpy(Vec3(roll, pitch, rpy.z()))).normalized();
  return true;
}

}  // namespace acyclic
