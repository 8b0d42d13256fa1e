#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/mesh.hpp"

using namespace acyclic;

namespace {
std::string meshPath(const std::string& name) { return std::string(ACYCLIC_TEST_DATA_DIR) + "/meshes/" + name; }

void expectUnitCube(const TriangleMesh& m, const Vec3& center = Vec3::Zero(), double size = 1.0) {
  EXPECT_EQ(m.triangles.size(), 12u);
  const auto b = m.bounds();
  EXPECT_TRUE(b.min().isApprox(center - Vec3::Constant(size / 2), 1e-6)) << b.min().transpose();
  EXPECT_TRUE(b.max().isApprox(center + Vec3::Constant(size / 2), 1e-6)) << b.max().transpose();
  // Outward normals: each face normal points away from the centre.
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const Vec3 c = (m.vertices[m.triangles[i][0]] + m.vertices[m.triangles[i][1]] + m.vertices[m.triangles[i][2]]) / 3;
    EXPECT_GT(m.faceNormal(i).dot(c - center), 0.0) << "face " << i;
  }
}
}  // namespace

class MeshFormats : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshFormats, LoadsUnitCube) { expectUnitCube(loadMesh(meshPath(GetParam()))); }

INSTANTIATE_TEST_SUITE_P(Formats, MeshFormats,
                         ::testing::Values("cube_ascii.stl", "cube_binary.stl", "cube.obj", "cube.ply"));

TEST(Mesh, DaeHonoursUnitAndNodeTransform) {
  // The fixture is in centimetres with a 100 cm node offset along z.
  const TriangleMesh m = loadMesh(meshPath("cube_cm_offset.dae"));
  expectUnitCube(m, Vec3(0, 0, 1.0), 0.01);
}

TEST(Mesh, ScaleIsApplied) {
  MeshLoadOptions o;
  o.scale = Vec3(2, 3, 4);
  const auto b = loadMesh(meshPath("cube.obj"), o).bounds();
  EXPECT_TRUE(b.sizes().isApprox(Vec3(2, 3, 4)));
}

TEST(Mesh, MissingFileNamesTheFile) {
  try {
    loadMesh(meshPath("nope.stl"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nope.stl"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos);
  }
}

TEST(Mesh, NoTrianglesIsAnError) {
  try {
    loadMesh(meshPath("empty.obj"));
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("empty.obj"), std::string::npos);
  }
}

TEST(Mesh, GarbageIsAnError) { EXPECT_THROW(loadMesh(meshPath("garbage.stl")), InputError); }

TEST(Mesh, PrimitivesHaveOutwardNormals) {
  expectUnitCube(makeBoxMesh(Vec3::Ones()));
  const TriangleMesh c = makeCylinderMesh(0.5, 2.0, 32);
  for (std::size_t i = 0; i < c.triangles.size(); ++i) {
    const Vec3 ctr =
        (c.vertices[c.triangles[i][0]] + c.vertices[c.triangles[i][1]] + c.vertices[c.triangles[i][2]]) / 3;
    EXPECT_GT(c.faceNormal(i).dot(ctr), 0.0);
  }
  const TriangleMesh s = makeSphereMesh(1.0, 16);
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    const Vec3 ctr =
        (s.vertices[s.triangles[i][0]] + s.vertices[s.triangles[i][1]] + s.vertices[s.triangles[i][2]]) / 3;
    EXPECT_GT(s.faceNormal(i).dot(ctr), 0.0);
  }
}

TEST(Mesh, SaveRoundTripsThroughStlAndObj) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_mesh";
  std::filesystem::create_directories(dir);
  const TriangleMesh box = makeBoxMesh(Vec3(1, 2, 3));
  for (const char* name : {"box.stl", "box.obj"}) {
    const std::string p = (dir / name).string();
    saveMesh(box, p);
    const TriangleMesh back = loadMesh(p);
    EXPECT_EQ(back.triangles.size(), 12u);
    EXPECT_TRUE(back.bounds().sizes().isApprox(Vec3(1, 2, 3), 1e-6));
  }
  EXPECT_THROW(saveMesh(box, (dir / "box.xyz").string()), InputError);
}

