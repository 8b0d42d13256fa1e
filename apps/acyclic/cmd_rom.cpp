// acyclic rom: builds the limb reachable volumes W^k of a robot from its URDF (paper
// Appendix A) and writes one mesh per limb.
#include <cstdio>
#include <filesystem>

#include "acyclic/core/error.hpp"
#include "acyclic/core/mesh.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "commands.hpp"

namespace acyclic::cli {

void registerRom(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand(
      "rom",
      "Build the limbs' reachable volumes W^k from the URDF (paper Appendix A): sample collision-free limb "
      "configurations, convex hull of the effector points in the limb-root frame, conservative simplification; "
      "writes DIR/<limb>.obj (or .stl)");
  static std::string file, outDir = ".", format = "obj";
  static std::vector<std::string> limbs;
  static long samples = 100000;
  static int faces = 38;
  static std::uint64_t seed = 0;
  sub->add_option("ROBOT", file, "robot description (ROBOT.yaml)")->required();
  sub->add_option("--limb", limbs, "limb to build (repeatable; default: every limb)");
  sub->add_option("--samples", samples, "collision-free configurations sampled per limb")->capture_default_str();
  sub->add_option("--faces", faces, "most faces of each simplified volume (>= 4)")->capture_default_str();
  sub->add_option("--seed", seed, "seed of the sampling")->capture_default_str()->check(SeedValidator());
  sub->add_option("-o,--output", outDir, "output folder (created if needed)")->capture_default_str();
  sub->add_option("--format", format, "mesh format")->check(CLI::IsMember({"obj", "stl"}))->capture_default_str();
  sub->callback([&run]() {
    run = []() {
      if (samples <= 0)
        throw InputError("", "--samples", "expected a number of samples > 0, got " + std::to_string(samples));
      if (faces < 4) throw InputError("", "--faces", "expected at least 4 faces, got " + std::to_string(faces));
      if (samples > 10000000L)
        throw InputError("", "--samples", "expected at most 10000000 samples, got " + std::to_string(samples));
      if (faces > 100000)
        throw InputError("", "--faces", "expected at most 100000 faces, got " + std::to_string(faces));
      const RobotDescription d = loadRobotDescription(file);
      std::vector<int> which;
      for (const auto& name : limbs) {
        try {
          which.push_back(d.limbIndex(name));
        } catch (const InputError& e) {
          throw InputError(file, "--limb", e.message());
        }
        if (which.back() < 0) throw InputError(file, "--limb", "unknown limb '" + name + "'");
      }
      if (which.empty()) {
        for (int k = 0; k < static_cast<int>(d.limbs.size()); ++k) which.push_back(k);
      }
      if (which.empty()) throw InputError(file, "limbs", "the robot description has no limb");
      std::error_code ec;
      std::filesystem::create_directories(outDir, ec);
      RomParameters p;
      p.samples = samples;
      p.faces = faces;
      p.seed = seed;
      p.progress = true;
      for (int k : which) {
        const RomBuildResult r = buildRom(d, k, p);
        const std::string out = (std::filesystem::path(outDir) / (r.limb + "." + format)).string();
        saveMesh(r.rom.mesh, out);
        std::printf(
            "%s: %ld samples (%ld rejected for self-collision), hull %d faces %.4f m^3, rom %d faces %.4f m^3 "
            "(%.0f%%), %.2f s -> %s\n",
            r.limb.c_str(), static_cast<long>(r.points.size()), r.rejected, r.hull.faceCount(), r.hull.volume(),
            r.rom.faceCount(), r.rom.volume(), 100.0 * r.rom.volume() / r.hull.volume(), r.seconds, out.c_str());
      }
      return 0;
    };
  });
}

}  // namespace acyclic::cli
