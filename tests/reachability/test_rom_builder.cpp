#include <gtest/gtest.h>

#include <filesystem>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "acyclic/robot/kinematics.hpp"

using namespace acyclic;

namespace {
const RobotDescription& hyq() {
  static const RobotDescription d = loadRobotDescription(ACYCLIC_DATA_DIR "/robots/hyq/hyq.yaml");
  return d;
}
const RobotDescription& hrp2() {
  static const RobotDescription d = loadRobotDescription(ACYCLIC_DATA_DIR "/robots/hrp2/hrp2.yaml");
  return d;
}
std::string tempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("acyclic_test_rom_" + name + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p.string();
}
}  // namespace

TEST(RomBuilder, EverySampleInsideHullAndRomInsideHull) {
  RomParameters p;
  p.samples = 5000;
  p.seed = 3;
  for (const RobotDescription* d : {&hyq(), &hrp2()}) {
    for (int k = 0; k < static_cast<int>(d->limbs.size()); ++k) {
      SCOPED_TRACE(d->name + " " + d->limbs[static_cast<std::size_t>(k)].name);
      const RomBuildResult r = buildRom(*d, k, p);
      ASSERT_EQ(static_cast<long>(r.points.size()), p.samples);
      EXPECT_GE(r.attempts, p.samples);
      EXPECT_EQ(r.attempts - r.rejected, p.samples);
      for (const auto& x : r.points) ASSERT_TRUE(r.hull.contains(x, 1e-9));
      EXPECT_LE(r.rom.faceCount(), 38);
      for (const auto& v : r.rom.mesh.vertices) EXPECT_TRUE(r.hull.contains(v, 1e-9));
      EXPECT_LE(r.rom.volume(), r.hull.volume() + 1e-12);
      EXPECT_GT(r.rom.volume(), 0.3 * r.hull.volume());
      std::printf("%s %s: attempts %ld rejected %ld hull %d faces vol %.4f rom %d faces vol %.4f  %.2f s\n",
                  d->name.c_str(), r.limb.c_str(), r.attempts, r.rejected, r.hull.faceCount(), r.hull.volume(),
                  r.rom.faceCount(), r.rom.volume(), r.seconds);
    }
  }
}
