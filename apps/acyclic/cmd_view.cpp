// `acyclic view PROBLEM.yaml PLAN.json -o plan.html`: writes the self-contained HTML viewer
// of a plan (io/html_viewer.hpp; docs/viewer.md). Exit 0 on success, 2 on bad input, 1 when
// the page cannot be made (three.js missing, output not writable).
#include <cstdio>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/io/html_viewer.hpp"
#include "acyclic/io/plan_io.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "commands.hpp"

namespace acyclic::cli {

void registerView(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("view", "Write a self-contained HTML viewer of a plan (opens offline in a browser)");
  static std::string problemFile, planFile, output;
  static HtmlViewerOptions options;
  static bool noCones = false, noGuide = false, quiet = false, volumes = false;
  sub->add_option("PROBLEM", problemFile, "problem file (YAML) the plan was computed for")->required();
  sub->add_option("PLAN", planFile, "plan file (JSON) written by 'acyclic plan'")->required();
  sub->add_option("-o,--output", output, "HTML file to write")->required();
  sub->add_option("--three", options.threeJsPath,
                  "three.js to inline (default: $ACYCLIC_THREE_JS, then /usr/share/javascript/three/three.min.js)");
  sub->add_flag("--no-cones", noCones, "Hide the friction cones initially");
  sub->add_flag("--no-guide", noGuide, "Hide the guide path initially");
  sub->add_flag("--volumes", volumes,
                "Embed the reachable volumes (W0 scaled by the problem's s, every limb's W^k; ROMs from the cache as "
                "'acyclic plan' uses them, built when missing) and show them initially");
  sub->add_flag("-q,--quiet", quiet, "Print nothing");
  sub->callback([&run]() {
    run = []() {
      // Bad input, reported before any work: a named three.js that is not there, an output
      // that cannot be written.
      if (!options.threeJsPath.empty())
        if (const std::string why = whyNotReadable(options.threeJsPath); !why.empty())
          throw InputError(options.threeJsPath, "--three", "three.js " + why);
      checkWritable(output, "-o");
      const Problem problem = loadProblem(problemFile);
      const Plan plan = readPlan(planFile, problem);
      options.frictionCones = !noCones;
      options.guide = !noGuide;
      ReachabilityVolumes rv;
      if (volumes) {
        rv = loadOrBuildVolumes(*problem.robot, RomParameters{});
        options.volumes = &rv;
        options.showVolumes = true;
      }
      const std::string html = planToHtml(problem, plan, options);
      writeFileAtomic(output, html);
      if (!quiet)
        std::printf("wrote %s (%zu states, %.2f MB): open it in a browser\n", output.c_str(), plan.states.size(),
                    html.size() / 1e6);
      return 0;
    };
  });
}

}  // namespace acyclic::cli
