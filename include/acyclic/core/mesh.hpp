#pragma once
/// @file
/// Triangle meshes as plain arrays, and loading them from files with assimp
/// (STL binary and ASCII, OBJ, DAE, PLY and the other formats assimp reads).
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/types.hpp"

namespace acyclic {

/// An indexed triangle mesh. Triangles are counter-clockwise seen from outside, so
/// (b - a) x (c - a) is the outward face normal when the file follows that convention.
struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Vec3i> triangles;

  bool empty() const { return triangles.empty(); }
  /// Axis-aligned bounds; (+inf, -inf) when there are no vertices.
  Eigen::AlignedBox3d bounds() const;
  /// Unit normal of triangle i (zero for a degenerate triangle).
  Vec3 faceNormal(std::size_t i) const;
  /// Applies X to every vertex.
  void transform(const Iso3& X);
  /// Appends another mesh (indices shifted).
  void append(const TriangleMesh& other);
};

struct MeshLoadOptions {
  Vec3 scale = Vec3::Ones();        ///< per-axis scale applied to vertices (URDF `scale`)
  bool applyNodeTransforms = true;  ///< bake the file's node hierarchy (DAE) into vertices
  /// More triangles than this is bad input (resource policy, docs/reliability.md).
  int maxTriangles = limits::kMaxMeshTriangles;
};

/// Loads every triangle of every mesh in the file, in the file's frame (node transforms
/// applied, DAE unit scale honoured), then scales. Points and lines are ignored.
/// @throws InputError naming the file when it is missing, unreadable, has no triangle or more
/// than options.maxTriangles.
TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options = {});

/// Box of the given full size centred at the origin (12 triangles, outward normals).
TriangleMesh makeBoxMesh(const Vec3& size);
/// Cylinder along z centred at the origin, `segments` facets around.
TriangleMesh makeCylinderMesh(double radius, double length, int segments = 24);
/// Sphere (UV) centred at the origin.
TriangleMesh makeSphereMesh(double radius, int segments = 16);

/// Writes the mesh as a binary STL or an OBJ (chosen by the extension), atomically.
/// @throws Error when the file cannot be written.
void saveMesh(const TriangleMesh& mesh, const std::string& path);

}  // namespace acyclic
