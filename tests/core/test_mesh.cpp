#include <gtest/gtest.h>

#include <filesystem>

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
