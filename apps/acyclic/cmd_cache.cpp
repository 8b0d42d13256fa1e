// `acyclic cache list|clear`: what the ROM and sample-database caches hold (content-keyed files,
// reachability/rom_builder.hpp and contact/limb_sample_database.hpp) and their size; clear
// removes them.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <tuple>
#include <vector>

#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "commands.hpp"

namespace acyclic::cli {

namespace {
namespace fs = std::filesystem;

struct Entry {
  std::string dir, file, kind, robot, limb, detail;
  std::uintmax_t bytes = 0;
};

std::map<std::string, std::string> readMeta(const fs::path& p) {
  std::map<std::string, std::string> m;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    const auto sp = line.find(' ');
    if (sp != std::string::npos) m[line.substr(0, sp)] = line.substr(sp + 1);
  }
  return m;
}

// Cache files of one folder: data files (ext) with their .meta; leftovers of interrupted
// writes (.tmp.*) and files of the name-keyed layout of earlier versions are listed as such.
void scan(const std::string& dir, const std::string& ext, std::vector<Entry>& out) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    if (!e.is_regular_file(ec)) continue;
    const fs::path p = e.path();
    const std::string name = p.filename().string();
    if (p.extension() == ".meta") continue;
    Entry x;
    x.dir = dir;
    x.file = name;
    x.bytes = e.file_size(ec);
    const fs::path meta = fs::path(p).replace_extension(".meta");
    if (p.extension() == ext && fs::exists(meta, ec)) {
      const auto m = readMeta(meta);
      x.bytes += fs::file_size(meta, ec);
      x.kind = m.count("kind") ? m.at("kind") : "?";
      x.robot = m.count("robot") ? m.at("robot") : "?";
      x.limb = m.count("limb") ? m.at("limb") : "?";
      x.detail = m.count("samples") ? m.at("samples") + " samples" : "";
    } else if (name.find(".tmp") != std::string::npos) {
      x.kind = "partial";
    } else {
      x.kind = p.extension() == ext ? "old layout" : "other";
    }
    out.push_back(x);
  }
}
}  // namespace

void registerCache(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand(
      "cache", "Show or clear the caches of built reachable volumes (ROMs) and limb sample databases");
  sub->footer(
      "Folders: $ACYCLIC_CACHE_DIR (roms) and $ACYCLIC_CACHE_DIR/samples, else $XDG_CACHE_HOME/acyclic/{roms,samples}, "
      "else ~/.cache/acyclic/{roms,samples}. Files are named by a hash of their content inputs (URDF, SRDF, collision "
      "meshes, limb definition, parameters), not by robot names.");
  sub->require_subcommand(1);
  auto* list = sub->add_subcommand("list", "List the cached files: kind, robot, limb, samples, size, file");
  auto* clear = sub->add_subcommand("clear", "Remove every cached ROM and sample database (and leftovers)");
  auto entries = []() {
    std::vector<Entry> all;
    scan(defaultRomCacheDir(), ".obj", all);
    scan(defaultSampleCacheDir(), ".samples", all);
    std::sort(all.begin(), all.end(), [](const Entry& a, const Entry& b) {
      return std::tie(a.robot, a.limb, a.kind, a.file) < std::tie(b.robot, b.limb, b.kind, b.file);
    });
    return all;
  };
  list->callback([&run, entries]() {
    run = [entries]() {
      const std::vector<Entry> all = entries();
      std::printf("roms:    %s\nsamples: %s\n", defaultRomCacheDir().c_str(), defaultSampleCacheDir().c_str());
      std::uintmax_t total = 0;
      for (const Entry& e : all) {
        std::printf("  %-10s %-12s %-8s %-16s %9.1f kB  %s\n", e.kind.c_str(), e.robot.c_str(), e.limb.c_str(),
                    e.detail.c_str(), static_cast<double>(e.bytes) / 1024.0, e.file.c_str());
        total += e.bytes;
      }
      std::printf("%zu entries, %.1f MB\n", all.size(), static_cast<double>(total) / (1024.0 * 1024.0));
      return 0;
    };
  });
  clear->callback([&run, entries]() {
    run = [entries]() {
      std::size_t n = 0;
      std::uintmax_t bytes = 0;
      for (const Entry& e : entries()) {
        std::error_code ec;
        const fs::path p = fs::path(e.dir) / e.file;
        if (e.kind == "other") continue;  // not ours
        bytes += e.bytes;
        fs::remove(p, ec);
        fs::remove(fs::path(p).replace_extension(".meta"), ec);
        n += !ec;
      }
      std::printf("removed %zu cached files (%.1f MB)\n", n, static_cast<double>(bytes) / (1024.0 * 1024.0));
      return 0;
    };
  });
}

}  // namespace acyclic::cli
