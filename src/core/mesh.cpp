#include "acyclic/core/mesh.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <array>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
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

namespace {

// ----------------------------------------------------------------------------------------
// Native readers of the plain formats large scenes come in (binary STL, OBJ with only v and
// f lines, PLY with one vertex and one face element): assimp's importers plus its
// JoinIdenticalVertices take about 10 s for 10^6 triangles, these well under one. Anything they
// do not handle exactly (ASCII STL, OBJ materials, groups or texture indices, other PLY
// layouts) returns false and goes to assimp. Triangles keep the file's order (polygons as
// fans, as assimp's triangulation); vertices are the file's (OBJ, PLY) or the distinct
// corners in first-seen order (STL).

std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path, "", std::string("cannot open mesh file: ") + std::strerror(errno));
  const std::streamsize n = in.tellg();
  std::string bytes(static_cast<std::size_t>(std::max<std::streamsize>(0, n)), '\0');
  in.seekg(0);
  if (n > 0 && !in.read(&bytes[0], n)) throw InputError(path, "", "cannot read mesh file");
  return bytes;
}

// Corners of a triangle soup merged by their exact float coordinates (open addressing).
class CornerMerger {
 public:
  explicit CornerMerger(std::size_t corners) {
    std::size_t cap = 16;
    while (cap < 2 * corners) cap *= 2;
    slots_.assign(cap, -1);
    mask_ = cap - 1;
  }
  int add(const float p[3], TriangleMesh& mesh) {
    std::uint32_t k[3];
    std::memcpy(k, p, sizeof(k));
    for (auto& v : k)
      if (v == 0x80000000u) v = 0;  // -0 and +0 are the same point
    std::uint64_t h = (k[0] * 0x9E3779B97F4A7C15ull) ^ (k[1] * 0xC2B2AE3D27D4EB4Full) ^ (k[2] * 0x165667B19E3779F9ull);
    h ^= h >> 29;
    for (std::size_t i = h & mask_;; i = (i + 1) & mask_) {
      const int s = slots_[i];
      if (s < 0) {
        slots_[i] = static_cast<int>(keys_.size());
        keys_.push_back({k[0], k[1], k[2]});
        mesh.vertices.emplace_back(p[0], p[1], p[2]);
        return slots_[i];
      }
      const auto& e = keys_[static_cast<std::size_t>(s)];
      if (e[0] == k[0] && e[1] == k[1] && e[2] == k[2]) return s;
    }
  }

 private:
  std::vector<int> slots_;
  std::vector<std::array<std::uint32_t, 3>> keys_;
  std::size_t mask_ = 0;
};

std::string tooManyTriangles(std::uint64_t n, int max) {
  return "mesh has " + std::to_string(n) + " triangles, more than " + std::to_string(max) +
         " (resource policy, docs/reliability.md)";
}

bool readBinaryStl(const std::string& path, const std::string& b, int maxTriangles, TriangleMesh& out) {
  if (b.size() < 84) return false;
  std::uint32_t n;
  std::memcpy(&n, b.data() + 80, 4);
  if (b.size() != 84 + 50 * static_cast<std::uint64_t>(n)) return false;  // ASCII (or broken): assimp
  if (n > static_cast<std::uint32_t>(std::max(0, maxTriangles)))
    throw InputError(path, "", tooManyTriangles(n, maxTriangles));
  out.vertices.reserve(n / 2 + 16);
  out.triangles.reserve(n);
  CornerMerger merge(3 * static_cast<std::size_t>(n));
  const char* p = b.data() + 84;
  for (std::uint32_t t = 0; t < n; ++t, p += 50) {
    float f[12];
    std::memcpy(f, p, sizeof(f));
    out.triangles.emplace_back(merge.add(f + 3, out), merge.add(f + 6, out), merge.add(f + 9, out));
  }
  return true;
}

const char* skipSpaces(const char* p, const char* end) {
  while (p < end && (*p == ' ' || *p == '\t' || *p == '\r')) ++p;
  return p;
}

