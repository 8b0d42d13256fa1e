#pragma once
// Private helper (not installed): reads YAML nodes with errors that name the file, the
// dotted field path and what was expected, rejects unknown keys (typos) and non-finite
// numbers. Every YAML format of acyclic (robot description, scene, problem) goes through it.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/types.hpp"

namespace acyclic {

class YamlReader {
 public:
  /// Parses a file. @throws InputError on a missing file or a YAML syntax error (with line).
  static YamlReader fromFile(const std::string& path);
  /// Parses a string; `name` stands for the file in messages.
  static YamlReader fromString(const std::string& text, const std::string& name);

  YamlReader(YAML::Node node, std::string file, std::string path)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  bool isMap() const { return node_.IsMap(); }
  bool isSequence() const { return node_.IsSequence(); }
  bool isScalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const;
  std::size_t size() const { return node_.size(); }

  /// Fails unless this node is a map; fails on any key outside `allowed`.
  void expectMap() const;
  void checkKeys(std::initializer_list<const char*> allowed) const;
  void checkKeys(const std::vector<std::string>& allowed) const;
  /// Keys of a map in file order.
  std::vector<std::string> keys() const;

  /// Child by key (must exist) / by index of a sequence.
  YamlReader operator[](const std::string& key) const;
  YamlReader at(std::size_t i) const;
  /// Child by key if present.
  std::optional<YamlReader> child(const std::string& key) const;
  /// Elements of a sequence (fails unless it is one).
  std::vector<YamlReader> sequence() const;

  // Scalars of this node.
  double asDouble() const;  ///< finite number
  int asInt() const;
  long long asInt64() const;
  bool asBool() const;
  std::string asString() const;
  /// A sequence of exactly n finite numbers (n < 0: any length).
  std::vector<double> asDoubles(int n = -1) const;
  Vec3 asVec3() const;
  /// A placement: map with `xyz` (default 0) and either `rpy` or `quaternion` [x, y, z, w]
  /// (unit within 1e-3, then normalised; default identity).
  Iso3 asPose() const;

  // Shorthands for map fields.
  double getDouble(const std::string& key) const { return (*this)[key].asDouble(); }
  double getDouble(const std::string& key, double def) const { return has(key) ? getDouble(key) : def; }
  int getInt(const std::string& key) const { return (*this)[key].asInt(); }
  int getInt(const std::string& key, int def) const { return has(key) ? getInt(key) : def; }
  bool getBool(const std::string& key, bool def) const { return has(key) ? (*this)[key].asBool() : def; }
  std::string getString(const std::string& key) const { return (*this)[key].asString(); }
  std::string getString(const std::string& key, const std::string& def) const {
    return has(key) ? getString(key) : def;
  }
  Vec3 getVec3(const std::string& key) const { return (*this)[key].asVec3(); }
  Vec3 getVec3(const std::string& key, const Vec3& def) const { return has(key) ? getVec3(key) : def; }

  /// Throws InputError at this node: "FILE: PATH: message".
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string describe() const;  // short rendering of the node for messages
  YAML::Node node_;
  std::string file_, path_;
};

}  // namespace acyclic
