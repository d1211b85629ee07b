// The checked JSON document as the tinygltf::Model the builder reads (gltf/gltf_document.h): the
// values and defaults tinygltf 2.7's own parser gives (tiny_gltf.h, ParseNode ... ParseLight), the
// extensions as tinygltf::Value, and the buffers moved in, not copied.
#include "gltf/gltf_document.h"

#include <gtest/gtest.h>

#include <vector>

namespace quatview {
namespace {

using json = nlohmann::json;

tinygltf::Model modelOf(const char* text, std::vector<Bytes> buffers = {}) {
  return documentModel(json::parse(text), std::move(buffers));
}

TEST(GltfDocument, WhatTheFileLeavesOutHasTinygltfsDefaults) {
  const tinygltf::Model m = modelOf(R"({
    "asset": {"version": "2.0"},
    "nodes": [{}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
    "accessors": [{"componentType": 5126, "count": 3, "type": "VEC3"}],
    "materials": [{}],
    "textures": [{}],
    "samplers": [{}],
    "skins": [{"joints": [0]}],
    "animations": [{"channels": [{"sampler": 0, "target": {"path": "pointer"}}],
                    "samplers": [{"input": 0, "output": 0}]}],
    "extensions": {"KHR_lights_punctual": {"lights": [{"type": "spot", "spot": {}}]}}})");
  EXPECT_EQ(m.defaultScene, -1);
  const tinygltf::Node& node = m.nodes.at(0);
  EXPECT_EQ(node.mesh, -1);
  EXPECT_EQ(node.skin, -1);
  EXPECT_EQ(node.camera, -1);
  EXPECT_TRUE(node.matrix.empty() && node.translation.empty() && node.rotation.empty() && node.scale.empty());
  const tinygltf::Primitive& primitive = m.meshes.at(0).primitives.at(0);
  EXPECT_EQ(primitive.mode, TINYGLTF_MODE_TRIANGLES);
  EXPECT_EQ(primitive.indices, -1);
  EXPECT_EQ(primitive.material, -1);
  EXPECT_EQ(primitive.attributes.at("POSITION"), 0);
  const tinygltf::Accessor& accessor = m.accessors.at(0);
  EXPECT_EQ(accessor.bufferView, -1);
  EXPECT_EQ(accessor.byteOffset, 0u);
  EXPECT_FALSE(accessor.normalized);
  EXPECT_FALSE(accessor.sparse.isSparse);
  EXPECT_EQ(accessor.type, TINYGLTF_TYPE_VEC3);
  const tinygltf::Material& material = m.materials.at(0);
  EXPECT_EQ(material.alphaMode, "OPAQUE");
  EXPECT_EQ(material.alphaCutoff, 0.5);
  EXPECT_FALSE(material.doubleSided);
  EXPECT_EQ(material.emissiveFactor, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(material.pbrMetallicRoughness.baseColorFactor, (std::vector<double>{1, 1, 1, 1}));
  EXPECT_EQ(material.pbrMetallicRoughness.metallicFactor, 1.0);
  EXPECT_EQ(material.pbrMetallicRoughness.roughnessFactor, 1.0);
  EXPECT_EQ(material.pbrMetallicRoughness.baseColorTexture.index, -1);
  EXPECT_EQ(material.normalTexture.index, -1);
  EXPECT_EQ(material.normalTexture.scale, 1.0);
  EXPECT_EQ(material.occlusionTexture.strength, 1.0);
  EXPECT_EQ(m.textures.at(0).source, -1);
  EXPECT_EQ(m.textures.at(0).sampler, -1);
  const tinygltf::Sampler& sampler = m.samplers.at(0);
  EXPECT_EQ(sampler.minFilter, -1);
  EXPECT_EQ(sampler.magFilter, -1);
  EXPECT_EQ(sampler.wrapS, TINYGLTF_TEXTURE_WRAP_REPEAT);
  EXPECT_EQ(sampler.wrapT, TINYGLTF_TEXTURE_WRAP_REPEAT);
  EXPECT_EQ(m.skins.at(0).skeleton, -1);
  EXPECT_EQ(m.skins.at(0).inverseBindMatrices, -1);
  const tinygltf::Animation& animation = m.animations.at(0);
  EXPECT_EQ(animation.channels.at(0).target_node, -1);
  EXPECT_EQ(animation.channels.at(0).target_path, "pointer");
  EXPECT_EQ(animation.samplers.at(0).interpolation, "LINEAR");
  const tinygltf::Light& light = m.lights.at(0);
  EXPECT_EQ(light.intensity, 1.0);
  EXPECT_EQ(light.range, 0.0);
  EXPECT_TRUE(light.color.empty());
  EXPECT_EQ(light.spot.innerConeAngle, 0.0);
  EXPECT_DOUBLE_EQ(light.spot.outerConeAngle, 0.7853981634);
}

TEST(GltfDocument, WhatTheFileSaysIsKept) {
  const tinygltf::Model m = modelOf(R"({
    "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"name": "s", "nodes": [1.0, 0]}],
    "nodes": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 5,0,0,1], "translation": [1, 2, 3]},
              {"translation": [1, 2, 3], "rotation": [0, 0, 0, 1], "children": [0], "mesh": 0, "weights": [0.5]}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "mode": 1, "material": 0,
                               "targets": [{"POSITION": 2}]}]}],
    "accessors": [{"bufferView": 0, "byteOffset": 4.0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 1]},
                  {"componentType": 5123, "count": 3, "type": "SCALAR"},
                  {"componentType": 5126, "count": 3, "type": "VEC3",
                   "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5121, "byteOffset": 8},
                              "values": {"bufferView": 0, "byteOffset": 12}}},
                  {"componentType": 5126, "count": 3, "type": "VEC5"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 40, "byteStride": 12, "target": 34962}],
    "materials": [{"alphaMode": "MASK", "alphaCutoff": 0.25, "doubleSided": true,
                   "pbrMetallicRoughness": {"baseColorTexture": {"index": 0, "texCoord": 1}},
                   "normalTexture": {"index": 0, "scale": 2}}],
    "animations": [{"channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}}],
                    "samplers": [{"input": 0, "output": 0, "interpolation": "STEP"}]}]})");
  EXPECT_EQ(m.defaultScene, 0);
  EXPECT_EQ(m.scenes.at(0).name, "s");
  EXPECT_EQ(m.scenes.at(0).nodes, (std::vector<int>{1, 0}));  // 1.0 is an integer
  EXPECT_EQ(m.nodes.at(0).matrix.size(), 16u);
  EXPECT_TRUE(m.nodes.at(0).translation.empty());  // a matrix excludes TRS, as in tinygltf
  EXPECT_EQ(m.nodes.at(1).translation, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(m.nodes.at(1).children, (std::vector<int>{0}));
  EXPECT_EQ(m.nodes.at(1).weights, (std::vector<double>{0.5}));
  const tinygltf::Primitive& primitive = m.meshes.at(0).primitives.at(0);
  EXPECT_EQ(primitive.indices, 1);  // an index accessor without bufferView stays the primitive's
  EXPECT_EQ(primitive.mode, 1);
  EXPECT_EQ(primitive.targets.at(0).at("POSITION"), 2);
  EXPECT_EQ(m.accessors.at(0).byteOffset, 4u);
  EXPECT_EQ(m.accessors.at(0).maxValues, (std::vector<double>{1, 1, 1}));
  const tinygltf::Accessor& sparse = m.accessors.at(2);
  EXPECT_TRUE(sparse.sparse.isSparse);
  EXPECT_EQ(sparse.sparse.count, 1);
  EXPECT_EQ(sparse.sparse.indices.byteOffset, 8);
  EXPECT_EQ(sparse.sparse.indices.componentType, 5121);
  EXPECT_EQ(sparse.sparse.values.byteOffset, 12);
  EXPECT_EQ(m.accessors.at(3).type, TINYGLTF_TYPE_SCALAR);  // read by nothing (the pre-pass refuses one read)
  EXPECT_EQ(m.bufferViews.at(0).byteStride, 12u);
  EXPECT_EQ(m.bufferViews.at(0).target, 34962);
  const tinygltf::Material& material = m.materials.at(0);
  EXPECT_EQ(material.alphaMode, "MASK");
  EXPECT_EQ(material.alphaCutoff, 0.25);
  EXPECT_TRUE(material.doubleSided);
  EXPECT_EQ(material.pbrMetallicRoughness.baseColorTexture.index, 0);
  EXPECT_EQ(material.pbrMetallicRoughness.baseColorTexture.texCoord, 1);
  EXPECT_EQ(material.normalTexture.scale, 2.0);
  EXPECT_EQ(m.animations.at(0).channels.at(0).target_node, 1);
  EXPECT_EQ(m.animations.at(0).samplers.at(0).interpolation, "STEP");
}

