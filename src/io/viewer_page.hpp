#pragma once
// Private: the HTML/JS page of the plan viewer (io/html_viewer.hpp) and its encoding helpers.
#include <cstdint>
#include <string>
#include <vector>

namespace acyclic::viewer {

/// The page, split at its three insertion points: parts[0] TITLE parts[1] SCRIPTS parts[2]
/// DATA parts[3]. SCRIPTS is the inlined three.js (+ OrbitControls), DATA a JSON object.
struct PageTemplate {
  const char* parts[4];
};
const PageTemplate& pageTemplate();

/// Standard base64 (RFC 4648, with '=' padding) of raw bytes.
std::string base64(const void* data, std::size_t size);
inline std::string base64(const std::vector<float>& v) { return base64(v.data(), v.size() * sizeof(float)); }
inline std::string base64(const std::vector<std::uint32_t>& v) {
  return base64(v.data(), v.size() * sizeof(std::uint32_t));
}

}  // namespace acyclic::viewer
