// The HTML viewer in a real browser: `acyclic plan` then `acyclic view` on the default
// problem, the page loaded by headless Chromium kept off the network, which dumps the DOM and
// takes a screenshot. The page's self-check (docs/viewer.md) must report no JavaScript error,
// every robot mesh created, the robot covering pixels at the first and the last state and a
// non-uniform picture; the PNG must be a non-blank 1024x768 picture. A second test plans HyQ on
// flat ground with motion (`acyclic plan --html`) and opens the page in motion mode mid-way.
// Skipped (not failed) when /usr/bin/chromium is not installed.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <regex>

#include "acyclic/io/plan_io.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"

#include "app/cli_runner.hpp"

using namespace acyclic;
namespace fs = std::filesystem;

namespace {
using acyclic::test::ShellRun;
ShellRun shell(const std::string& cmd) { return acyclic::test::runShell(cmd); }
const char* kChromium = "/usr/bin/chromium";

std::string attribute(const std::string& dom, const std::string& name) {
  std::smatch m;
  if (std::regex_search(dom, m, std::regex(name + "=\"([^\"]*)\""))) return m[1];
  return "<missing " + name + ">";
}
double number(const std::string& dom, const std::string& name) {
  try {
    return std::stod(attribute(dom, name));
  } catch (const std::exception&) {
    ADD_FAILURE() << name << " is not a number: " << attribute(dom, name);
    return 0;
  }
}
std::uint32_t bigEndian(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(s[at + k]);
  return v;
}
// Headless Chromium kept off the network on `url`, a 1024x768 screenshot into `png`: the DOM.
ShellRun chromium(const fs::path& dir, const std::string& url, const std::string& png) {
  const std::string cmd = "timeout 90 " + std::string(kChromium) +
                          " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic"
                          " --no-first-run --disable-background-networking --disable-component-update"
                          " --disable-sync --disable-extensions --no-proxy-server --user-data-dir=" +
                          (dir / "profile").string() + " --window-size=1024,768 --virtual-time-budget=3000" +
                          " --screenshot=" + png + " --dump-dom '" + url + "' 2>/dev/null";
  ShellRun r = shell(cmd);
  EXPECT_EQ(r.code, 0) << cmd;
  return r;
}
std::string readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace

TEST(ViewerBrowser, DefaultPlanRendersInHeadlessChromium) {
  if (!fs::exists(kChromium))
    GTEST_SKIP() << kChromium << " not installed: the browser test of the HTML viewer is skipped "
                 << "(install with ACYCLIC_WITH_BROWSER=1 scripts/install-deps.sh)";
  const fs::path dir = fs::temp_directory_path() / "acyclic_test_viewer_browser";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string cli = ACYCLIC_CLI_PATH;
  const std::string problem = std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_stairs.yaml";
  const std::string plan = (dir / "plan.json").string(), html = (dir / "plan.html").string();
  ShellRun r = shell(cli + " plan " + problem + " -o " + plan + " --force 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  r = shell(cli + " view " + problem + " " + plan + " -o " + html + " 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote " + html), std::string::npos) << r.out;
  EXPECT_LT(fs::file_size(html), 5'000'000u) << "the page should stay a few MB";

  const std::string png = (dir / "shot.png").string();
  r = chromium(dir, "file://" + html, png);
  ASSERT_EQ(r.code, 0);
  const std::string& dom = r.out;
  EXPECT_EQ(attribute(dom, "data-viewer-status"), "ok") << dom.substr(dom.find("<body"), 2000);
  EXPECT_EQ(attribute(dom, "data-viewer-errors"), "0");
  const Problem p = loadProblem(problem);
  EXPECT_EQ(number(dom, "data-robot-meshes"), p.robot->collision.ngeometries());
  EXPECT_EQ(number(dom, "data-scene-meshes"), static_cast<double>(p.scene->size()));
  // The robot alone (scene hidden, black background) covers pixels at both ends of the plan:
  // about 6000 and 8000 of 1024x768 for HRP-2 on the stairs; 500 means it is in view.
  EXPECT_GT(number(dom, "data-robot-pixels-first"), 500);
  EXPECT_GT(number(dom, "data-robot-pixels-last"), 500);
  // Luminance variance of the full picture (about 2800; a uniform canvas gives 0).
  EXPECT_GT(number(dom, "data-pixel-variance"), 100);
  // A plan without motion: no motion, the key states shown.
  EXPECT_EQ(attribute(dom, "data-motion-samples"), "0");
  EXPECT_EQ(attribute(dom, "data-mode"), "states");

  // The screenshot: a 1024x768 PNG, not blank. A uniform 1024x768 picture compresses to a few
  // kB; the rendered scene is about 37 kB.
  std::ifstream in(png, std::ios::binary);
  ASSERT_TRUE(in) << "no screenshot " << png;
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  EXPECT_EQ(bigEndian(bytes, 16), 1024u);
  EXPECT_EQ(bigEndian(bytes, 20), 768u);
  EXPECT_GT(bytes.size(), 15'000u);
  // ACYCLIC_VIEWER_PNG=PATH keeps the screenshot (docs/viewer_hrp2_stairs.png is made so).
  if (const char* keep = std::getenv("ACYCLIC_VIEWER_PNG"); keep && *keep)
    fs::copy_file(png, keep, fs::copy_options::overwrite_existing);
  fs::remove_all(dir);
}

TEST(ViewerBrowser, MotionPlanPlaysInHeadlessChromium) {
  if (!fs::exists(kChromium))
    GTEST_SKIP() << kChromium << " not installed: the browser test of the HTML viewer is skipped "
                 << "(install with ACYCLIC_WITH_BROWSER=1 scripts/install-deps.sh)";
  const fs::path dir = fs::temp_directory_path() / "acyclic_test_viewer_browser_motion";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string problem = (dir / "hyq_flat_motion.yaml").string();
  {
    std::ofstream out(problem);
    out << "name: hyq_flat_motion\n"
        << "robot: " << ACYCLIC_DATA_DIR << "/robots/hyq/hyq.yaml\n"
        << "obstacles:\n"
        << "  - {name: floor, box: {size: [6, 4, 0.1]}, pose: {xyz: [0, 0, -0.05]}}\n"
        << "start: {root: {xyz: [0, 0, 0.59257]}}\n"
        << "goal: {root: {xyz: [0.45, 0, 0.59257]}}\n"
        << "bounds:\n"
        << "  position: {min: [-0.5, -0.5, 0.45], max: [0.95, 0.5, 0.7]}\n"
        << "  rpy: {min: [-0.1, -0.1, -0.2], max: [0.1, 0.1, 0.2]}\n"
        << "parameters: {scale: 1.0, step: 0.15, samples: 3000, motion: true}\n";
  }
  const std::string plan = (dir / "plan.json").string(), html = (dir / "plan.html").string();
  ShellRun r = shell(std::string(ACYCLIC_CLI_PATH) + " plan " + problem + " -o " + plan + " --html " + html + " 2>&1");
  ASSERT_EQ(r.code, 0) << r.out;
  const Problem p = loadProblem(problem);
  const Plan motionPlan = readPlan(plan, p);
  ASSERT_GT(motionPlan.motion.q.size(), 10u) << "the plan has no motion";
  const std::size_t n = motionPlan.motion.q.size(), mid = n / 2;

  // Opened as usual: the key states, the motion's sample count reported.
  r = chromium(dir, "file://" + html, (dir / "states.png").string());
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(attribute(r.out, "data-viewer-status"), "ok") << r.out.substr(r.out.find("<body"), 2000);
  EXPECT_EQ(attribute(r.out, "data-viewer-errors"), "0");
  EXPECT_EQ(number(r.out, "data-motion-samples"), static_cast<double>(n));
  EXPECT_EQ(attribute(r.out, "data-mode"), "states");

  // #t=T: motion mode at the sample of time T, the robot moved from where it starts.
  char t[32];
  std::snprintf(t, sizeof t, "%.2f", static_cast<double>(mid) * motionPlan.motion.dt);
  const std::string png = (dir / "motion.png").string();
  r = chromium(dir, "file://" + html + "#t=" + t, png);
  ASSERT_EQ(r.code, 0);
  const std::string& dom = r.out;
  EXPECT_EQ(attribute(dom, "data-viewer-status"), "ok") << dom.substr(dom.find("<body"), 2000);
  EXPECT_EQ(attribute(dom, "data-viewer-errors"), "0");
  EXPECT_EQ(attribute(dom, "data-mode"), "motion");
  EXPECT_NEAR(number(dom, "data-motion-sample"), static_cast<double>(mid), 1.0);
  // Pixels covered by the robot at sample 0 or at the middle sample, not both: HyQ walks
  // 0.45 m, so its silhouette moves by far more than 500 pixels.
  EXPECT_GT(number(dom, "data-motion-pixels-moved"), 500);
  // Top left: the time and the phase ("transition 0 -&gt; 1, shift" in the DOM's text).
  std::smatch info;
  ASSERT_TRUE(std::regex_search(dom, info, std::regex("<div id=\"info\">([^<]*)</div>"))) << "no info";
  const std::string text = info[1];
  EXPECT_NE(text.find("t = " + std::string(t) + " s / "), std::string::npos) << text;
  EXPECT_TRUE(std::regex_search(text, std::regex("transition \\d+ -&gt; \\d+, (shift|lift|swing|land)"))) << text;
  const std::string bytes = readBytes(png);
  ASSERT_GT(bytes.size(), 24u) << "no screenshot " << png;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(bytes.size(), 15'000u);
  // ACYCLIC_VIEWER_MOTION_PNG=PATH keeps the screenshot (docs/viewer_motion.png is made so).
  if (const char* keep = std::getenv("ACYCLIC_VIEWER_MOTION_PNG"); keep && *keep)
    fs::copy_file(png, keep, fs::copy_options::overwrite_existing);
  fs::remove_all(dir);
}