TEST(GltfDocument, ExtensionsAreValuesAsTinygltfHoldsThem) {
  const tinygltf::Model m = modelOf(R"({
    "asset": {"version": "2.0"},
    "materials": [{"extensions": {
      "KHR_materials_emissive_strength": {"emissiveStrength": 2.0, "extras": {"big": [1, 2, 3]}},
      "KHR_materials_ior": {"ior": 1.5},
      "KHR_materials_unlit": {},
      "EXT_nested": {"list": [1, null, {}, "a"], "empty": {}, "flag": true},
      "KHR_texture_transform": "Not an object"}}]})");
  const tinygltf::ExtensionMap& extensions = m.materials.at(0).extensions;
  const tinygltf::Value& strength = extensions.at("KHR_materials_emissive_strength");
  EXPECT_TRUE(strength.Get("emissiveStrength").IsInt());  // 2.0 is an integer
  EXPECT_EQ(strength.Get("emissiveStrength").GetNumberAsInt(), 2);
  EXPECT_FALSE(strength.Has("extras"));  // never converted
  EXPECT_TRUE(extensions.at("KHR_materials_ior").Get("ior").IsReal());
  EXPECT_TRUE(extensions.at("KHR_materials_unlit").IsObject());  // an empty extension is still there
  const tinygltf::Value& nested = extensions.at("EXT_nested");
  EXPECT_EQ(nested.Get("list").ArrayLen(), 2u);  // null and {} are no value
  EXPECT_EQ(nested.Get("list").Get(1).Get<std::string>(), "a");
  EXPECT_FALSE(nested.Has("empty"));
  EXPECT_TRUE(nested.Get("flag").Get<bool>());
  EXPECT_EQ(extensions.count("KHR_texture_transform"), 0u);  // not an object: left out
}

TEST(GltfDocument, BuffersAreMovedInNotCopied) {
  std::vector<Bytes> buffers(2);
  buffers[0].assign(64, 7);
  const unsigned char* bytes = buffers[0].data();
  const tinygltf::Model m = modelOf(R"({"asset": {"version": "2.0"},
    "buffers": [{"byteLength": 64}, {"byteLength": 8, "uri": "unread.bin"}]})",
                                    std::move(buffers));
  ASSERT_EQ(m.buffers.size(), 2u);
  EXPECT_EQ(m.buffers[0].data.data(), bytes);
  EXPECT_EQ(m.buffers[0].data.size(), 64u);
  EXPECT_TRUE(m.buffers[1].data.empty());
  EXPECT_EQ(m.buffers[1].uri, "unread.bin");
}

}  // namespace
}  // namespace quatview
