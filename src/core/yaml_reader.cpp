#include "core/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/se3.hpp"

namespace acyclic {

namespace {

// Streaming pre-pass over the events of a YAML text, before yaml-cpp builds its tree: bounds
// the node count (the tree costs ~1 KB a node: the parser's memory budget), refuses duplicate
// keys (yaml-cpp keeps the first silently) and a second document (ignored by YAML::Load).
class PrePass : public YAML::EventHandler {
 public:
  explicit PrePass(const std::string& name) : name_(name) {}
  int documents = 0;

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents > 1)
      throw InputError(name_, "line " + std::to_string(mark.line + 1),
                       "a second YAML document ('---'): one document a file");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override {
    static const std::string null = "~";
    leaf(mark, &null);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    leaf(mark, static_cast<const std::string*>(nullptr));
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string& value) override {
    leaf(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, false);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(mark, true);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Frame {
    bool map = false, expectKey = true;
    std::vector<std::string> keys;  // sorted
  };
  void count(const YAML::Mark& mark) {
    if (++nodes_ > limits::kMaxYamlNodes)
      throw InputError(
          name_, "line " + std::to_string(mark.line + 1),
          "more than " + std::to_string(limits::kMaxYamlNodes) + " YAML nodes (resource policy, docs/reliability.md)");
  }
  void key(const YAML::Mark& mark, const std::string& k) {
    Frame& f = stack_.back();
    const auto it = std::lower_bound(f.keys.begin(), f.keys.end(), k);
    if (it != f.keys.end() && *it == k) {
      std::string shown = k.size() > 80 ? k.substr(0, 80) + "..." : k;
      throw InputError(name_, "line " + std::to_string(mark.line + 1),
                       "duplicate key '" + shown + "' (each key at most once in a map)");
    }
    f.keys.insert(it, k);
  }
  void leaf(const YAML::Mark& mark, const std::string* value) {
    count(mark);
    if (!stack_.empty() && stack_.back().map && stack_.back().expectKey && value) key(mark, *value);
    done();
  }
  void open(const YAML::Mark& mark, bool map) {
    count(mark);
    stack_.push_back(Frame{map, true, {}});
  }
  void close() {
    stack_.pop_back();
    done();
  }
  // A node is complete: in a map, keys and values alternate.
  void done() {
    if (!stack_.empty() && stack_.back().map) stack_.back().expectKey = !stack_.back().expectKey;
  }

  const std::string& name_;
  std::size_t nodes_ = 0;
  std::vector<Frame> stack_;
};

}  // namespace

YamlReader YamlReader::fromFile(const std::string& path) {
  const std::string text = readFile(path, limits::kMaxYamlFileBytes);
  return fromString(text, path);
}

YamlReader YamlReader::fromString(const std::string& text, const std::string& name) {
  try {
    {
      std::istringstream in(text);
      YAML::Parser parser(in);
      PrePass pass(name);
      while (parser.HandleNextDocument(pass)) {
      }
    }
    YAML::Node n = YAML::Load(text);
    return YamlReader(n, name, "");
  } catch (const YAML::Exception& e) {
    throw InputError(name, "",
                     "malformed YAML at line " + std::to_string(e.mark.line + 1) + ", column " +
                         std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

void YamlReader::fail(const std::string& message) const {
  std::string field = path_;
  if (node_.IsDefined() && node_.Mark().line >= 0) {
    const std::string line = std::to_string(node_.Mark().line + 1);
    field = field.empty() ? "line " + line : field + " (line " + line + ")";
  }
  throw InputError(file_, field, message);
}

std::string YamlReader::describe() const {
  if (!node_.IsDefined() || node_.IsNull()) return "nothing";
  if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
  if (node_.IsSequence()) return "a list";
  if (node_.IsMap()) return "a map";
  return "an unknown node";
}

bool YamlReader::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

void YamlReader::expectMap() const {
  if (!node_.IsMap()) fail("expected a map of fields, got " + describe());
}

void YamlReader::checkKeys(std::initializer_list<const char*> allowed) const {
  checkKeys(std::vector<std::string>(allowed.begin(), allowed.end()));
}

namespace {
// A map key as text; a list or map used as a key (`{[a, b]: 1}`) is bad input, not a crash.
std::string keyText(const YamlReader& map, const YAML::Node& key) {
  if (!key.IsScalar())
    map.fail(std::string("expected field names, got ") +
             (key.IsSequence() ? "a list"
              : key.IsMap()    ? "a map"
                               : "an empty key") +
             " as a key");
  return key.Scalar();
}
}  // namespace

void YamlReader::checkKeys(const std::vector<std::string>& allowed) const {
  expectMap();
  for (const auto& kv : node_) {
    const std::string key = keyText(*this, kv.first);
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      const std::string where = path_.empty() ? key : path_ + "." + key;
      throw InputError(file_, where, "unknown key (expected one of: " + list + ")");
    }
  }
}

std::vector<std::string> YamlReader::keys() const {
  expectMap();
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(keyText(*this, kv.first));
  return out;
}

YamlReader YamlReader::operator[](const std::string& key) const {
  expectMap();
  const std::string where = path_.empty() ? key : path_ + "." + key;
  YAML::Node c = node_[key];
  if (!c.IsDefined() || c.IsNull()) throw InputError(file_, where, "missing required field");
  return YamlReader(c, file_, where);
}

std::optional<YamlReader> YamlReader::child(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

YamlReader YamlReader::at(std::size_t i) const {
  return YamlReader(node_[i], file_, path_ + "[" + std::to_string(i) + "]");
}

std::vector<YamlReader> YamlReader::sequence() const {
  if (!node_.IsSequence()) fail("expected a list, got " + describe());
  std::vector<YamlReader> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i));
  return out;
}

double YamlReader::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end == s.c_str() || *end != '\0') {
    // YAML spellings of special values
    if (s == ".nan" || s == ".NaN" || s == ".inf" || s == "-.inf" || s == ".Inf" || s == "-.Inf")
      fail("expected a finite number, got '" + s + "'");
    fail("expected a number, got " + describe());
  }
  if (!std::isfinite(v)) fail("expected a finite number, got '" + s + "'");
  return v;
}