bool parseDouble(const char*& p, const char* end, double& v) {
  p = skipSpaces(p, end);
  char* e = nullptr;
  v = std::strtod(p, &e);  // the line ends in '\n' or the buffer's terminating '\0'
  if (e == p || e > end) return false;
  p = e;
  return true;
}

bool parseLong(const char*& p, const char* end, long& v) {
  p = skipSpaces(p, end);
  char* e = nullptr;
  v = std::strtol(p, &e, 10);
  if (e == p || e > end) return false;
  p = e;
  return true;
}

bool readSimpleObj(const std::string& b, TriangleMesh& out) {
  const char* p = b.c_str();
  const char* end = p + b.size();
  std::vector<int> poly;
  while (p < end) {
    const char* eol = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!eol) eol = end;
    const char* q = skipSpaces(p, eol);
    if (q + 1 < eol && q[0] == 'v' && (q[1] == ' ' || q[1] == '\t')) {
      q += 1;
      double x, y, z;
      if (!parseDouble(q, eol, x) || !parseDouble(q, eol, y) || !parseDouble(q, eol, z)) return false;
      out.vertices.emplace_back(x, y, z);
    } else if (q + 1 < eol && q[0] == 'f' && (q[1] == ' ' || q[1] == '\t')) {
      q += 1;
      poly.clear();
      while (true) {
        q = skipSpaces(q, eol);
        if (q >= eol) break;
        long i;
        if (!parseLong(q, eol, i)) return false;
        if (q < eol && *q == '/') return false;  // texture / normal indices: assimp
        const long nv = static_cast<long>(out.vertices.size());
        if (i < 0) i += nv + 1;  // relative index
        if (i < 1 || i > nv) return false;
        poly.push_back(static_cast<int>(i - 1));
      }
      for (std::size_t k = 2; k < poly.size(); ++k) out.triangles.emplace_back(poly[0], poly[k - 1], poly[k]);
    } else if (q < eol && *q != '#') {
      return false;  // materials, groups, normals, ...: assimp
    }
    p = eol + 1;
  }
  return true;
}

