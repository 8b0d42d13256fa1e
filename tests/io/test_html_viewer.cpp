// HTML viewer export (io/html_viewer.hpp): the page embeds three.js, every mesh once and one
// pose per robot geometry and state, and reports missing three.js or bad plans clearly.
// Rendering in a real browser is tested in tests/app/test_viewer_browser.cpp.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "acyclic/core/error.hpp"
#include "acyclic/io/html_viewer.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/scene/scene.hpp"
#include "io/viewer_page.hpp"
#include "planner/motion_plan_fixture.hpp"
#include "planner/plan_fixture.hpp"

using namespace acyclic;

namespace {

bool haveThree() {
  try {
    findThreeJs();
    return true;
  } catch (const Error&) {
    return false;
  }
}

std::vector<unsigned char> unbase64(const std::string& s) {
  auto val = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    return c == '+' ? 62 : c == '/' ? 63 : -1;
  };
  std::vector<unsigned char> out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    const int d = val(c);
    if (d < 0) break;
    v = (v << 6) | d;
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((v >> bits) & 0xff));
    }
  }
  return out;
}

template <class T>
std::vector<T> decode(const std::string& s) {
  const auto bytes = unbase64(s);
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

// The JSON embedded in the page (between the data script's tags).
nlohmann::json pageData(const std::string& html) {
  const std::string open = "<script id=\"acyclic-data\" type=\"application/json\">";
  const auto a = html.find(open);
  EXPECT_NE(a, std::string::npos);
  const auto b = html.find("</script>", a);
  return nlohmann::json::parse(html.substr(a + open.size(), b - a - open.size()));
}

}  // namespace

TEST(HtmlViewer, Base64MatchesRfc4648) {
  // RFC 4648 section 10 test vectors.
  const char* in[] = {"", "f", "fo", "foo", "foob", "fooba", "foobar"};
  const char* out[] = {"", "Zg==", "Zm8=", "Zm9v", "Zm9vYg==", "Zm9vYmE=", "Zm9vYmFy"};
  for (int i = 0; i < 7; ++i) EXPECT_EQ(viewer::base64(in[i], std::strlen(in[i])), out[i]) << in[i];
}

TEST(HtmlViewer, EmbedsMeshesOnceAndOnePosePerGeometryAndState) {
  if (!haveThree()) GTEST_SKIP() << "three.js (Debian libjs-three) not installed";
  test::HyqPlanFixture f;
  const std::string html = planToHtml(f.problem, f.plan);
  EXPECT_NE(html.find("REVISION"), std::string::npos) << "three.js not inlined";
  EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "the page must not load anything";
  const nlohmann::json d = pageData(html);

  const auto& geoms = f.problem.robot->collision.geometries();
  ASSERT_EQ(d["robot"].size(), geoms.size());
  ASSERT_EQ(d["scene"].size(), f.problem.scene->size());
  for (std::size_t g = 0; g < geoms.size(); ++g) {
    const auto v = decode<float>(d["robot"][g]["vertices"].get<std::string>());
    const auto t = decode<std::uint32_t>(d["robot"][g]["triangles"].get<std::string>());
    ASSERT_EQ(v.size(), 3 * geoms[g].mesh.vertices.size()) << geoms[g].name;
    ASSERT_EQ(t.size(), 3 * geoms[g].mesh.triangles.size()) << geoms[g].name;
    EXPECT_FLOAT_EQ(v[1], static_cast<float>(geoms[g].mesh.vertices[0].y()));
    EXPECT_EQ(t.back(), static_cast<std::uint32_t>(geoms[g].mesh.triangles.back().z()));
  }

  // Poses: X_WG = X_WF * X_FG from forward kinematics, 7 floats per geometry and state.
  const auto poses = decode<float>(d["poses"].get<std::string>());
  const std::size_t ns = f.plan.states.size();
  ASSERT_EQ(poses.size(), 7 * geoms.size() * ns);
  RobotData data(f.problem.robot->model);
  forwardKinematics(f.problem.robot->model, data, f.plan.states[ns - 1].q);
  const std::size_t g = geoms.size() - 1;
  const Iso3 X_WG = data.X_WF[geoms[g].frame] * geoms[g].X_FG;
  const Quat q(X_WG.linear());
  const float* p = &poses[7 * ((ns - 1) * geoms.size() + g)];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], X_WG.translation()[k], 1e-6);
  EXPECT_NEAR(std::abs(p[3] * q.x() + p[4] * q.y() + p[5] * q.z() + p[6] * q.w()), 1.0, 1e-6);

  // States: contacts, and the transition labels.
  ASSERT_EQ(d["states"].size(), ns);
  EXPECT_EQ(d["states"][0]["contacts"].size(), f.plan.states[0].contacts.size());
  EXPECT_EQ(d["states"][1]["broke"], f.plan.states[1].broke);
  EXPECT_EQ(d["states"][1]["contacts"][0]["limb"], f.plan.states[1].contacts[0].limb);
  EXPECT_DOUBLE_EQ(d["states"][1]["contacts"][0]["mu"].get<double>(), f.plan.states[1].contacts[0].friction);
}

