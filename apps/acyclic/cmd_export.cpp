// `acyclic export PLAN.json --csv motion.csv`: a plan's motion as CSV, one row per time step
// (time, root pose, joints by name; docs/plan-format.md, "Motion"). Exit 0 on success, 2 on
// bad input (not a plan, a plan without motion, an output that cannot be written).
#include <cstdio>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/io/plan_io.hpp"
#include "commands.hpp"

namespace acyclic::cli {

void registerExport(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("export", "Write a plan's motion as a table (CSV: time, root pose, joints by name)");
  static std::string planFile, csv;
  static bool force = false, quiet = false;
  sub->add_option("PLAN", planFile, "plan file (JSON) written by 'acyclic plan --motion'")->required();
  sub->add_option("--csv", csv, "CSV file to write: a header line, then one line per sample")->required();
  sub->add_flag("--force", force, "overwrite the CSV file when it exists");
  sub->add_flag("-q,--quiet", quiet, "Print nothing");
  sub->callback([&run]() {
    run = []() {
      if (fileExists(csv) && !force) throw InputError(csv, "--csv", "exists; pass --force to overwrite it");
      checkWritable(csv, "--csv");
      const MotionTable table = readMotionTable(readFile(planFile), planFile);
      writeFileAtomic(csv, motionTableCsv(table));
      if (!quiet)
        std::printf("wrote %s: %zu samples every %.3f s, %zu columns (time, then the configuration)\n", csv.c_str(),
                    table.rows.size(), table.dt, table.columns.size());
      return 0;
    };
  });
}

}  // namespace acyclic::cli