// Bytes of a PLY scalar type (0: not a scalar type).
int plyTypeSize(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

// A PLY scalar of type t at q (binary little endian).
double plyScalar(const char* q, const std::string& t) {
  if (t == "float" || t == "float32") {
    float f;
    std::memcpy(&f, q, 4);
    return f;
  }
  if (t == "double" || t == "float64") {
    double d;
    std::memcpy(&d, q, 8);
    return d;
  }
  if (t == "char" || t == "int8") return static_cast<double>(static_cast<signed char>(*q));
  if (t == "uchar" || t == "uint8") return static_cast<double>(static_cast<unsigned char>(*q));
  if (t == "short" || t == "int16") {
    std::int16_t v;
    std::memcpy(&v, q, 2);
    return v;
  }
  if (t == "ushort" || t == "uint16") {
    std::uint16_t v;
    std::memcpy(&v, q, 2);
    return v;
  }
  if (t == "int" || t == "int32") {
    std::int32_t v;
    std::memcpy(&v, q, 4);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, q, 4);
  return v;
}

// What readPly reads of a PLY header.
struct PlyHeader {
  std::string format;
  std::size_t nv = 0, nf = 0;
  std::vector<std::string> vertexTypes;
  std::string countType, indexType;
};

// The header (the text before end_header): false unless it has the elements readPly reads.
bool readPlyHeader(const std::string& text, PlyHeader& h) {
  std::istringstream header(text);
  std::string line;
  int element = 0;  // 1 vertex, 2 face
  while (std::getline(header, line)) {
    std::istringstream ls(line);
    std::string w;
    ls >> w;
    if (w == "format") {
      ls >> h.format;
    } else if (w == "element") {
      std::string name;
      std::size_t count = 0;
      ls >> name >> count;
      if (name == "vertex" && element == 0) {
        element = 1, h.nv = count;
      } else if (name == "face" && element == 1) {
        element = 2, h.nf = count;
      } else {
        return false;
      }
    } else if (w == "property") {
      std::string t;
      ls >> t;
      if (element == 1) {
        if (t == "list" || plyTypeSize(t) == 0) return false;
        h.vertexTypes.push_back(t);
      } else if (element == 2) {
        if (t != "list" || !h.indexType.empty()) return false;
        ls >> h.countType >> h.indexType;
        if (plyTypeSize(h.countType) == 0 || plyTypeSize(h.indexType) == 0 || h.indexType == "float" ||
            h.indexType == "double")
          return false;
      } else {
        return false;
      }
    } else if (w != "comment" && w != "obj_info" && w != "ply" && !w.empty()) {
      return false;
    }
  }
  if (h.vertexTypes.size() < 3 || h.indexType.empty()) return false;
  for (int k = 0; k < 3; ++k)
    if (h.vertexTypes[k] != "float" && h.vertexTypes[k] != "double" && h.vertexTypes[k] != "float32" &&
        h.vertexTypes[k] != "float64")
      return false;
  return true;
}

// The ASCII body from b[pos].
bool readPlyAscii(const std::string& b, std::size_t pos, const PlyHeader& h, TriangleMesh& out) {
  std::vector<long> poly;
  const char* p = b.c_str() + pos;
  const char* end = b.c_str() + b.size();
  for (std::size_t i = 0; i < h.nv; ++i) {
    double v[3], skip;
    for (double& c : v)
      if (!parseDouble(p, end, c)) return false;
    for (std::size_t k = 3; k < h.vertexTypes.size(); ++k)
      if (!parseDouble(p, end, skip)) return false;
    out.vertices.emplace_back(v[0], v[1], v[2]);
  }
  for (std::size_t i = 0; i < h.nf; ++i) {
    long n;
    while (p < end && (*p == '\n' || *p == ' ')) ++p;
    if (!parseLong(p, end, n) || n < 0) return false;
    poly.resize(static_cast<std::size_t>(n));
    for (long& k : poly) {
      while (p < end && *p == '\n') ++p;
      if (!parseLong(p, end, k) || k < 0 || k >= static_cast<long>(h.nv)) return false;
    }
    for (std::size_t k = 2; k < poly.size(); ++k)
      out.triangles.emplace_back(static_cast<int>(poly[0]), static_cast<int>(poly[k - 1]), static_cast<int>(poly[k]));
  }
  return true;
}

// The binary little-endian body from b[pos].
bool readPlyBinary(const std::string& b, std::size_t pos, const PlyHeader& h, TriangleMesh& out) {
  std::vector<long> poly;
  std::size_t stride = 0;
  for (const auto& t : h.vertexTypes) stride += static_cast<std::size_t>(plyTypeSize(t));
  if (pos + h.nv * stride > b.size()) return false;
  const char* p = b.data() + pos;
  for (std::size_t i = 0; i < h.nv; ++i, p += stride) {
    const char* q = p;
    double v[3];
    for (int k = 0; k < 3; ++k) {
      v[k] = plyScalar(q, h.vertexTypes[static_cast<std::size_t>(k)]);
      q += plyTypeSize(h.vertexTypes[static_cast<std::size_t>(k)]);
    }
    out.vertices.emplace_back(v[0], v[1], v[2]);
  }
  const char* end = b.data() + b.size();
  const std::size_t cs = static_cast<std::size_t>(plyTypeSize(h.countType));
  const std::size_t is = static_cast<std::size_t>(plyTypeSize(h.indexType));
  for (std::size_t i = 0; i < h.nf; ++i) {
    if (p + cs > end) return false;
    const double n = plyScalar(p, h.countType);
    p += cs;
    if (n < 0 || p + static_cast<std::size_t>(n) * is > end) return false;
    poly.resize(static_cast<std::size_t>(n));
    for (long& k : poly) {
      const double d = plyScalar(p, h.indexType);
      p += is;
      if (d < 0 || d >= static_cast<double>(h.nv)) return false;
      k = static_cast<long>(d);
    }
    for (std::size_t k = 2; k < poly.size(); ++k)
      out.triangles.emplace_back(static_cast<int>(poly[0]), static_cast<int>(poly[k - 1]), static_cast<int>(poly[k]));
  }
  return true;
}

// PLY with exactly the elements `vertex` (float or double x, y, z first, other scalar
// properties after) and `face` (one list property), ASCII or binary little endian.
bool readPly(const std::string& b, TriangleMesh& out) {
  if (b.compare(0, 4, "ply\n") != 0 && b.compare(0, 5, "ply\r\n") != 0) return false;
  const std::size_t headerEnd = b.find("end_header");
  if (headerEnd == std::string::npos) return false;
  PlyHeader h;
  if (!readPlyHeader(b.substr(0, headerEnd), h)) return false;
  std::size_t pos = b.find('\n', headerEnd);
  if (pos == std::string::npos) return false;
  ++pos;
  out.vertices.reserve(h.nv);
  out.triangles.reserve(h.nf);
  if (h.format == "ascii") return readPlyAscii(b, pos, h, out);
  if (h.format != "binary_little_endian") return false;
  return readPlyBinary(b, pos, h, out);
}

bool readNative(const std::string& path, int maxTriangles, TriangleMesh& out) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".stl" && ext != ".obj" && ext != ".ply") return false;
  const std::string bytes = readBytes(path);
  bool ok = false;
  if (ext == ".stl") ok = readBinaryStl(path, bytes, maxTriangles, out);
  if (ext == ".obj") ok = readSimpleObj(bytes, out);
  if (ext == ".ply") ok = readPly(bytes, out);
  if (!ok) out = TriangleMesh();
  return ok;
}

}  // namespace

