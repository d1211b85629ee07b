// Command-line parsing: defaults, composition order of rotation flags, and errors naming the flag.
#include <gtest/gtest.h>

#include "app/options.h"
#include "core/error.h"
#include "core/rotation.h"

using namespace quatview;

namespace {
Command parse(std::vector<std::string> args) { return parseCommandLine(args); }

std::string errorOf(std::vector<std::string> args) {
  try {
    parse(args);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(RenderOptions, Defaults) {
  const Command c = parse({"render", "-o", "out.png"});
  EXPECT_EQ(c.kind, CommandKind::Render);
  EXPECT_EQ(c.render.model, "");
  EXPECT_EQ(c.render.width, 512);
  EXPECT_EQ(c.render.height, 512);
  EXPECT_EQ(c.render.view.projection, Projection::Perspective);
  EXPECT_TRUE(sameRotation(c.render.view.orientation, glm::quat(1, 0, 0, 0), 0));
}

TEST(RenderOptions, AxisAngleIsHalfAngleForm) {
  const Command c = parse({"render", "m.gltf", "-o", "o.png", "--axis-angle", "0,0,2,90", "--size", "640x360"});
  EXPECT_EQ(c.render.model, "m.gltf");
  EXPECT_EQ(c.render.width, 640);
  EXPECT_EQ(c.render.height, 360);
  const float h = std::sqrt(0.5f);
  EXPECT_TRUE(sameRotation(c.render.view.orientation, glm::quat(h, 0, 0, h), 1e-6f));
}

TEST(RenderOptions, RotationFlagsComposeInOrderAfterEachOther) {
  // 90 about Y, then 90 about X (both in view space): q = qx * qy. +Z goes to +X, then stays +X.
  const Command c = parse({"render", "-o", "o.png", "--axis-angle", "0,1,0,90", "--axis-angle", "1,0,0,90"});
  const glm::quat expected =
      rotationFromAxisAngle({1, 0, 0}, glm::radians(90.0f)) * rotationFromAxisAngle({0, 1, 0}, glm::radians(90.0f));
  EXPECT_TRUE(sameRotation(c.render.view.orientation, expected, 1e-6f));
  const glm::vec3 z = c.render.view.orientation * glm::vec3(0, 0, 1);
  EXPECT_NEAR(z.x, 1, 1e-6);
  const glm::vec3 y = c.render.view.orientation * glm::vec3(0, 1, 0);
  EXPECT_NEAR(y.z, 1, 1e-6);  // +Y is untouched by the first turn, then tipped to +Z by the second
}

TEST(RenderOptions, OrientationIsScalarFirstAndNormalisedWithWarning) {
  const Command c = parse({"render", "-o", "o.png", "--orientation", "0,0,3,0"});
  EXPECT_TRUE(sameRotation(c.render.view.orientation, glm::quat(0, 0, 1, 0), 1e-6f));
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_EQ(c.warnings[0], "--orientation 0,0,3,0 has norm 3.000000; normalised to 0,0,1,0");
  EXPECT_TRUE(parse({"render", "-o", "o.png", "--orientation", "1,0,0,0"}).warnings.empty());
}

TEST(RenderOptions, ErrorsNameTheFlag) {
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--orientation", "0,0,0,0"}),
            "--orientation: \"0,0,0,0\" is a zero quaternion, which is no rotation");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--orientation", "1,0,0"}),
            "--orientation: \"1,0,0\" is not W,X,Y,Z (4 numbers)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--orientation", "1,0,0,inf"}),
            "--orientation: \"1,0,0,inf\" is not W,X,Y,Z (\"inf\" is not a finite number)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--size", "512"}), "--size: \"512\" is not WxH (e.g. 512x512)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--size", "20000x10"}),
            "--size: \"20000x10\" is not WxH with W and H whole numbers from 1 to 16384");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--projection", "fisheye"}),
            "--projection: \"fisheye\" is not perspective or ortho");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--background", "1,2,0"}),
            "--background: \"1,2,0\": each channel must be from 0 to 1");
  EXPECT_EQ(errorOf({"render", "-o"}), "-o: needs a value: OUT.png");
  EXPECT_EQ(errorOf({"render", "a.gltf", "b.gltf", "-o", "o.png"}),
            "b.gltf: unexpected argument; render takes one MODEL");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--projecton", "ortho"}),
            "--projecton: unknown option for render (did you mean --projection?)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--zzzzzzzz"}),
            "--zzzzzzzz: unknown option for render; see quatview help render");
}

TEST(CompareOptions, TolerancesAndDefaults) {
  const Command c = parse({"compare", "a.png", "b.png"});
  EXPECT_EQ(c.compare.compare.channelTolerance, CompareOptions{}.channelTolerance);
  const Command d = parse({"compare", "a.png", "b.png", "--tolerance=3", "--max-fraction", "0.5", "--diff", "d.png"});
  EXPECT_EQ(d.compare.compare.channelTolerance, 3);
  EXPECT_DOUBLE_EQ(d.compare.compare.maxDifferingFraction, 0.5);
  EXPECT_EQ(d.compare.diff, "d.png");
  EXPECT_EQ(errorOf({"compare", "a.png"}), "compare: needs two images: quatview compare ACTUAL.png REFERENCE.png");
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--tolerance", "300"}),
            "--tolerance: 300 is out of range (0.000000 to 255.000000)");
}

TEST(Help, ListsEveryOption) {
  const std::string help = helpText("");
  for (const char* flag : {"--size", "--orientation", "--axis-angle", "--projection", "--background", "--diff",
                           "--tolerance", "--max-fraction", "--json", "Exit codes"})
    EXPECT_NE(help.find(flag), std::string::npos) << flag;
  EXPECT_EQ(parse({"render", "--help"}).kind, CommandKind::Help);
  EXPECT_EQ(parse({"info", "--json"}).info.json, true);
}
