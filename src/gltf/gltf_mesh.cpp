// Primitives: every attribute quatview draws as a generic vertex stream, morph targets, modes.
#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "gltf/gltf_attribute_formats.h"
#include "gltf/gltf_builder.h"
#include "scene/geometry.h"

namespace quatview {
namespace {

// The formats the table allows `semantic` at `place` (gltf_attribute_formats.h) as readFloats' lists.
// The pre-pass refused every other format of an attribute drawn; the union here only guards the read.
struct ReadFormat {
  std::vector<int> types;
  std::vector<int> componentTypes;
  bool normalizedInts = true;  // every integer format allowed is normalised
};

ReadFormat readFormat(std::string_view semantic, AttributePlace place, bool quantized) {
  ReadFormat read;
  for (const AttributeFormat& format : allowedFormats(semantic, place, quantized)) {
    const int type = TINYGLTF_TYPE_VEC2 + static_cast<int>(format.components) - 2;
    const int componentType = static_cast<int>(format.componentType);
    if (std::find(read.types.begin(), read.types.end(), type) == read.types.end()) read.types.push_back(type);
    if (std::find(read.componentTypes.begin(), read.componentTypes.end(), componentType) == read.componentTypes.end())
      read.componentTypes.push_back(componentType);
    if (format.componentType != ComponentType::Float && !format.normalized) read.normalizedInts = false;
  }
  return read;
}

bool usesQuantization(const BuildContext& ctx) {
  return std::find(ctx.model.extensionsUsed.begin(), ctx.model.extensionsUsed.end(), "KHR_mesh_quantization") !=
         ctx.model.extensionsUsed.end();
}

std::vector<glm::vec3> toVec3(const std::vector<float>& f) {
  std::vector<glm::vec3> out(f.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  return out;
}

VertexStream readStream(const BuildContext& ctx, int accessor, Attribute attribute, int set, std::size_t vertexCount,
                        const std::string& where) {
  const ReadFormat format = readFormat(semanticOf(attribute), AttributePlace::Primitive, usesQuantization(ctx));
  const tinygltf::Accessor& a = ctx.accessors.accessorAt(accessor, where);
  VertexStream stream;
  stream.attribute = attribute;
  stream.set = set;
  stream.components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  stream.values = ctx.accessors.readFloats(accessor, format.types, format.componentTypes, format.normalizedInts, where);
  stream.sourceType = static_cast<ComponentType>(a.componentType);
  stream.sourceNormalized = a.normalized;
  if (stream.vertexCount() != vertexCount)
    fail(ctx, where,
         "has " + std::to_string(stream.vertexCount()) + " elements but POSITION has " + std::to_string(vertexCount));
  for (std::size_t i = 0; i < stream.values.size(); ++i)
    if (!std::isfinite(stream.values[i]))
      fail(ctx, where, "vertex " + std::to_string(i / static_cast<std::size_t>(stream.components)) + " is not finite");
  return stream;
}

std::vector<MorphTarget> readTargets(const BuildContext& ctx, const tinygltf::Primitive& source,
                                     std::size_t vertexCount, const std::string& where) {
  std::vector<MorphTarget> targets(source.targets.size());
  for (std::size_t t = 0; t < source.targets.size(); ++t) {
    const std::string targetWhere = where + ".targets[" + std::to_string(t) + "]";
    for (const auto& [semantic, accessor] : source.targets[t]) {
      std::vector<glm::vec3>* out = semantic == "POSITION"  ? &targets[t].position
                                    : semantic == "NORMAL"  ? &targets[t].normal
                                    : semantic == "TANGENT" ? &targets[t].tangent
                                                            : nullptr;
      if (!out) continue;  // TEXCOORD_n and COLOR_n targets are not drawn
      const std::string at = targetWhere + "." + semantic;
      const ReadFormat format = readFormat(semantic, AttributePlace::MorphTarget, usesQuantization(ctx));
      *out = toVec3(ctx.accessors.readFloats(accessor, format.types, format.componentTypes, format.normalizedInts, at));
      if (out->size() != vertexCount)
        fail(ctx, at,
             "has " + std::to_string(out->size()) + " elements but POSITION has " + std::to_string(vertexCount));
      for (const glm::vec3& d : *out)
        if (!std::isfinite(d.x) || !std::isfinite(d.y) || !std::isfinite(d.z)) fail(ctx, at, "a delta is not finite");
    }
  }
  return targets;
}

// KHR_materials_variants: the primitive's material in each variant it maps (the pre-pass checked the
// types and the variant indices' uniqueness).
void readVariantMappings(const BuildContext& ctx, const tinygltf::Primitive& source, const std::string& where,
                         Primitive& out) {
  const auto it = source.extensions.find("KHR_materials_variants");
  if (it == source.extensions.end() || !it->second.IsObject() || !it->second.Has("mappings")) return;
  const tinygltf::Value& mappings = it->second.Get("mappings");
  const std::size_t variants = variantCount(ctx);
  out.variantMaterials.assign(variants, -1);
  for (int m = 0; m < static_cast<int>(mappings.ArrayLen()); ++m) {
    const tinygltf::Value& mapping = mappings.Get(m);
    const std::string at = where + ".extensions.KHR_materials_variants.mappings[" + std::to_string(m) + "]";
    const tinygltf::Value& material = mapping.Get("material");
    const double index = material.IsNumber() ? material.GetNumberAsDouble() : -1.0;
    if (!(index >= 0 && index < static_cast<double>(ctx.model.materials.size())))
      fail(ctx, at + ".material",
           "must be a material index (the file has " + std::to_string(ctx.model.materials.size()) + " materials)");
    const tinygltf::Value& list = mapping.Get("variants");
    for (int v = 0; v < static_cast<int>(list.ArrayLen()); ++v) {
      const double variant = list.Get(v).IsNumber() ? list.Get(v).GetNumberAsDouble() : -1.0;
      if (!(variant >= 0 && variant < static_cast<double>(variants)))
        fail(ctx, at + ".variants[" + std::to_string(v) + "]",
             "must be a variant index (the file has " + std::to_string(variants) + " variants)");
      out.variantMaterials[static_cast<std::size_t>(variant)] = static_cast<int>(index);
    }
  }
}

bool buildPrimitive(BuildContext& ctx, const tinygltf::Primitive& source, const std::vector<Material>& materials,
                    const std::string& where, Primitive& out) {
  const int mode = source.mode < 0 ? kTriangles : source.mode;
  if (mode < 0 || mode > kTriangleFan)
    fail(ctx, where + ".mode", "mode " + std::to_string(mode) + " is not a glTF primitive mode (0-6)");
  const auto attribute = [&](const char* semantic) {
    const auto it = source.attributes.find(semantic);
    return it == source.attributes.end() ? -1 : it->second;
  };
  const int position = attribute("POSITION");
  if (position < 0) {  // the spec: skip a primitive without positions
    warn(ctx, where + ".attributes", "has no POSITION; primitive skipped");
    return false;
  }
  const std::string positionWhere = where + ".attributes.POSITION";
  // Every use of an accessor counts: primitives sharing one large accessor multiply it.
  const std::uint64_t positionCount = ctx.accessors.accessorAt(position, positionWhere).count;
  charge(ctx, Budget::Vertices, positionCount * (1 + source.targets.size()), positionWhere,
         "its " + std::to_string(positionCount) + " vertices" +
             (source.targets.empty() ? "" : " and " + std::to_string(source.targets.size()) + " morph targets"));
  const auto vertexCount = static_cast<std::size_t>(positionCount);
  out.streams.push_back(readStream(ctx, position, Attribute::Position, 0, vertexCount, positionWhere));
  out.sourceVertexCount = vertexCount;
  for (const DrawnAttribute& s : kDrawnAttributes)
    if (const int accessor = attribute(s.name); accessor >= 0)
      out.streams.push_back(
          readStream(ctx, accessor, s.attribute, s.set, vertexCount, where + ".attributes." + s.name));
  if (VertexStream* normals = out.find(Attribute::Normal)) {
    // Unit length as glTF requires; a zero normal (the pre-pass warns) points at the viewer.
    for (std::size_t i = 0; i < normals->vertexCount(); ++i) {
      float* n = &normals->values[3 * i];
      const float length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      if (std::isfinite(length) && length > 0) {
        for (int c = 0; c < 3; ++c) n[c] /= length;
      } else {
        n[0] = n[1] = 0.0f;
        n[2] = 1.0f;
      }
    }
  }
  out.targets = readTargets(ctx, source, vertexCount, where);

  if (const int indices = source.indices; indices >= 0) {
    const std::string indicesWhere = where + ".indices";
    const std::uint64_t count = ctx.accessors.accessorAt(indices, indicesWhere).count;
    charge(ctx, Budget::Indices, count, indicesWhere, "its " + std::to_string(count) + " indices");
    out.indices = ctx.accessors.readIndices(indices, indicesWhere);  // each < vertexCount (checkData)
  }
  if (mode < kTriangles) {  // points and lines are drawn as the file has them
    out.mode = static_cast<PrimitiveMode>(mode);
  } else {
    out.mode = PrimitiveMode::Triangles;
    if (mode != kTriangles) {
      const std::uint64_t corners = out.elementCount();
      charge(ctx, Budget::Indices, 3 * triangleCount(mode, corners), where,
             "expanding its strip or fan to " + std::to_string(triangleCount(mode, corners)) + " triangles");
      std::vector<std::uint32_t> sequence = out.indices;
      if (sequence.empty())
        for (std::uint32_t i = 0; i < vertexCount; ++i) sequence.push_back(i);
      out.indices = triangulate(mode, sequence);
    }
    const std::size_t corners = out.elementCount();
    if (corners % 3 != 0) {
      warn(ctx, where, std::to_string(corners % 3) + " trailing vertices do not make a triangle; ignored");
      if (out.indices.empty()) {
        for (std::uint32_t i = 0; i < corners - corners % 3; ++i) out.indices.push_back(i);
      } else {
        out.indices.resize(corners - corners % 3);
      }
    }
    if (!out.find(Attribute::Normal)) {
      const std::uint64_t flatCorners = out.elementCount();
      charge(ctx, Budget::Vertices, flatCorners * (1 + out.targets.size()), where,
             "flat normals for its " + std::to_string(flatCorners / 3) + " triangles");
      generateFlatNormals(out);
    }
  }

  if (source.material >= static_cast<int>(ctx.model.materials.size()) || source.material < -1)
    fail(ctx, where + ".material",
         "material index " + std::to_string(source.material) + " is out of range (the file has " +
             std::to_string(ctx.model.materials.size()) + " materials)");
  out.material = source.material;
  readVariantMappings(ctx, source, where, out);
  // Tangents for the first material it can be drawn with (its own, then its variants') that reads them.
  std::vector<int> drawnWith{out.material};
  drawnWith.insert(drawnWith.end(), out.variantMaterials.begin(), out.variantMaterials.end());
  for (const int material : drawnWith) {
    if (out.mode != PrimitiveMode::Triangles || out.find(Attribute::Tangent)) break;
    const TangentSource tangents =
        material >= 0 ? materials[static_cast<std::size_t>(material)].tangentSource() : TangentSource{};
    if (tangents.set < 0) continue;
    if (out.find(Attribute::Texcoord, tangents.set) || tangents.withoutUv) {
      charge(ctx, Budget::Vertices, out.vertexCount(), where, "generated tangents");
      if (out.find(Attribute::Texcoord, tangents.set))
        generateTangents(out, tangents.set);
      else
        generateAxisTangents(out);
    }
    break;
  }
  return true;
}

}  // namespace

Mesh buildMesh(BuildContext& ctx, int meshIndex, const std::vector<Material>& materials, SceneStats& stats) {
  const tinygltf::Mesh& source = ctx.model.meshes[meshIndex];
  const std::string where = indexed("meshes", meshIndex);
  Mesh mesh;
  mesh.name = source.name;
  std::size_t targets = 0;
  for (std::size_t p = 0; p < source.primitives.size(); ++p) {
    Primitive primitive;
    if (buildPrimitive(ctx, source.primitives[p], materials, where + ".primitives[" + std::to_string(p) + "]",
                       primitive)) {
      targets = std::max(targets, primitive.targets.size());
      mesh.primitives.push_back(std::move(primitive));
    } else {
      ++stats.skippedPrimitives;
    }
  }
  for (const Primitive& p : mesh.primitives)
    if (p.targets.size() != targets)
      fail(ctx, where + ".primitives", "every primitive of a mesh must have the same number of morph targets");
  mesh.weights.assign(targets, 0.0f);
  if (!source.weights.empty()) {
    if (source.weights.size() != targets)
      fail(ctx, where + ".weights",
           "has " + std::to_string(source.weights.size()) + " weights for " + std::to_string(targets) +
               " morph targets");
    for (std::size_t i = 0; i < targets; ++i) {
      if (!std::isfinite(source.weights[i])) fail(ctx, where + ".weights", "must be finite numbers");
      mesh.weights[i] = static_cast<float>(source.weights[i]);
    }
  }
  return mesh;
}

}  // namespace quatview