namespace {
// Scales the vertices and refuses non-finite ones and ones far beyond any scene (a scale of
// 1e300 breaks the geometry code: Eigen's eigen solvers stop converging): bad input.
void scaleAndCheck(const std::string& path, const MeshLoadOptions& options, TriangleMesh& mesh) {
  if (mesh.triangles.size() > static_cast<std::size_t>(std::max(0, options.maxTriangles)))
    throw InputError(path, "", tooManyTriangles(mesh.triangles.size(), options.maxTriangles));
  for (auto& v : mesh.vertices) {
    v = v.cwiseProduct(options.scale);
    if (!v.allFinite()) throw InputError(path, "", "mesh has a non-finite vertex coordinate");
    if (v.cwiseAbs().maxCoeff() > limits::kMaxCoordinate)
      throw InputError(path, "",
                       "mesh vertex coordinate " + formatNumber(v.cwiseAbs().maxCoeff()) + " beyond +-" +
                           formatNumber(limits::kMaxCoordinate) +
                           " m after scaling (resource policy, docs/reliability.md)");
  }
}
}  // namespace

TriangleMesh loadMesh(const std::string& path, const MeshLoadOptions& options) {
  if (const std::string why = whyNotReadable(path); !why.empty())
    throw InputError(path, "", why == "not found" ? "mesh file not found" : "mesh file " + why);
  checkFileSize(path, limits::kMaxMeshFileBytes);
  {
    TriangleMesh mesh;
    if (readNative(path, options.maxTriangles, mesh)) {
      if (mesh.triangles.empty()) throw InputError(path, "", "mesh has no triangles");
      scaleAndCheck(path, options, mesh);
      return mesh;
    }
  }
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
  std::uint64_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  if (faces > static_cast<std::uint64_t>(std::max(0, options.maxTriangles)))
    throw InputError(path, "", tooManyTriangles(faces, options.maxTriangles));
  TriangleMesh mesh;
  collect(scene, scene->mRootNode, aiMatrix4x4(), options.applyNodeTransforms, mesh);
  if (mesh.triangles.empty()) throw InputError(path, "", "mesh has no triangles");
  scaleAndCheck(path, options, mesh);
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
