#pragma once
// Private helper (not installed): a small, non-recursive scanner of XML elements with a
// well-formedness check (tags nested and closed, attributes quoted and unique, one root
// element, comments terminated). For the SRDF, where only a few elements are read and a
// malformed file must be refused rather than half-read. No DTDs, no namespaces, no entities
// beyond the five predefined ones.
#include <string>
#include <utility>
#include <vector>

namespace acyclic {

struct XmlElement {
  std::string name;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< in file order, values decoded
  int line = 0;                                                 ///< 1-based line of the start tag
  int parent = -1;                                              ///< index of the enclosing element, -1 for the root

  /// The value of attribute `key`, or nullptr.
  const std::string* attribute(const std::string& key) const {
    for (const auto& [k, v] : attributes)
      if (k == key) return &v;
    return nullptr;
  }
};

/// Every element of `text` in document order.
/// @throws InputError(file, "line N", "malformed XML: ...") on the first well-formedness error.
std::vector<XmlElement> scanXml(const std::string& text, const std::string& file);

}  // namespace acyclic
