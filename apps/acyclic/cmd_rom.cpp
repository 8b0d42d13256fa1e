// acyclic rom: builds the limb reachable volumes W^k of a robot from its URDF (paper
// Appendix A) and writes one mesh per limb.
#include <cstdio>
#include <filesystem>

#include "acyclic/core/error.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/mesh.hpp"
#include "acyclic/core/stopwatch.hpp"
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
  static double convergence = RomParameters().convergence;
  static int supportDirections = RomParameters().supportDirections;
  static std::string meshTest = "exact";
  static bool coverage = false;
  static long referenceSamples = 1000000;
  sub->add_option("ROBOT", file, "robot description (ROBOT.yaml)")->required();
  sub->add_option("--limb", limbs, "limb to build (repeatable; default: every limb)");
  sub->add_option("--samples", samples, "most collision-free configurations sampled per limb")->capture_default_str();
  sub->add_option("--convergence", convergence,
                  "refine from 4096 uniform samples (draws around the hull's vertices) until a round grows the "
                  "hull volume by less than this share; 0: exactly --samples uniform samples")
      ->capture_default_str();
  sub->add_option("--support-directions", supportDirections,
                  "after the refinement, push the hull outwards along this many directions (steepest ascent in "
                  "joint space); 0: no push")
      ->check(CLI::Range(0, 100000))
      ->capture_default_str();
  sub->add_option("--mesh-test", meshTest,
                  "mesh geometries: hulls first then meshes when the hulls touch (exact), or hulls only (hull, "
                  "conservative)")
      ->check(CLI::IsMember({"exact", "hull"}))
      ->capture_default_str();
  sub->add_flag("--coverage", coverage,
                "also report the share of a reference hull's volume (--reference-samples samples, exact tests, no "
                "early stop) that each limb's hull covers");
  sub->add_option("--reference-samples", referenceSamples, "samples of the --coverage reference")
      ->capture_default_str();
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
      p.convergence = convergence;
      p.supportDirections = supportDirections;
      p.meshTest = meshTest == "hull" ? MeshTest::Hull : MeshTest::Exact;
      p.progress = true;
      if (!(convergence >= 0)) throw InputError("", "--convergence", "expected a share >= 0");
      if (coverage && referenceSamples < 4) throw InputError("", "--reference-samples", "expected at least 4 samples");
      for (int k : which) {
        const RomBuildResult r = buildRom(d, k, p);
        const std::string out = (std::filesystem::path(outDir) / (r.limb + "." + format)).string();
        saveMesh(r.rom.mesh, out);
        std::printf(
            "%s: %ld samples%s (%ld of %ld draws rejected for self-collision, %d pairs), hull %d faces %.4f m^3, rom "
            "%d faces %.4f m^3 (%.0f%%), %.2f s -> %s\n",
            r.limb.c_str(), static_cast<long>(r.points.size()), r.converged ? " (converged)" : "", r.rejected,
            r.attempts, r.pairs, r.hull.faceCount(), r.hull.volume(), r.rom.faceCount(), r.rom.volume(),
            100.0 * r.rom.volume() / r.hull.volume(), r.seconds, out.c_str());
        if (logEnabled(LogLevel::Info)) {
          std::string cps;
          for (const auto& [n, v] : r.checkpoints) cps += " " + std::to_string(n) + ":" + std::to_string(v);
          ACYCLIC_INFO(r.limb << ": hull volume at the checkpoints (samples:m^3):" << cps << "; " << r.gjkTests
                              << " GJK tests, " << r.hullTests << " hull tests, " << r.meshTests << " mesh tests");
        }
        if (coverage) {
          Stopwatch sw;
          ConvexPolytope reference;
          const double c = romCoverage(d, k, p, r, referenceSamples, &reference);
          std::printf("%s: coverage %.2f %% of the %ld-sample reference hull (%.4f m^3), rom %.2f %% (%.1f s)\n",
                      r.limb.c_str(), 100.0 * c, referenceSamples, reference.volume(),
                      100.0 * hullCoverage(r.rom, reference), sw.seconds());
        }
      }
      return 0;
    };
  });
}

}  // namespace acyclic::cli
