#pragma once
/// @file
/// Link collision geometry of a robot as FCL objects, self-collision pairs, and the
/// per-caller collision data (world transforms of every geometry), Model/Data style.
///
/// Geometry G of link frame F on body (joint) J: its world placement is
///   X_WG = data.X_WJ[J] * X_JG,  X_JG = model.frame(F).X_JF * X_FG.
/// Boxes, cylinders and spheres become FCL primitives (fcl::Boxd, Cylinderd along z,
/// Sphered); meshes (core loadMesh with the URDF scale) become fcl::BVHModel<fcl::OBBRSSd>.
/// Every geometry also carries a TriangleMesh in its own frame G (the mesh itself, or a
/// tessellated primitive) for viewers and conservative bounding boxes. The per-caller data and
/// the self-collision test are in robot/self_collision.hpp (they hold FCL objects by value).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/mesh.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/detail/fcl_fwd.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_model.hpp"

namespace acyclic {

/// One collision geometry of the robot.
struct RobotGeometry {
  std::string name;              ///< "LINK/k" (k-th collision element of the link) or the URDF name attribute
  int frame = 0;                 ///< link frame id
  int joint = 0;                 ///< body (joint id) moving it
  Iso3 X_FG = Iso3::Identity();  ///< geometry placement in the link frame
  Iso3 X_JG = Iso3::Identity();  ///< geometry placement in the body frame
  GeometryShape shape = GeometryShape::Box;
  Vec3 size = Vec3::Zero();                           ///< as CollisionElement::size
  std::string meshPath;                               ///< resolved mesh file (meshes only)
  std::shared_ptr<fcl::CollisionGeometryd> geometry;  ///< FCL shape or BVHModel<OBBRSSd>, in frame G
  TriangleMesh mesh;                                  ///< triangles in frame G
};

struct CollisionModelOptions {
  /// Optional SRDF: its `<disable_collisions link1=".." link2=".."/>` pairs are removed from the
  /// self-collision pairs. Empty: none.
  std::string srdfPath;
  int cylinderSegments = 24;  ///< tessellation of primitives' TriangleMesh (viewers, bounds)
  int sphereSegments = 16;
};

/// Immutable collision model. Self-collision pairs: every pair of geometries on different
/// bodies, except bodies adjacent through a joint (a chain of URDF fixed joints counts as one
/// body, so geometries of links welded together are never paired) and link pairs disabled by
/// the SRDF.
class RobotCollisionModel {
 public:
  RobotCollisionModel() = default;
  /// Loads meshes and builds FCL geometry for every collision element of the model.
  /// @throws InputError naming the mesh file, the link and the URDF file (mesh missing or
  /// unreadable), or the SRDF file and the unknown link name.
  static RobotCollisionModel build(const RobotModel& model, const CollisionModelOptions& options = {});

  int ngeometries() const { return static_cast<int>(geometries_.size()); }
  const std::vector<RobotGeometry>& geometries() const { return geometries_; }
  const RobotGeometry& geometry(int id) const { return geometries_.at(id); }
  /// Geometry index pairs (i < j) tested by selfCollision.
  const std::vector<std::pair<int, int>>& selfCollisionPairs() const { return pairs_; }
  /// Link-name pairs read from the SRDF.
  const std::vector<std::pair<std::string, std::string>>& disabledLinkPairs() const { return disabled_; }
  /// Geometries on the given bodies (joint ids), in geometry order.
  std::vector<int> geometriesOfJoints(const std::vector<int>& joints) const;
  /// Geometries of one link frame.
  std::vector<int> geometriesOfFrame(int frame) const;
  /// Total triangle count of the TriangleMesh of every geometry.
  std::size_t triangleCount() const;

 private:
  std::vector<RobotGeometry> geometries_;
  std::vector<std::pair<int, int>> pairs_;
  std::vector<std::pair<std::string, std::string>> disabled_;
};

}  // namespace acyclic
