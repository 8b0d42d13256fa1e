#include "acyclic/core/error.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "acyclic/core/limits.hpp"

namespace acyclic {
namespace {
std::string compose(const std::string& file, const std::string& field, const std::string& msg) {
  // Each part capped: a 50 MB name or path quoted in a message must not make a 50 MB line.
  std::string out;
  if (!file.empty()) out += quoteCapped(file, 300) + ": ";
  if (!field.empty()) out += quoteCapped(field, 300) + ": ";
  out += quoteCapped(msg, limits::kMaxMessageLength);
  // One line always: the CLI prints what() as a single line on stderr.
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}
}  // namespace

std::string formatNumber(double v) {
  char buf[40];
  if (std::abs(v) < 1e15 && v == static_cast<double>(static_cast<long long>(v))) {
    std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));  // 10000, not 1e+04
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

std::string quoteCapped(const std::string& text, std::size_t max) {
  if (text.size() <= max) return text;
  return text.substr(0, max) + "... (" + std::to_string(text.size()) + " characters)";
}

InputError::InputError(std::string file, std::string field, std::string message)
    : Error(compose(file, field, message)),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(std::move(message)) {}

InputError InputError::withFile(const std::string& file) const {
  return file_.empty() ? InputError(file, field_, message_) : *this;
}

}  // namespace acyclic
