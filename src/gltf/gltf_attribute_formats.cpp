#include "gltf/gltf_attribute_formats.h"

#include <algorithm>
#include <cctype>
#include <iterator>

#include "gltf/gltf_accessors.h"

namespace quatview {

namespace {

constexpr auto B = ComponentType::Byte, UB = ComponentType::UnsignedByte, S = ComponentType::Short,
               US = ComponentType::UnsignedShort, F = ComponentType::Float;
constexpr auto P = AttributePlace::Primitive, T = AttributePlace::MorphTarget;

struct FormatRow {
  const char* semantic;
  AttributePlace place;
  bool quantized;  // allowed only with KHR_mesh_quantization
  std::size_t components;
  ComponentType componentType;
  bool normalized;
};

// glTF 2.0 3.7.2.1 and 3.7.2.2, then KHR_mesh_quantization's "Extending Mesh Attributes" tables.
constexpr FormatRow kFormats[] = {
    {"POSITION", P, false, 3, F, false}, {"POSITION", P, true, 3, B, false},  {"POSITION", P, true, 3, B, true},
    {"POSITION", P, true, 3, UB, false}, {"POSITION", P, true, 3, UB, true},  {"POSITION", P, true, 3, S, false},
    {"POSITION", P, true, 3, S, true},   {"POSITION", P, true, 3, US, false}, {"POSITION", P, true, 3, US, true},
    {"NORMAL", P, false, 3, F, false},   {"NORMAL", P, true, 3, B, true},     {"NORMAL", P, true, 3, S, true},
    {"TANGENT", P, false, 4, F, false},  {"TANGENT", P, true, 4, B, true},    {"TANGENT", P, true, 4, S, true},
    {"TEXCOORD", P, false, 2, F, false}, {"TEXCOORD", P, true, 2, B, false},  {"TEXCOORD", P, true, 2, B, true},
    {"TEXCOORD", P, true, 2, UB, false}, {"TEXCOORD", P, false, 2, UB, true}, {"TEXCOORD", P, true, 2, S, false},
    {"TEXCOORD", P, true, 2, S, true},   {"TEXCOORD", P, true, 2, US, false}, {"TEXCOORD", P, false, 2, US, true},
    {"COLOR", P, false, 3, F, false},    {"COLOR", P, false, 3, UB, true},    {"COLOR", P, false, 3, US, true},
    {"COLOR", P, false, 4, F, false},    {"COLOR", P, false, 4, UB, true},    {"COLOR", P, false, 4, US, true},
    {"JOINTS", P, false, 4, UB, false},  {"JOINTS", P, false, 4, US, false},  {"WEIGHTS", P, false, 4, F, false},
    {"WEIGHTS", P, false, 4, UB, true},  {"WEIGHTS", P, false, 4, US, true},  {"POSITION", T, false, 3, F, false},
    {"POSITION", T, true, 3, B, false},  {"POSITION", T, true, 3, B, true},   {"POSITION", T, true, 3, S, false},
    {"POSITION", T, true, 3, S, true},   {"NORMAL", T, false, 3, F, false},   {"NORMAL", T, true, 3, B, true},
    {"NORMAL", T, true, 3, S, true},     {"TANGENT", T, false, 3, F, false},  {"TANGENT", T, true, 3, B, true},
    {"TANGENT", T, true, 3, S, true},    {"TEXCOORD", T, false, 2, F, false}, {"TEXCOORD", T, true, 2, B, false},
    {"TEXCOORD", T, false, 2, B, true},  {"TEXCOORD", T, false, 2, UB, true}, {"TEXCOORD", T, true, 2, S, false},
    {"TEXCOORD", T, false, 2, S, true},  {"TEXCOORD", T, false, 2, US, true}, {"COLOR", T, false, 3, F, false},
    {"COLOR", T, false, 3, B, true},     {"COLOR", T, false, 3, UB, true},    {"COLOR", T, false, 3, S, true},
    {"COLOR", T, false, 3, US, true},    {"COLOR", T, false, 4, F, false},    {"COLOR", T, false, 4, B, true},
    {"COLOR", T, false, 4, UB, true},    {"COLOR", T, false, 4, S, true},     {"COLOR", T, false, 4, US, true},
};

}  // namespace

std::optional<SemanticName> semanticName(std::string_view name, AttributePlace place) {
  for (const char* plain : {"POSITION", "NORMAL", "TANGENT"})
    if (name == plain) return SemanticName{plain, 0, false};
  for (const char* indexed : {"TEXCOORD", "COLOR", "JOINTS", "WEIGHTS"}) {
    if (place == AttributePlace::MorphTarget &&
        (std::string_view(indexed) == "JOINTS" || std::string_view(indexed) == "WEIGHTS"))
      continue;
    const std::string_view prefix(indexed);
    if (name.size() < prefix.size() + 2 || name.substr(0, prefix.size()) != prefix || name[prefix.size()] != '_')
      continue;
    const std::string_view digits = name.substr(prefix.size() + 1);
    // A set is 0 or a number without leading zeros ("TEXCOORD_01" is not a name glTF defines).
    if (digits.size() > 9 || (digits.size() > 1 && digits[0] == '0') ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      return std::nullopt;
    int set = 0;
    for (const char c : digits) set = set * 10 + (c - '0');
    return SemanticName{prefix, set, true};
  }
  return std::nullopt;
}

std::vector<AttributeFormat> allowedFormats(std::string_view semantic, AttributePlace place, bool quantized) {
  std::vector<AttributeFormat> out;
  for (const FormatRow& row : kFormats)
    if (row.semantic == semantic && row.place == place && (quantized || !row.quantized))
      out.push_back({row.components, row.componentType, row.normalized});
  return out;
}

bool isAllowedFormat(const AttributeFormat& format, std::string_view semantic, AttributePlace place, bool quantized) {
  const std::vector<AttributeFormat> allowed = allowedFormats(semantic, place, quantized);
  return std::any_of(allowed.begin(), allowed.end(), [&](const AttributeFormat& a) {
    return a.components == format.components && a.componentType == format.componentType &&
           a.normalized == format.normalized;
  });
}

std::string formatText(const AttributeFormat& format) {
  return "{VEC" + std::to_string(format.components) + ", " + componentTypeName(static_cast<int>(format.componentType)) +
         (format.normalized ? " normalized}" : "}");
}

std::string_view semanticOf(Attribute attribute) {
  switch (attribute) {
    case Attribute::Position: return "POSITION";
    case Attribute::Normal: return "NORMAL";
    case Attribute::Tangent: return "TANGENT";
    case Attribute::Texcoord: return "TEXCOORD";
    case Attribute::Color: return "COLOR";
    case Attribute::Joints: return "JOINTS";
    case Attribute::Weights: return "WEIGHTS";
  }
  return "";
}

bool isDrawnAttribute(const SemanticName& name, AttributePlace place) {
  if (!name.indexed) return true;  // POSITION, NORMAL, TANGENT, in a primitive or a morph target
  if (place == AttributePlace::MorphTarget) return false;
  return std::any_of(std::begin(kDrawnAttributes), std::end(kDrawnAttributes), [&](const DrawnAttribute& drawn) {
    return semanticOf(drawn.attribute) == name.semantic && drawn.set == name.set;
  });
}

}  // namespace quatview
