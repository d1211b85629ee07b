// glTF's attribute names and formats (gltf/gltf_attribute_formats.h) against the specification's
// tables: 3.7.2.1 (attributes), 3.7.2.2 (morph targets) and KHR_mesh_quantization's two tables. The
// validator's verdicts on files of each kind are in tests/data/validation (validation.agrees_with_khronos).
#include "gltf/gltf_attribute_formats.h"

#include <gtest/gtest.h>

namespace quatview {
namespace {

constexpr auto P = AttributePlace::Primitive, T = AttributePlace::MorphTarget;

TEST(AttributeFormats, NamesAreTheSpecificationsSemanticsWithSetsWithoutLeadingZeros) {
  ASSERT_TRUE(semanticName("TEXCOORD_10", P));
  EXPECT_EQ(semanticName("TEXCOORD_10", P)->semantic, "TEXCOORD");
  EXPECT_EQ(semanticName("TEXCOORD_10", P)->set, 10);
  EXPECT_TRUE(semanticName("TEXCOORD_10", P)->indexed);
  EXPECT_FALSE(semanticName("POSITION", P)->indexed);
  EXPECT_TRUE(semanticName("JOINTS_0", P));
  for (const char* invalid : {"TEXCOORD_01", "TEXCOORD", "TEXCOORD_", "texcoord_0", "POSITION_1", "COLOR_x", "FOO"})
    EXPECT_FALSE(semanticName(invalid, P)) << invalid;
  // A morph target moves positions, normals, tangents, texture coordinates and colours, not skins.
  EXPECT_TRUE(semanticName("COLOR_0", T));
  EXPECT_FALSE(semanticName("JOINTS_0", T));
  EXPECT_FALSE(semanticName("WEIGHTS_0", T));
}

TEST(AttributeFormats, EachSemanticHasTheTablesFormats) {
  // 3.7.2.1: one float format each but TEXCOORD (float, normalised ubyte and ushort), COLOR (the same,
  // VEC3 or VEC4), JOINTS (ubyte, ushort) and WEIGHTS (as TEXCOORD).
  EXPECT_EQ(allowedFormats("POSITION", P, false).size(), 1u);
  EXPECT_EQ(allowedFormats("NORMAL", P, false).size(), 1u);
  EXPECT_EQ(allowedFormats("TANGENT", P, false).size(), 1u);
  EXPECT_EQ(allowedFormats("TEXCOORD", P, false).size(), 3u);
  EXPECT_EQ(allowedFormats("COLOR", P, false).size(), 6u);
  EXPECT_EQ(allowedFormats("JOINTS", P, false).size(), 2u);
  EXPECT_EQ(allowedFormats("WEIGHTS", P, false).size(), 3u);
  // KHR_mesh_quantization: POSITION and TEXCOORD any 8- or 16-bit integer, normalised or not (9 with
  // float); NORMAL and TANGENT normalised signed ones.
  EXPECT_EQ(allowedFormats("POSITION", P, true).size(), 9u);
  EXPECT_EQ(allowedFormats("NORMAL", P, true).size(), 3u);
  EXPECT_EQ(allowedFormats("TANGENT", P, true).size(), 3u);
  EXPECT_EQ(allowedFormats("TEXCOORD", P, true).size(), 9u);
  EXPECT_EQ(allowedFormats("COLOR", P, true).size(), 6u);  // the extension adds nothing to COLOR
  // 3.7.2.2: targets' deltas are VEC3 float, TEXCOORD and COLOR also normalised integers of either sign.
  EXPECT_EQ(allowedFormats("POSITION", T, false).size(), 1u);
  EXPECT_EQ(allowedFormats("TANGENT", T, false).size(), 1u);
  EXPECT_EQ(allowedFormats("TEXCOORD", T, false).size(), 5u);
  EXPECT_EQ(allowedFormats("COLOR", T, false).size(), 10u);
  // With the extension, target POSITION adds signed 8- and 16-bit integers only, normalised or not.
  EXPECT_EQ(allowedFormats("POSITION", T, true).size(), 5u);
  EXPECT_EQ(allowedFormats("TEXCOORD", T, true).size(), 7u);
  EXPECT_TRUE(allowedFormats("JOINTS", T, true).empty());
}

TEST(AttributeFormats, AFormatIsItsVectorSizeTypeAndNormalisation) {
  EXPECT_TRUE(isAllowedFormat({2, ComponentType::UnsignedByte, true}, "TEXCOORD", P, false));
  EXPECT_FALSE(isAllowedFormat({2, ComponentType::UnsignedByte, false}, "TEXCOORD", P, false));
  EXPECT_TRUE(isAllowedFormat({2, ComponentType::UnsignedByte, false}, "TEXCOORD", P, true));
  EXPECT_FALSE(isAllowedFormat({3, ComponentType::Float, false}, "TEXCOORD", P, true));
  EXPECT_FALSE(isAllowedFormat({4, ComponentType::UnsignedByte, true}, "JOINTS", P, false));
  EXPECT_TRUE(isAllowedFormat({4, ComponentType::Float, false}, "TANGENT", P, false));
  EXPECT_FALSE(isAllowedFormat({4, ComponentType::Float, false}, "TANGENT", T, false));  // deltas are VEC3
  EXPECT_FALSE(isAllowedFormat({3, ComponentType::UnsignedByte, false}, "POSITION", T, true));
  EXPECT_FALSE(isAllowedFormat({0, ComponentType::Float, false}, "POSITION", P, false));  // not a vector
  EXPECT_EQ(formatText({3, ComponentType::Short, true}), "{VEC3, SHORT normalized}");
  EXPECT_EQ(formatText({2, ComponentType::Float, false}), "{VEC2, FLOAT}");
}

TEST(AttributeFormats, QuatviewDrawsTheSetsItReads) {
  EXPECT_TRUE(isDrawnAttribute(*semanticName("TEXCOORD_1", P), P));
  EXPECT_FALSE(isDrawnAttribute(*semanticName("TEXCOORD_2", P), P));
  EXPECT_TRUE(isDrawnAttribute(*semanticName("COLOR_0", P), P));
  EXPECT_FALSE(isDrawnAttribute(*semanticName("COLOR_1", P), P));
  EXPECT_TRUE(isDrawnAttribute(*semanticName("NORMAL", T), T));
  EXPECT_FALSE(isDrawnAttribute(*semanticName("TEXCOORD_0", T), T));
}

}  // namespace
}  // namespace quatview
