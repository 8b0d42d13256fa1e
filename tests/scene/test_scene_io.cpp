#include <gtest/gtest.h>

#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/scene/scene_io.hpp"
#include "acyclic/scene/scene_query.hpp"
#include "core/yaml_reader.hpp"
#include "scene/scene_yaml.hpp"
#include "support/error_of.hpp"

using namespace acyclic;

namespace {
const std::string kData = ACYCLIC_TEST_DATA_DIR;
const std::string kMeshes = kData + "/meshes";

// The InputError message of loading `text` (base folder: the test meshes).
std::string sceneErrorOf(const std::string& text) {
  return acyclic::test::errorOf([&] { loadSceneFromString(text, "s.yaml", kMeshes); });
}
}  // namespace

TEST(SceneIo, LoadsEveryMeshFormatAndBothPrimitives) {
  const Scene s = loadScene(kData + "/scenes/all_formats.yaml");
  ASSERT_EQ(s.size(), 7u);
  for (const char* name : {"stl_ascii", "stl_binary", "obj", "ply", "dae"}) {
    SCOPED_TRACE(name);
    const Obstacle& o = s.obstacle(name);
    EXPECT_EQ(o.kind(), ObstacleKind::Mesh);
    EXPECT_EQ(o.triangleCount(), 12u);
    EXPECT_EQ(o.worldNormals().size(), 12u);
    EXPECT_NE(o.sourcePath().find("meshes/cube"), std::string::npos) << o.sourcePath();
    // Outward normals survive loading and posing.
    const Vec3 c = o.bounds().center();
    for (std::size_t i = 0; i < o.triangleCount(); ++i) {
      const auto& t = o.worldMesh().triangles[i];
      const Vec3 m = (o.worldMesh().vertices[t[0]] + o.worldMesh().vertices[t[1]] + o.worldMesh().vertices[t[2]]) / 3;
      EXPECT_GT(o.worldNormals()[i].dot(m - c), 0.0);
    }
  }
  EXPECT_TRUE(s.obstacle("stl_binary").bounds().center().isApprox(Vec3(2, 0, 0), 1e-6));
  // Scale [2, 1, 0.5] then a quarter turn about z: x and y extents swap.
  EXPECT_TRUE(s.obstacle("obj").bounds().sizes().isApprox(Vec3(1, 2, 0.5), 1e-6));
  EXPECT_TRUE(s.obstacle("obj").sourceScale().isApprox(Vec3(2, 1, 0.5)));
  EXPECT_TRUE(s.obstacle("dae").bounds().center().isApprox(Vec3(0, 0, 1), 1e-6));
  EXPECT_NEAR(s.obstacle("dae").bounds().sizes().x(), 0.01, 1e-6);
  EXPECT_FALSE(s.obstacle("dae").contact());
  EXPECT_TRUE(s.obstacle("stl_ascii").contact());
  EXPECT_EQ(s.obstacle("ply").friction().value(), 0.3);
  EXPECT_FALSE(s.obstacle("obj").friction().has_value());
  EXPECT_EQ(s.obstacle("floor").kind(), ObstacleKind::Box);
  EXPECT_EQ(s.obstacle("pole").kind(), ObstacleKind::Cylinder);
  EXPECT_EQ(s.obstacle("pole").triangleCount(), static_cast<std::size_t>(4 * kCylinderFacets));
  EXPECT_EQ(s.triangleCount(), 5 * 12u + 12u + 4 * kCylinderFacets);

  // Queries see the loaded geometry: the top of the ascii STL cube is z = 0.5.
  SceneQueryData data;
  NearestPointResult r;
  ASSERT_TRUE(nearestSurfacePoint(s, Vec3(0, 0, 0.7), NearestPointRequest{}, r, data));
  EXPECT_EQ(s.obstacle(r.obstacle).name(), "stl_ascii");
  EXPECT_NEAR(r.distance, 0.2, 1e-6);
  EXPECT_TRUE(r.normal.isApprox(Vec3::UnitZ(), 1e-6));
}

TEST(SceneIo, ExampleScenesLoad) {
  const Scene flat = loadScene(std::string(ACYCLIC_DATA_DIR) + "/scenes/flat.yaml");
  ASSERT_TRUE(flat.contains("floor"));
  EXPECT_NEAR(flat.bounds().max().z(), 0.0, 1e-12);

  const Scene stairs = loadScene(std::string(ACYCLIC_DATA_DIR) + "/scenes/stairs.yaml");
  // Three 15 cm steps: the top of step k is 0.15 k above the floor.
  for (int k = 1; k <= 3; ++k) {
    const Obstacle& step = stairs.obstacle("step" + std::to_string(k));
    EXPECT_NEAR(step.bounds().max().z(), 0.15 * k, 1e-9) << step.name();
  }
  const Obstacle& rail = stairs.obstacle("handrail");
  EXPECT_LT(rail.bounds().max().y(), 0.0);  // on the right of a robot walking along +x
  // Along the slope from (0.85, z 0.95) to (1.75, z 1.40), give or take its 2 cm radius.
  EXPECT_NEAR(rail.bounds().min().x(), 0.85, 0.02);
  EXPECT_NEAR(rail.bounds().max().x(), 1.75, 0.02);
  EXPECT_NEAR(rail.bounds().min().z(), 0.95, 0.02);
  EXPECT_NEAR(rail.bounds().max().z(), 1.40, 0.02);
  // Both posts stand on the floor and reach the rail.
  for (const char* post : {"handrail_post1", "handrail_post2"}) {
    EXPECT_NEAR(stairs.obstacle(post).bounds().min().z(), 0.0, 1e-9) << post;
    EXPECT_GT(stairs.obstacle(post).bounds().max().z(), 0.94) << post;
  }
  EXPECT_FALSE(stairs.obstacle("handrail_post1").contact());
}

