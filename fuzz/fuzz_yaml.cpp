// libFuzzer target: the YAML reader alone (core/yaml_reader: the streaming pre-pass with its
// node budget, duplicate-key and second-document checks, then yaml-cpp's tree) and a walk over
// every node with the typed accessors. Fast (no robot is loaded), so it reaches deep into the
// YAML syntax: nesting depth, anchors and aliases, keys, sizes.
#include <vector>

#include "core/yaml_reader.hpp"
#include "fuzz_common.hpp"

namespace {
void walk(const acyclic::YamlReader& r, int depth) {
  if (depth > 64) return;  // yaml-cpp itself refuses deeper nesting at parse time
  if (r.isMap()) {
    for (const std::string& k : r.keys()) walk(r[k], depth + 1);
  } else if (r.isSequence()) {
    for (const acyclic::YamlReader& e : r.sequence()) walk(e, depth + 1);
  } else if (r.isScalar()) {
    // Each accessor either converts or throws InputError.
    for (int kind = 0; kind < 4; ++kind) {
      try {
        if (kind == 0) r.asDouble();
        if (kind == 1) r.asInt64();
        if (kind == 2) r.asInt();
        if (kind == 3) r.asBool();
      } catch (const acyclic::InputError&) {
      }
    }
  }
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  acyclic::fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acyclic::fuzz::text(data, size);
  acyclic::fuzz::expectOnlyInputErrors([&]() {
    const acyclic::YamlReader r = acyclic::YamlReader::fromString(text, "fuzz_input.yaml");
    walk(r, 0);
    if (r.isMap() && r.has("pose")) r["pose"].asPose();
  });
  return 0;
}