TEST(HtmlViewer, EscapesScriptEndInNames) {
  if (!haveThree()) GTEST_SKIP() << "three.js (Debian libjs-three) not installed";
  test::HyqPlanFixture f;
  f.plan.problem = "a</script><b>";
  const std::string html = planToHtml(f.problem, f.plan);
  EXPECT_EQ(html.find("a</script>"), std::string::npos);
  EXPECT_NE(html.find("<title>acyclic: a&lt;/script&gt;&lt;b&gt;"), std::string::npos);
  EXPECT_EQ(pageData(html)["title"].get<std::string>().rfind("acyclic: a</script><b>", 0), 0u);
}

TEST(HtmlViewer, ErrorsNameTheProblem) {
  test::HyqPlanFixture f;
  HtmlViewerOptions o;
  o.threeJsPath = "/nonexistent/three.min.js";
  try {
    planToHtml(f.problem, f.plan, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "three.js not found at '/nonexistent/three.min.js' (HtmlViewerOptions::threeJsPath)");
  }
  if (!haveThree()) GTEST_SKIP() << "three.js (Debian libjs-three) not installed";
  f.plan.states[1].q.resize(3);
  try {
    planToHtml(f.problem, f.plan);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("states[1].q: expected " + std::to_string(f.problem.robot->model.nq()) +
                                         " values for robot"),
              std::string::npos)
        << e.what();
  }
  f.plan.states.clear();
  try {
    planToHtml(f.problem, f.plan);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("states: the plan has no state to show"), std::string::npos) << e.what();
  }
}

TEST(HtmlViewer, WritesTheFile) {
  if (!haveThree()) GTEST_SKIP() << "three.js (Debian libjs-three) not installed";
  test::HyqPlanFixture f;
  const auto path = std::filesystem::temp_directory_path() / "acyclic_test_html_viewer.html";
  writePlanHtml(f.problem, f.plan, path.string());
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, planToHtml(f.problem, f.plan));
  std::filesystem::remove(path);
}

