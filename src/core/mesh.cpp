#include "acyclic/core/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <sstream>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"

namespace acyclic {

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;  // empty: min = +max, max = -max
  for (const auto& v : vertices) box.extend(v);
  return box;
}

Vec3 TriangleMesh::faceNormal(std::size_t i) const {
  const auto& t = triangles[i];
  const Vec3 n = (vertices[t[1]] - vertices[t[0]]).cross(vertices[t[2]] - vertices[t[0]]);
  const double len = n.norm();
  return len > 0 ? Vec3(n / len) : Vec3::Zero();
}

void TriangleMesh::transform(const Iso3& X) {
  for (auto& v : vertices) v = X * v;
}

void TriangleMesh::append(const TriangleMesh& other) {
  const int off = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.emplace_back(t.array() + off);
}

namespace {
void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, bool applyTransforms,
             TriangleMesh& out) {
  const aiMatrix4x4 X = applyTransforms ? parent * node->mTransformation : parent;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int off = static_cast<int>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = X * mesh->mVertices[v];
      out.vertices.emplace_back(p.x, p.y, p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines after triangulation
      out.triangles.emplace_back(off + static_cast<int>(face.mIndices[0]), off + static_cast<int>(face.mIndices[1]),
                                 off + static_cast<int>(face.mIndices[2]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], X, applyTransforms, out);
}
}  // namespace

TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options) {
  if (const std::string why = whyNotReadable(path); !why.empty())
    throw InputError(path, "", why == "not found" ? "mesh file not found" : "mesh file " + why);
  checkFileSize(path, limits::kMaxMeshFileBytes);
  Assimp::Importer importer;
  // Keep the file's vertices (no JoinIdenticalVertices: it would reorder nothing but costs
  // time); triangulate polygons, drop points/lines.
  // URDF meshes are used in their own frame: do not let the COLLADA loader rotate Z_UP files to Y up.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_SortByPType | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)) {
    throw InputError(path, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  TriangleMesh mesh;
  collect(scene, scene->mRootNode, aiMatrix4x4(), options.applyNodeTransforms, mesh);
  if (mesh.triangles.empty()) throw InputError(path, "", "mesh has no triangles");
  for (auto& v : mesh.vertices) {
    v = v.cwiseProduct(options.scale);
    if (!v.allFinite()) throw InputError(path, "", "mesh has a non-finite vertex coordinate");
    // Scaled vertices far beyond any scene (a scale of 1e300) break the geometry code
    // (Eigen's eigen solvers stop converging): bad input.
    if (v.cwiseAbs().maxCoeff() > limits::kMaxCoordinate)
      throw InputError(path, "",
                       "mesh vertex coordinate " + formatNumber(v.cwiseAbs().maxCoeff()) + " beyond +-" +
                           formatNumber(limits::kMaxCoordinate) +
                           " m after scaling (resource policy, docs/reliability.md)");
  }
  return mesh;
}

TriangleMesh makeBoxMesh(const Vec3& size) {
  TriangleMesh m;
  const Vec3 h = 0.5 * size;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  const int f[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                        {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : f) m.triangles.emplace_back(t[0], t[1], t[2]);
  return m;
}

TriangleMesh makeCylinderMesh(double radius, double length, int segments) {
  TriangleMesh m;
  const double h = 0.5 * length;
  for (int i = 0; i < segments; ++i) {
    const double a = 2 * M_PI * i / segments;
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), -h);
    m.vertices.emplace_back(radius * std::cos(a), radius * std::sin(a), h);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0, 0, -h);
  m.vertices.emplace_back(0, 0, h);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom, b1, b0);
    m.triangles.emplace_back(bottom + 1, t0, t1);
  }
  return m;
}

TriangleMesh makeSphereMesh(double radius, int segments) {
  TriangleMesh m;
  const int rings = segments / 2;
  m.vertices.emplace_back(0, 0, -radius);
  for (int r = 1; r < rings; ++r) {
    const double phi = -M_PI / 2 + M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double th = 2 * M_PI * s / segments;
      m.vertices.emplace_back(radius * std::cos(phi) * std::cos(th), radius * std::cos(phi) * std::sin(th),
                              radius * std::sin(phi));
    }
  }
  m.vertices.emplace_back(0, 0, radius);
  const int top = static_cast<int>(m.vertices.size()) - 1;
  auto idx = [&](int r, int s) { return 1 + (r - 1) * segments + (s % segments); };
  for (int s = 0; s < segments; ++s) m.triangles.emplace_back(0, idx(1, s + 1), idx(1, s));
  for (int r = 1; r < rings - 1; ++r)
    for (int s = 0; s < segments; ++s) {
      m.triangles.emplace_back(idx(r, s), idx(r, s + 1), idx(r + 1, s + 1));
      m.triangles.emplace_back(idx(r, s), idx(r + 1, s + 1), idx(r + 1, s));
    }
  for (int s = 0; s < segments; ++s) m.triangles.emplace_back(top, idx(rings - 1, s), idx(rings - 1, s + 1));
  return m;
}

void saveMesh(const TriangleMesh& mesh, const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  std::string out;
  if (ext == ".obj" || ext == ".OBJ") {
    std::ostringstream os;
    os.precision(9);
    os << "# written by acyclic\n";
    for (const auto& v : mesh.vertices) os << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    for (const auto& t : mesh.triangles) os << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    out = os.str();
  } else if (ext == ".stl" || ext == ".STL") {
    out.assign(80, '\0');
    const std::string header = "acyclic binary STL";
    std::memcpy(&out[0], header.data(), header.size());
    auto put = [&out](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
    const std::uint32_t n = static_cast<std::uint32_t>(mesh.triangles.size());
    put(&n, 4);
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const Vec3 nn = mesh.faceNormal(i);
      float buf[12];
      for (int k = 0; k < 3; ++k) buf[k] = static_cast<float>(nn[k]);
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) buf[3 + 3 * c + k] = static_cast<float>(mesh.vertices[mesh.triangles[i][c]][k]);
      put(buf, sizeof(buf));
      const std::uint16_t attr = 0;
      put(&attr, 2);
    }
  } else {
    throw InputError(path, "", "unsupported mesh extension '" + ext + "', expected .stl or .obj");
  }
  writeFileAtomic(path, out);
}

}  // namespace acyclic
