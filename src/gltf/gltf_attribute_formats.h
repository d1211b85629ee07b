#pragma once
// glTF 2.0's vertex attribute semantics and the formats each may have: 3.7.2.1 for a primitive's
// attributes, 3.7.2.2 for its morph targets, and what KHR_mesh_quantization adds to both. One table,
// by which the pre-pass checks a file and the builder reads its streams.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace quatview {

// Where an attribute is: in a primitive's `attributes` or in one of its morph `targets`.
enum class AttributePlace : std::uint8_t { Primitive, MorphTarget };

// A stored format: VEC<components> of componentType, normalised or not.
struct AttributeFormat {
  std::size_t components = 0;
  ComponentType componentType = ComponentType::Float;
  bool normalized = false;
};

// An attribute name split: "TEXCOORD_1" is {"TEXCOORD", 1}; "POSITION" is {"POSITION", 0}.
struct SemanticName {
  std::string_view semantic;
  int set = 0;
  bool indexed = false;  // TEXCOORD_n, COLOR_n, JOINTS_n, WEIGHTS_n
};

// The name as glTF defines it at `place`; nullopt for a name it does not define there (an application's
// own "_NAME" included: those may have any format).
std::optional<SemanticName> semanticName(std::string_view name, AttributePlace place);

// The formats `semantic` may have at `place`, in the validator's order; `quantized` when the file uses
// KHR_mesh_quantization.
std::vector<AttributeFormat> allowedFormats(std::string_view semantic, AttributePlace place, bool quantized);

bool isAllowedFormat(const AttributeFormat& format, std::string_view semantic, AttributePlace place, bool quantized);

// "{VEC3, SHORT normalized}", as the validator writes a format.
std::string formatText(const AttributeFormat& format);

// The attributes quatview draws besides POSITION, in the order the builder reads them; the others
// (TEXCOORD_2, COLOR_1, an application's "_NAME") are read by nothing. Of a morph target it draws
// POSITION, NORMAL and TANGENT.
struct DrawnAttribute {
  const char* name;
  Attribute attribute;
  int set;
};
inline constexpr DrawnAttribute kDrawnAttributes[] = {
    {"NORMAL", Attribute::Normal, 0},       {"TANGENT", Attribute::Tangent, 0},
    {"TEXCOORD_0", Attribute::Texcoord, 0}, {"TEXCOORD_1", Attribute::Texcoord, 1},
    {"COLOR_0", Attribute::Color, 0},       {"JOINTS_0", Attribute::Joints, 0},
    {"JOINTS_1", Attribute::Joints, 1},     {"WEIGHTS_0", Attribute::Weights, 0},
    {"WEIGHTS_1", Attribute::Weights, 1},
};

// The semantic of a stream ("TEXCOORD" for Attribute::Texcoord).
std::string_view semanticOf(Attribute attribute);

// Whether quatview draws the attribute `name` at `place`.
bool isDrawnAttribute(const SemanticName& name, AttributePlace place);

}  // namespace quatview