TEST(HtmlViewer, EmbedsReachableVolumesPosedPerState) {
  if (!haveThree()) GTEST_SKIP() << "three.js (Debian libjs-three) not installed";
  test::HyqPlanFixture f;
  const RobotDescription& robot = *f.problem.robot;
  std::vector<ConvexPolytope> roms(robot.limbs.size());
  for (auto& r : roms) r.mesh = makeBoxMesh(Vec3(0.2, 0.3, 0.4));  // stand-ins for W^k
  const ReachabilityVolumes volumes(robot, roms);
  HtmlViewerOptions o;
  o.volumes = &volumes;
  const nlohmann::json d = pageData(planToHtml(f.problem, f.plan, o));
  const std::size_t nboxes = volumes.trunk().boxes.size(), nvol = nboxes + robot.limbs.size();
  ASSERT_EQ(d["volumes"].size(), nvol);
  EXPECT_EQ(d["volumes"][0]["kind"], "trunk");
  EXPECT_EQ(d["volumes"][nvol - 1]["kind"], "limb");
  EXPECT_EQ(d["volumes"][nvol - 1]["name"], "W/" + robot.limbs.back().name);
  const auto poses = decode<float>(d["volumePoses"].get<std::string>());
  const std::size_t ns = f.plan.states.size();
  ASSERT_EQ(poses.size(), 7 * nvol * ns);
  const Iso3 X_WL = volumes.limbRootPlacement(static_cast<int>(robot.limbs.size()) - 1, f.plan.states[ns - 1].root);
  const float* p = &poses[7 * ((ns - 1) * nvol + nvol - 1)];
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], X_WL.translation()[k], 1e-6);
  // Without volumes: none embedded.
  EXPECT_TRUE(pageData(planToHtml(f.problem, f.plan))["volumes"].empty());
}

TEST(HtmlViewer, EmbedsTheMotionPerSample) {
  if (!haveThree()) GTEST_SKIP() << "three.js (Debian libjs-three) not installed";
  const test::HyqMotionFixture f;
  const Motion& motion = f.plan.motion;
  ASSERT_FALSE(motion.empty());
  const nlohmann::json d = pageData(planToHtml(f.problem, f.plan));
  ASSERT_TRUE(d.contains("motion"));
  const nlohmann::json& m = d["motion"];
  const std::size_t n = motion.q.size();
  EXPECT_EQ(m["samples"].get<std::size_t>(), n);
  EXPECT_DOUBLE_EQ(m["dt"].get<double>(), motion.dt);
  EXPECT_DOUBLE_EQ(m["duration"].get<double>(), motion.duration());

  // Poses as the states': X_WG = X_WF * X_FG, 7 floats per geometry and sample.
  const auto& geoms = f.problem.robot->collision.geometries();
  const auto poses = decode<float>(m["poses"].get<std::string>());
  ASSERT_EQ(poses.size(), 7 * geoms.size() * n);
  const std::size_t k = n / 2, g = geoms.size() - 1;
  RobotData data(f.problem.robot->model);
  forwardKinematics(f.problem.robot->model, data, motion.q[k]);
  const Iso3 X_WG = data.X_WF[geoms[g].frame] * geoms[g].X_FG;
  const float* p = &poses[7 * (k * geoms.size() + g)];
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(p[c], X_WG.translation()[c], 1e-6);

  // Each sample's phase: its transition and its held contacts, patches from `contactsOf`.
  std::size_t nphases = 0;
  for (const TransitionMotion& t : motion.transitions) nphases += t.phases.size();
  ASSERT_EQ(m["phases"].size(), nphases);
  ASSERT_EQ(m["samplePhase"].size(), n);
  const MotionPhase& last = motion.transitions.back().phases.back();
  EXPECT_EQ(m["samplePhase"][n - 1].get<int>(), static_cast<int>(nphases) - 1);
  EXPECT_EQ(m["samplePhase"][0].get<int>(), 0);
  const nlohmann::json& ph = m["phases"][nphases - 1];
  EXPECT_EQ(ph["from"].get<int>(), motion.transitions.back().from);
  EXPECT_EQ(ph["kind"].get<std::string>(), toString(last.kind));
  ASSERT_EQ(ph["contacts"].size(), last.held.size());
  const PlanState& s = f.plan.states[static_cast<std::size_t>(last.contactsOf)];
  for (const PlanContact& c : s.contacts) {
    if (c.limb == ph["contacts"][0]["limb"].get<std::string>()) {
      EXPECT_NEAR(ph["contacts"][0]["p"][0].get<double>(), c.placement.translation().x(), 1e-12);
    }
  }

  // A plan without motion embeds none.
  EXPECT_FALSE(pageData(planToHtml(f.base.problem, f.base.plan)).contains("motion"));
}