TEST(SceneIo, RelativePathsAreRelativeToTheFileOrBaseDir) {
  const Scene s = loadSceneFromString("obstacles:\n  - {name: m, mesh: cube.obj}\n", "inline", kMeshes);
  EXPECT_EQ(s.obstacle("m").sourcePath(), kMeshes + "/cube.obj");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: m, mesh: ../meshes/cube.obj}\n"), "(no InputError)");
}

TEST(SceneIo, EmptyObstacleListIsAnEmptyScene) {
  EXPECT_TRUE(loadSceneFromString("obstacles: []\n", "e", ".").empty());
}

TEST(SceneIo, ErrorsNameTheFileAndTheField) {
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, mesh: nope.stl}\n"),
            "s.yaml: obstacles[0].mesh (line 2): mesh file not found ('" + kMeshes + "/nope.stl')");
  // A file without triangles: assimp's or core's message, always at the field, naming the file.
  const std::string empty = sceneErrorOf("obstacles:\n  - {name: a, mesh: empty.obj}\n");
  EXPECT_EQ(empty.rfind("s.yaml: obstacles[0].mesh (line 2): ", 0), 0u) << empty;
  EXPECT_NE(empty.find("('" + kMeshes + "/empty.obj')"), std::string::npos) << empty;
  EXPECT_NE(sceneErrorOf("obstacles:\n  - {name: a, mesh: garbage.stl}\n").find("s.yaml: obstacles[0].mesh (line 2): "),
            std::string::npos);
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1]}}\n  - {name: a, box: {size: [1, 1, 1]}}\n"),
            "s.yaml: obstacles[1].name (line 3): duplicate obstacle name 'a' (names must be unique in a scene)");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, -1, 1]}}\n"),
            "s.yaml: obstacles[0].box.size (line 2): expected three positive numbers up to 1e4, got [1, -1, 1]");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, cylinder: {radius: 0, length: 1}}\n"),
            "s.yaml: obstacles[0].cylinder.radius (line 2): expected a positive number, got 0");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, cylinder: {radius: 1}}\n"),
            "s.yaml: obstacles[0].cylinder.length: missing required field");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, .nan, 1]}}\n"),
            "s.yaml: obstacles[0].box.size[1] (line 2): expected a finite number, got '.nan'");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1]}, pose: {xyz: [0, 0, .inf]}}\n"),
            "s.yaml: obstacles[0].pose.xyz[2] (line 2): expected a finite number, got '.inf'");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1]}, colour: red}\n"),
            "s.yaml: obstacles[0].colour: unknown key (expected one of: name, box, cylinder, mesh, scale, pose, "
            "friction, contact)");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1], radius: 2}}\n"),
            "s.yaml: obstacles[0].box.radius: unknown key (expected one of: size)");
  EXPECT_EQ(sceneErrorOf("obstacle: []\n"), "s.yaml: obstacle: unknown key (expected one of: obstacles)");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1]}, mesh: cube.obj}\n"),
            "s.yaml: obstacles[0] (line 2): expected exactly one of box, cylinder, mesh for obstacle 'a', got 2");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a}\n"),
            "s.yaml: obstacles[0] (line 2): expected exactly one of box, cylinder, mesh for obstacle 'a', got 0");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {box: {size: [1, 1, 1]}}\n"),
            "s.yaml: obstacles[0].name: missing required field");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1]}, scale: [1, 1, 1]}\n"),
            "s.yaml: obstacles[0].scale (line 2): scale applies to mesh obstacles only");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, mesh: cube.obj, scale: [1, 0, 1]}\n"),
            "s.yaml: obstacles[0].scale (line 2): expected three positive numbers up to 1e4, got [1, 0, 1]");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1]}, friction: -1}\n"),
            "s.yaml: obstacles[0].friction (line 2): expected a friction coefficient >= 0, got -1");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1]}, contact: maybe}\n"),
            "s.yaml: obstacles[0].contact (line 2): expected true or false, got 'maybe'");
  EXPECT_EQ(sceneErrorOf("obstacles:\n  - {name: a, box: {size: [1, 1, 1]}, pose: {xyz: [0, 0, 0], quaternion: [0, 0, "
                         "0, 2]}}\n")
                .rfind("s.yaml: obstacles[0].pose", 0),
            0u);
  EXPECT_EQ(sceneErrorOf("obstacles: {name: a}\n"), "s.yaml: obstacles (line 1): expected a list, got a map");
  EXPECT_EQ(sceneErrorOf(""), "s.yaml: expected a map of fields, got nothing");
  try {
    loadScene(kData + "/scenes/missing.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos);
  }
}

TEST(SceneIo, ObstacleListFromAnOpenNode) {
  // As the problem file will embed a scene: a sub-node of a larger document.
  const YamlReader root = YamlReader::fromString(
      "robot: hrp2\nscene:\n  obstacles:\n    - {name: f, box: {size: [1, 1, 0.1]}}\n", "problem.yaml");
  Scene s;
  s.add(Obstacle::box("existing", Vec3::Ones(), Iso3::Identity()));
  readObstacles(root["scene"]["obstacles"], kMeshes, s);
  EXPECT_EQ(s.size(), 2u);
  try {
    readObstacles(root["scene"]["obstacles"], kMeshes, s);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "problem.yaml: scene.obstacles[0].name (line 4): duplicate obstacle name 'f' (names must be unique in a "
              "scene)");
  }
  EXPECT_EQ(readScene(root["scene"], kMeshes).size(), 1u);
}