long long YamlReader::asInt64() const {
  if (!node_.IsScalar()) fail("expected an integer, got " + describe());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || *end != '\0' || errno == ERANGE) fail("expected an integer, got " + describe());
  return v;
}

int YamlReader::asInt() const {
  const long long v = asInt64();
  if (v < -2147483647LL || v > 2147483647LL) fail("integer out of range: " + std::to_string(v));
  return static_cast<int>(v);
}

bool YamlReader::asBool() const {
  if (!node_.IsScalar()) fail("expected true or false, got " + describe());
  const std::string& s = node_.Scalar();
  if (s == "true" || s == "True" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "False" || s == "no" || s == "off") return false;
  fail("expected true or false, got " + describe());
}

std::string YamlReader::asString() const {
  if (!node_.IsScalar()) fail("expected a string, got " + describe());
  return node_.Scalar();
}

std::vector<double> YamlReader::asDoubles(int n) const {
  if (!node_.IsSequence())
    fail("expected a list of " + (n >= 0 ? std::to_string(n) + " " : std::string()) + "numbers, got " + describe());
  if (n >= 0 && static_cast<int>(node_.size()) != n)
    fail("expected a list of " + std::to_string(n) + " numbers, got " + std::to_string(node_.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back(at(i).asDouble());
  return out;
}

Vec3 YamlReader::asVec3() const {
  const auto v = asDoubles(3);
  return Vec3(v[0], v[1], v[2]);
}

Iso3 YamlReader::asPose() const {
  checkKeys({"xyz", "rpy", "quaternion"});
  const Vec3 p = has("xyz") ? getVec3("xyz") : Vec3::Zero();
  if (p.cwiseAbs().maxCoeff() > limits::kMaxCoordinate)
    (*this)["xyz"].fail("expected coordinates within +-" + formatNumber(limits::kMaxCoordinate) +
                        " m (resource policy, docs/reliability.md)");
  if (has("rpy") && has("quaternion")) fail("give either rpy or quaternion, not both");
  Mat3 R = Mat3::Identity();
  if (has("rpy")) R = rotationFromRpy(getVec3("rpy"));
  if (has("quaternion")) {
    const YamlReader q = (*this)["quaternion"];
    const auto v = q.asDoubles(4);
    const Vec4 c(v[0], v[1], v[2], v[3]);
    const double n = c.norm();
    if (n < 1e-12) q.fail("zero quaternion, expected a unit quaternion [x, y, z, w]");
    if (std::abs(n - 1.0) > 1e-3)
      q.fail("quaternion norm is " + std::to_string(n) + ", expected a unit quaternion [x, y, z, w]");
    R = quatFromXyzw(c / n).toRotationMatrix();
  }
  return makeIso(p, R);
}

}  // namespace acyclic