namespace {
// A bumpy height field of 2 * n * n triangles, with one quad left whole in the OBJ and PLY
// files (polygons are split into fans).
TriangleMesh heightField(int n) {
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.vertices.emplace_back(0.1 * i, 0.1 * j, 0.02 * std::sin(0.7 * i) * std::cos(0.3 * j));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.triangles.emplace_back(a, b, c);
      m.triangles.emplace_back(a, c, d);
    }
  return m;
}

// a has b's triangles in b's order (corners within the files' float / 9-digit rounding).
void expectSameTriangles(const TriangleMesh& a, const TriangleMesh& b) {
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t t = 0; t < a.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      ASSERT_LT((a.vertices[a.triangles[t][k]] - b.vertices[b.triangles[t][k]]).cwiseAbs().maxCoeff(), 1e-7)
          << "triangle " << t << " corner " << k;
}
}  // namespace

// The native readers (binary STL, plain OBJ, PLY) give the file's triangles in the file's order.
TEST(Mesh, NativeReadersKeepTheFilesTriangles) {
  const std::string dir = ::testing::TempDir();
  const TriangleMesh m = heightField(12);
  for (const std::string name : {"native.stl", "native.obj"}) {
    const std::string path = dir + "/" + name;
    saveMesh(m, path);
    expectSameTriangles(loadMesh(path), m);
  }
  // STL: corners at the same coordinates are one vertex (a height field's (n + 1)^2).
  EXPECT_EQ(loadMesh(dir + "/native.stl").vertices.size(), 13u * 13u);
  // PLY, binary and ASCII, with an extra vertex property and a quad.
  for (const bool binary : {true, false}) {
    const std::string path = dir + (binary ? "/native_b.ply" : "/native_a.ply");
    std::string out = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                      " 1.0\nelement vertex " + std::to_string(m.vertices.size()) +
                      "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nelement face " +
                      std::to_string(m.triangles.size() - 1) + "\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); };
    for (const Vec3& v : m.vertices) {
      const float f[3] = {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
      if (binary) {
        put(f, sizeof(f));
        const unsigned char red = 7;
        put(&red, 1);
      } else {
        char line[96];
        std::snprintf(line, sizeof(line), "%.9g %.9g %.9g 7\n", f[0], f[1], f[2]);
        out += line;
      }
    }
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      std::vector<int> face(m.triangles[t].data(), m.triangles[t].data() + 3);
      if (t == 0) face = {m.triangles[0][0], m.triangles[0][1], m.triangles[0][2], m.triangles[1][2]};  // a quad
      if (t == 1) continue;
      if (binary) {
        const unsigned char n = static_cast<unsigned char>(face.size());
        put(&n, 1);
        put(face.data(), 4 * face.size());
      } else {
        out += std::to_string(face.size());
        for (int i : face) out += " " + std::to_string(i);
        out += "\n";
      }
    }
    {
      std::FILE* f = std::fopen(path.c_str(), "wb");
      ASSERT_NE(f, nullptr);
      std::fwrite(out.data(), 1, out.size(), f);
      std::fclose(f);
    }
    expectSameTriangles(loadMesh(path), m);
  }
}

// The triangle budget (resource policy): a mesh with more triangles than allowed is bad input
// naming the file and the count, for every reader (binary STL from its header, the native OBJ
// and PLY readers, assimp for ASCII STL and COLLADA); at the budget it loads.
TEST(Mesh, MoreTrianglesThanTheBudgetIsAnError) {
  for (const char* name : {"cube_ascii.stl", "cube_binary.stl", "cube.obj", "cube.ply", "cube_cm_offset.dae"}) {
    MeshLoadOptions o;
    o.maxTriangles = 11;
    try {
      loadMesh(meshPath(name), o);
      ADD_FAILURE() << name << " loaded with a budget of 11 triangles";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(name), std::string::npos) << what;
      EXPECT_NE(what.find("12 triangles, more than 11"), std::string::npos) << what;
    }
    o.maxTriangles = 12;
    EXPECT_EQ(loadMesh(meshPath(name), o).triangles.size(), 12u) << name;
  }
  EXPECT_EQ(MeshLoadOptions().maxTriangles, limits::kMaxMeshTriangles);
}
