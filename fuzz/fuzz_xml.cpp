// libFuzzer target: the XML scanner of the SRDF reader (core/xml_scan), on arbitrary text:
// well-formedness checks without recursion, so any nesting depth is refused or scanned, never
// a stack overflow.
#include "core/xml_scan.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  acyclic::fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = acyclic::fuzz::text(data, size);
  acyclic::fuzz::expectOnlyInputErrors([&]() {
    const auto elements = acyclic::scanXml(text, "fuzz_input.srdf");
    for (const auto& e : elements)
      if (e.parent >= static_cast<int>(elements.size()) || e.name.empty()) std::abort();
  });
  return 0;
}
