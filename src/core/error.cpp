#include "acyclic/core/error.hpp"

namespace acyclic {
namespace {
std::string compose(const std::string& file, const std::string& field, const std::string& msg) {
  std::string out;
  if (!file.empty()) out += file + ": ";
  if (!field.empty()) out += field + ": ";
  out += msg;
  // One line always: the CLI prints what() as a single line on stderr.
  for (char& c : out)
    if (c == '\n' || c == '\r') c = ' ';
  return out;
}
}  // namespace

InputError::InputError(std::string file, std::string field, std::string message)
    : Error(compose(file, field, message)),
      file_(std::move(file)),
      field_(std::move(field)),
      message_(std::move(message)) {}

InputError InputError::withFile(const std::string& file) const {
  return file_.empty() ? InputError(file, field_, message_) : *this;
}

}  // namespace acyclic
