#pragma once
/// @file
/// Error types. Bad input (a file, a field, a value the user gave) throws InputError,
/// which the CLI prints as one line and turns into exit code 2. Planning failures are
/// not exceptions: they are statuses in result structs.
#include <stdexcept>
#include <string>

namespace acyclic {

/// Base of every exception acyclic throws on purpose.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// Bad user input: names the file (may be empty for in-memory input), the field (a
/// dotted path such as `limbs[2].root_joint`, may be empty) and what was expected.
/// what() is "FILE: FIELD: MESSAGE" with empty parts left out.
class InputError : public Error {
 public:
  InputError(std::string file, std::string field, std::string message);
  explicit InputError(std::string message) : InputError({}, {}, std::move(message)) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& message() const { return message_; }

  /// A copy with the file set when it was not known where the error was raised.
  InputError withFile(const std::string& file) const;

 private:
  std::string file_, field_, message_;
};

/// The shortest text that reads back as the same double ("0.1", "1e+308", "nan"): numbers
/// in messages, never the 309 digits std::to_string gives for the largest double.
std::string formatNumber(double v);

/// `text` cut to at most `max` characters ("..." and the original length appended): for
/// quoting user-given values (names, paths) in messages.
std::string quoteCapped(const std::string& text, std::size_t max = 200);

}  // namespace acyclic
