// The worked examples of docs/QUATERNIONS.md (its ```example blocks), checked against quatview's own
// library: the command-line parser for rotation flags, the rotation core, slerp and the arcball.
// tests/docs/quaternion_examples.py checks the same blocks against numpy and the CLI, and runs this
// test on doctored copies of the page (QUATVIEW_QUATERNIONS_DOC) to show that a wrong number fails.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/options.h"
#include "core/arcball.h"
#include "core/files.h"
#include "core/keyframes.h"
#include "core/rotation.h"

namespace quatview {
namespace {

constexpr double kTol = 1e-6;         // the page gives 8 decimals; quatview computes in float
constexpr double kDegreesTol = 1e-4;  // angles in degrees
constexpr std::uint64_t kMaxDocBytes = 1 << 20;

struct Example {
  std::string name;
  std::string kind;
  std::map<std::string, std::string> fields;  // every "key: value" line of the block
};

std::string docPath() {
  const char* override = std::getenv("QUATVIEW_QUATERNIONS_DOC");
  return override != nullptr ? override : QUATVIEW_QUATERNIONS_DOC;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// Every fenced block whose info string is exactly "example", as key: value lines.
std::vector<Example> readExamples() {
  std::istringstream doc(readRegularFile(docPath(), kMaxDocBytes));
  std::vector<Example> examples;
  bool inside = false;
  std::string line;
  while (std::getline(doc, line)) {
    if (!inside) {
      if (trim(line) == "```example") {
        inside = true;
        examples.emplace_back();
      }
      continue;
    }
    if (trim(line) == "```") {
      inside = false;
      continue;
    }
    const auto colon = line.find(':');
    if (colon == std::string::npos) {
      ADD_FAILURE() << "example block line without 'key:': " << line;
      continue;
    }
    Example& e = examples.back();
    const std::string key = trim(line.substr(0, colon));
    const std::string value = trim(line.substr(colon + 1));
    if (key == "name") e.name = value;
    if (key == "kind") e.kind = value;
    EXPECT_TRUE(e.fields.emplace(key, value).second) << "repeated key " << key << " in example '" << e.name << "'";
  }
  EXPECT_FALSE(inside) << "unterminated example block";
  return examples;
}

const std::vector<Example>& examples() {
  static const std::vector<Example> all = readExamples();
  return all;
}

std::vector<const Example*> examplesOf(const std::string& kind) {
  std::vector<const Example*> out;
  for (const Example& e : examples())
    if (e.kind == kind) out.push_back(&e);
  return out;
}

// The comma-separated numbers of `key` (which must have `count` of them).
std::vector<double> numbers(const Example& e, const std::string& key, std::size_t count) {
  const auto it = e.fields.find(key);
  if (it == e.fields.end()) {
    ADD_FAILURE() << "missing '" << key << "'";
    return std::vector<double>(count, 0.0);
  }
  std::vector<double> out;
  std::istringstream in(it->second);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const std::string text = trim(item);
    out.push_back(std::strtod(text.c_str(), &end));
    EXPECT_TRUE(!text.empty() && *end == '\0') << key << ": not a number: '" << item << "'";
  }
  EXPECT_EQ(out.size(), count) << key << ": " << it->second;
  out.resize(count, 0.0);
  return out;
}

glm::quat quatField(const Example& e, const std::string& key) {
  const std::vector<double> v = numbers(e, key, 4);
  return glm::quat(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                   static_cast<float>(v[3]));
}

glm::vec3 vecField(const Example& e, const std::string& key) {
  const std::vector<double> v = numbers(e, key, 3);
  return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

glm::vec2 pointField(const Example& e, const std::string& key) {
  const std::vector<double> v = numbers(e, key, 2);
  return glm::vec2(static_cast<float>(v[0]), static_cast<float>(v[1]));
}

// Component-wise: the page states the very quaternion quatview computes (sign included).
void expectQuat(const glm::quat& actual, const Example& e, const std::string& key) {
  const glm::quat expected = quatField(e, key);
  EXPECT_NEAR(actual.w, expected.w, kTol) << key;
  EXPECT_NEAR(actual.x, expected.x, kTol) << key;
  EXPECT_NEAR(actual.y, expected.y, kTol) << key;
  EXPECT_NEAR(actual.z, expected.z, kTol) << key;
}

void expectVec(const glm::vec3& actual, const Example& e, const std::string& key) {
  const glm::vec3 expected = vecField(e, key);
  EXPECT_NEAR(actual.x, expected.x, kTol) << key;
  EXPECT_NEAR(actual.y, expected.y, kTol) << key;
  EXPECT_NEAR(actual.z, expected.z, kTol) << key;
}

std::string trace(const Example& e) { return "example '" + e.name + "'"; }

TEST(QuaternionDocExamples, EveryKindIsPresentAndKnown) {
  const std::set<std::string> known = {"rotation", "gltf", "angle", "slerp", "arcball"};
  std::set<std::string> names;
  for (const Example& e : examples()) {
    EXPECT_FALSE(e.name.empty()) << "an example without a name";
    EXPECT_TRUE(names.insert(e.name).second) << "two examples named '" << e.name << "'";
    EXPECT_EQ(known.count(e.kind), 1u) << trace(e) << ": unknown kind '" << e.kind << "'";
  }
  for (const std::string& kind : known) EXPECT_FALSE(examplesOf(kind).empty()) << "no example of kind " << kind;
}

TEST(QuaternionDocExamples, RotationFlags) {
  for (const Example* e : examplesOf("rotation")) {
    SCOPED_TRACE(trace(*e));
    // The flags as the command line composes them: split at blanks, parsed by quatview's parser.
    std::vector<std::string> args = {"verify"};
    std::istringstream flags(e->fields.count("flags") ? e->fields.at("flags") : "");
    for (std::string arg; flags >> arg;) args.push_back(arg);
    ASSERT_GT(args.size(), 1u) << "no flags";
    const glm::quat q = parseCommandLine(args, "m.gltf").as<VerifyOptions>().view.orientation;
    expectQuat(q, *e, "quaternion");
    if (e->fields.count("axis-angle-of")) {
      const std::vector<double> aa = numbers(*e, "axis-angle-of", 4);
      const AxisAngle actual = toAxisAngle(q);
      EXPECT_NEAR(actual.axis.x, aa[0], kTol) << "axis-angle-of";
      EXPECT_NEAR(actual.axis.y, aa[1], kTol) << "axis-angle-of";
      EXPECT_NEAR(actual.axis.z, aa[2], kTol) << "axis-angle-of";
      EXPECT_NEAR(glm::degrees(static_cast<double>(actual.radians)), aa[3], kDegreesTol) << "axis-angle-of";
    }
    if (e->fields.count("vector")) expectVec(rotateBySandwich(q, vecField(*e, "vector")), *e, "result");
  }
}

TEST(QuaternionDocExamples, GltfOrder) {
  for (const Example* e : examplesOf("gltf")) {
    SCOPED_TRACE(trace(*e));
    const std::vector<double> xyzw = numbers(*e, "xyzw", 4);
    const glm::quat q = quatFromGltf(std::array<double, 4>{xyzw[0], xyzw[1], xyzw[2], xyzw[3]});
    expectQuat(q, *e, "quaternion");
    expectVec(rotateBySandwich(q, vecField(*e, "vector")), *e, "result");
  }
}

TEST(QuaternionDocExamples, AngleBetween) {
  for (const Example* e : examplesOf("angle")) {
    SCOPED_TRACE(trace(*e));
    const float radians = angleBetween(quatField(*e, "a"), quatField(*e, "b"));
    EXPECT_NEAR(glm::degrees(static_cast<double>(radians)), numbers(*e, "degrees", 1)[0], kDegreesTol);
  }
}

TEST(QuaternionDocExamples, Slerp) {
  for (const Example* e : examplesOf("slerp")) {
    SCOPED_TRACE(trace(*e));
    const float t = static_cast<float>(numbers(*e, "t", 1)[0]);
    expectQuat(slerpShortest(quatField(*e, "a"), quatField(*e, "b"), t), *e, "result");
  }
}

TEST(QuaternionDocExamples, ArcballDrag) {
  for (const Example* e : examplesOf("arcball")) {
    SCOPED_TRACE(trace(*e));
    const std::vector<double> viewport = numbers(*e, "viewport", 2);
    const glm::quat q =
        arcballDragResult(quatField(*e, "start"), static_cast<int>(viewport[0]), static_cast<int>(viewport[1]),
                          pointField(*e, "press"), pointField(*e, "release"));
    expectQuat(q, *e, "result");
  }
}

}  // namespace
}  // namespace quatview
