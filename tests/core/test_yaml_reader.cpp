#include <gtest/gtest.h>

#include "acyclic/core/error.hpp"
#include "acyclic/core/limits.hpp"
#include "core/yaml_reader.hpp"
#include "support/error_of.hpp"

using namespace acyclic;

namespace {
using acyclic::test::errorOf;  // support/error_of.hpp
}  // namespace

TEST(YamlReader, MalformedYamlNamesFileAndLine) {
  const std::string msg = errorOf([] { YamlReader::fromString("a: [1, 2\nb: 3\n", "p.yaml"); });
  EXPECT_NE(msg.find("p.yaml"), std::string::npos) << msg;
  EXPECT_NE(msg.find("malformed YAML at line"), std::string::npos) << msg;
}

TEST(YamlReader, UnknownKeyNamesKeyAndAlternatives) {
  auto r = YamlReader::fromString("seed: 1\nsede: 2\n", "p.yaml");
  const std::string msg = errorOf([&] { r.checkKeys({"seed", "step"}); });
  EXPECT_EQ(msg, "p.yaml: sede: unknown key (expected one of: seed, step)");
}

TEST(YamlReader, MissingFieldNamesDottedPath) {
  auto r = YamlReader::fromString("params:\n  step: 0.1\n", "p.yaml");
  const std::string msg = errorOf([&] { r["params"].getDouble("friction"); });
  EXPECT_EQ(msg, "p.yaml: params.friction: missing required field");
}

TEST(YamlReader, RejectsNonFiniteAndNonNumbers) {
  auto r = YamlReader::fromString("a: .nan\nb: .inf\nc: abc\nd: [1, 2]\n", "p.yaml");
  EXPECT_NE(errorOf([&] { r.getDouble("a"); }).find("finite"), std::string::npos);
  EXPECT_NE(errorOf([&] { r.getDouble("b"); }).find("finite"), std::string::npos);
  EXPECT_NE(errorOf([&] { r.getDouble("c"); }).find("expected a number, got 'abc'"), std::string::npos);
  EXPECT_NE(errorOf([&] { r["d"].asVec3(); }).find("expected a list of 3 numbers, got 2"), std::string::npos);
}

TEST(YamlReader, DefaultsApplyOnlyWhenAbsent) {
  auto r = YamlReader::fromString("a: 2.5\nflag: yes\n", "p.yaml");
  EXPECT_DOUBLE_EQ(r.getDouble("a", 1.0), 2.5);
  EXPECT_DOUBLE_EQ(r.getDouble("missing", 1.0), 1.0);
  EXPECT_TRUE(r.getBool("flag", false));
  EXPECT_EQ(r.getInt("n", 4), 4);
}

TEST(YamlReader, PoseWithQuaternionIsNormalisedAndChecked) {
  auto r = YamlReader::fromString(
      "ok: {xyz: [1, 2, 3], quaternion: [0, 0, 0.7071068, 0.7071068]}\n"
      "zero: {quaternion: [0, 0, 0, 0]}\n"
      "far: {quaternion: [0, 0, 0, 2]}\n"
      "both: {rpy: [0, 0, 0], quaternion: [0, 0, 0, 1]}\n",
      "p.yaml");
  const Iso3 X = r["ok"].asPose();
  EXPECT_TRUE(X.translation().isApprox(Vec3(1, 2, 3)));
  EXPECT_TRUE((X.linear() * Vec3::UnitX()).isApprox(Vec3::UnitY(), 1e-6));
  EXPECT_NE(errorOf([&] { r["zero"].asPose(); }).find("zero quaternion"), std::string::npos);
  EXPECT_NE(errorOf([&] { r["far"].asPose(); }).find("norm is 2"), std::string::npos);
  EXPECT_NE(errorOf([&] { r["both"].asPose(); }).find("either rpy or quaternion"), std::string::npos);
}

TEST(YamlReader, NonScalarKeysAreInputErrors) {
  // Found by fuzz/fuzz_problem: a list or a null as a map key used to escape as a yaml-cpp
  // conversion error (the CLI's "internal error", exit 3).
  for (const char* text : {"{[a, b]: 1}\n", "root: {[z: y, 0]: 1}\n", "~: 1\n"}) {
    SCOPED_TRACE(text);
    const auto r = YamlReader::fromString(text, "p.yaml");
    const YamlReader n = r.has("root") ? r["root"] : r;
    EXPECT_NE(errorOf([&] { n.checkKeys({"xyz"}); }).find("as a key"), std::string::npos);
    EXPECT_NE(errorOf([&] { n.keys(); }).find("as a key"), std::string::npos);
  }
}

TEST(YamlReader, DuplicateKeysAreRefusedAtTheirLine) {
  EXPECT_EQ(errorOf([] { YamlReader::fromString("a: 1\nb: 2\na: 3\n", "p.yaml"); }),
            "p.yaml: line 3: duplicate key 'a' (each key at most once in a map)");
  EXPECT_EQ(errorOf([] { YamlReader::fromString("m: {x: 1, y: {x: 2}, x: 3}\n", "p.yaml"); }),
            "p.yaml: line 1: duplicate key 'x' (each key at most once in a map)");
  // The same key in different maps, or as a value, is fine.
  EXPECT_NO_THROW(YamlReader::fromString("a: {a: a}\nb: [{a: 1}, {a: 2}]\n", "p.yaml"));
}

TEST(YamlReader, ASecondDocumentIsRefused) {
  EXPECT_EQ(errorOf([] { YamlReader::fromString("a: 1\n---\nb: 2\n", "p.yaml"); }),
            "p.yaml: line 2: a second YAML document ('---'): one document a file");
  EXPECT_NO_THROW(YamlReader::fromString("---\na: 1\n...\n", "p.yaml"));
  EXPECT_NO_THROW(YamlReader::fromString("", "p.yaml"));
}

TEST(YamlReader, NodeBudgetBoundsTheParser) {
  std::string text = "a: [";
  for (std::size_t i = 0; i <= limits::kMaxYamlNodes; ++i) text += "1,";
  text += "1]\n";
  EXPECT_EQ(errorOf([&] { YamlReader::fromString(text, "p.yaml"); }),
            "p.yaml: line 1: more than 100000 YAML nodes (resource policy, docs/reliability.md)");
}

TEST(YamlReader, PosesStayWithinTheWorld) {
  auto r = YamlReader::fromString("p: {xyz: [1e300, 0, 0]}\n", "p.yaml");
  EXPECT_EQ(errorOf([&] { r["p"].asPose(); }),
            "p.yaml: p.xyz (line 1): expected coordinates within +-10000 m (resource policy, docs/reliability.md)");
}
