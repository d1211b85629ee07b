// Loader tests: the generated models load into the Scene the spec describes, glTF's x,y,z,w
// quaternions and T*R*S are applied right, and every invalid file names its defect.
#include <gtest/gtest.h>
#include <algorithm>

#include <fstream>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "core/error.h"
#include "core/rotation.h"
#include "gltf/gltf_loader.h"
#include "image/image_decode.h"
#include "image/png.h"
#include "scene/geometry.h"
#include "scene/pose.h"

using namespace quatview;

namespace {

const std::string kModels = QUATVIEW_MODELS_DIR;
const std::string kData = QUATVIEW_TEST_DATA_DIR;
const std::string kOutput = QUATVIEW_TEST_OUTPUT_DIR;

void expectNear(const glm::vec3& a, const glm::vec3& b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

glm::vec3 transformPoint(const glm::mat4& m, const glm::vec3& p) { return glm::vec3(m * glm::vec4(p, 1.0f)); }

std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t n = static_cast<std::uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) n |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) n |= static_cast<std::uint8_t>(bytes[i + 2]);
    const std::size_t present = std::min<std::size_t>(3, bytes.size() - i);  // bytes in this group
    for (std::size_t k = 0; k < 4; ++k) out += k <= present ? digits[(n >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

// Writes a one-mesh .gltf with a data-URI buffer: float positions and u16 indices (none when empty).
std::string writeTinyGltf(const std::string& name, const std::vector<float>& positions,
                          const std::vector<std::uint16_t>& indices, int mode, const std::string& nodeJson) {
  std::string bytes(reinterpret_cast<const char*>(positions.data()), positions.size() * 4);
  const std::size_t positionBytes = bytes.size();
  bytes.append(reinterpret_cast<const char*>(indices.data()), indices.size() * 2);
  const std::size_t count = positions.size() / 3;
  std::string json = R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[)" + nodeJson +
                     R"(],"meshes":[{"primitives":[{"attributes":{"POSITION":0},"mode":)" + std::to_string(mode) +
                     (indices.empty() ? "" : R"(,"indices":1)") +
                     R"(}]}],"accessors":[{"bufferView":0,"componentType":5126,"count":)" + std::to_string(count) +
                     R"(,"type":"VEC3"})" +
                     (indices.empty() ? ""
                                      : R"(,{"bufferView":1,"componentType":5123,"count":)" +
                                            std::to_string(indices.size()) + R"(,"type":"SCALAR"})") +
                     R"(],"bufferViews":[{"buffer":0,"byteLength":)" + std::to_string(positionBytes) + "}" +
                     (indices.empty() ? ""
                                      : R"(,{"buffer":0,"byteOffset":)" + std::to_string(positionBytes) +
                                            R"(,"byteLength":)" + std::to_string(indices.size() * 2) + "}") +
                     R"(],"buffers":[{"byteLength":)" + std::to_string(bytes.size()) +
                     R"(,"uri":"data:application/octet-stream;base64,)" + base64(bytes) + R"("}]})";
  std::string path = kOutput + "/" + name + ".gltf";
  std::ofstream(path) << json;
  return path;
}

const std::vector<float> kTriangle = {0, 0, 0, 1, 0, 0, 0, 1, 0};

std::vector<glm::vec3> vec3s(const VertexStream* stream) {
  std::vector<glm::vec3> out;
  if (stream)
    for (std::size_t i = 0; i < stream->vertexCount(); ++i) out.emplace_back(stream->at(i));
  return out;
}
std::vector<glm::vec3> positionsOf(const Primitive& p) { return vec3s(&p.positions()); }
std::vector<glm::vec3> normalsOf(const Primitive& p) { return vec3s(p.find(Attribute::Normal)); }

}  // namespace

TEST(DefaultModel, CountsBoundsAndSphere) {
  const Scene scene = loadGltf(std::string(QUATVIEW_ASSETS_DIR) + "/quatview_axes.gltf").scene;
  EXPECT_EQ(scene.drawnTriangleCount(), 66u);
  EXPECT_EQ(scene.drawnVertexCount(), 144u);
  EXPECT_EQ(scene.materials.size(), 9u);
  expectNear(scene.framing.bounds.min, {-0.5f, -0.4f, -0.3f});
  expectNear(scene.framing.bounds.max, {1.4f, 1.1f, 0.8f});
  expectNear(scene.framing.sphere.center, {0.45f, 0.35f, 0.25f});
  // The sphere encloses every vertex and touches at least one.
  float farthest = 0;
  for (const Primitive& p : scene.meshes[0].primitives)
    for (const glm::vec3& v : positionsOf(p))
      farthest = std::max(farthest, glm::length(v - scene.framing.sphere.center));
  EXPECT_FLOAT_EQ(scene.framing.sphere.radius, farthest);
}

TEST(Hierarchy, DefaultSceneIsTheOneTheFileNames) {
  const Scene scene = loadGltf(kModels + "/hierarchy_textured.gltf").scene;
  EXPECT_EQ(scene.scenes.size(), 2u);
  EXPECT_EQ(scene.sceneIndex, 1);
  EXPECT_EQ(scene.name, "main");
  EXPECT_EQ(scene.roots, (std::vector<int>{3, 4}));
  // Node 5 belongs to scene 0 only.
  EXPECT_EQ(std::count(scene.drawnNodes.begin(), scene.drawnNodes.end(), 5), 0);
}

TEST(Hierarchy, WorldMatricesAreParentTimesTRS) {
  const Scene scene = loadGltf(kModels + "/hierarchy_textured.gltf").scene;
  const Pose pose = restPose(scene);
  struct World {
    glm::mat4 local, world;
  };
  const auto nodeAt = [&](std::size_t i) { return World{toMatrix(scene.nodes[i].rest), pose.world[i]}; };
  const World root = nodeAt(3);
  // root: T(0,0.3,0) * R(30 deg about (1,2,2)/3, stored x,y,z,w) * S(1.2,0.9,1).
  const glm::quat r = rotationFromAxisAngle({1, 2, 2}, glm::radians(30.0f));
  const glm::mat4 expectedRoot =
      glm::translate(glm::mat4(1), {0, 0.3f, 0}) * glm::mat4_cast(r) * glm::scale(glm::mat4(1), {1.2f, 0.9f, 1.0f});
  for (const glm::vec3 p : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0.3f, -0.2f, 0.9f)})
    expectNear(transformPoint(root.world, p), transformPoint(expectedRoot, p));
  // child_matrix: its matrix is 90 deg about +Z then translation (1.6, 0.2, 0), column-major.
  const World child = nodeAt(1);
  expectNear(transformPoint(child.local, {1, 0, 0}), {1.6f, 1.2f, 0});
  expectNear(transformPoint(child.world, {0, 0, 0}), transformPoint(root.world, {1.6f, 0.2f, 0}));
  // grandchild_trs below it: world = root * child * (T * R * S).
  const World grandchild = nodeAt(0);
  const glm::mat4 local = glm::translate(glm::mat4(1), {1.2f, 0, 0}) *
                          glm::mat4_cast(rotationFromAxisAngle({1, 0, 0}, glm::radians(45.0f))) *
                          glm::scale(glm::mat4(1), glm::vec3(0.8f));
  expectNear(transformPoint(grandchild.world, {0, 1, 0}), transformPoint(root.world * child.local * local, {0, 1, 0}));
}

TEST(Hierarchy, PrimitivesIndicesTexturesAndPoints) {
  const Scene scene = loadGltf(kModels + "/hierarchy_textured.gltf").scene;
  EXPECT_EQ(scene.stats.skippedPrimitives, 0u);
  ASSERT_EQ(scene.meshes[1].primitives.size(), 2u);  // the POINTS ring is kept and drawn
  EXPECT_EQ(scene.meshes[1].primitives[1].mode, PrimitiveMode::Points);
  EXPECT_EQ(scene.meshes[1].primitives[1].find(Attribute::Normal), nullptr);  // points get no flat normals
  EXPECT_FALSE(scene.meshes[0].primitives[0].indices.empty());                // uint8 indices
  EXPECT_NE(scene.meshes[0].primitives[0].find(Attribute::Texcoord, 0), nullptr);
  EXPECT_EQ(scene.meshes[2].primitives[0].indices.size(), 0u);  // not indexed
  EXPECT_TRUE(scene.materials[3].doubleSided);
  ASSERT_EQ(scene.textures.size(), 1u);
  EXPECT_GT(scene.textures[0].width, 0);
  EXPECT_EQ(scene.textures[0].rgba.size(),
            static_cast<std::size_t>(scene.textures[0].width * scene.textures[0].height * 4));
  EXPECT_EQ(scene.textures[0].sampler.magFilter, Filter::Nearest);  // from the file's sampler
  // The wedge mesh is drawn by two nodes.
  EXPECT_EQ(
      std::count_if(scene.drawnNodes.begin(), scene.drawnNodes.end(), [&](int n) { return scene.nodes[n].mesh == 2; }),
      2);
  EXPECT_EQ(scene.drawnTriangleCount(), 50u);  // 42 in the file, the 8-triangle wedge drawn twice
}

TEST(Glb, LoadsAndGeneratesFlatNormals) {
  const Scene scene = loadGltf(kModels + "/letter_f.glb").scene;
  EXPECT_EQ(scene.drawnTriangleCount(), 36u);
  for (const Primitive& p : scene.meshes[0].primitives) {
    const std::vector<glm::vec3> positions = positionsOf(p), normals = normalsOf(p);
    ASSERT_EQ(normals.size(), positions.size());
    ASSERT_TRUE(p.indices.empty());  // split per triangle so each corner carries its face normal
    for (std::size_t t = 0; t + 2 < positions.size(); t += 3) {
      const glm::vec3 face =
          glm::normalize(glm::cross(positions[t + 1] - positions[t], positions[t + 2] - positions[t]));
      for (std::size_t k = 0; k < 3; ++k) expectNear(normals[t + k], face);
    }
  }
}

TEST(Glb, SameContentAsGltf) {
  const Scene a = loadGltf(kData + "/minimal_triangle.gltf").scene;
  const Scene b = loadGltf(kData + "/minimal_triangle.glb").scene;
  const std::vector<glm::vec3> pa = positionsOf(a.meshes[0].primitives[0]), pb = positionsOf(b.meshes[0].primitives[0]);
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) expectNear(pa[i], pb[i], 0);
}

TEST(NodeRotation, GltfQuaternionIsXyzw) {
  // 90 degrees about +Z, stored x,y,z,w: +X must land on +Y.
  const std::string path =
      writeTinyGltf("rotated_node", kTriangle, {}, 4, R"({"mesh":0,"rotation":[0,0,0.7071068,0.7071068]})");
  const Scene scene = loadGltf(path).scene;
  expectNear(transformPoint(restPose(scene).world[0], {1, 0, 0}), {0, 1, 0});
}

TEST(NodeRotation, NonUnitIsNormalisedWithWarning) {
  const std::string path = writeTinyGltf("non_unit_rotation", kTriangle, {}, 4, R"({"mesh":0,"rotation":[0,0,2,2]})");
  const LoadedScene loaded = loadGltf(path);
  expectNear(transformPoint(restPose(loaded.scene).world[0], {1, 0, 0}), {0, 1, 0});
  // (Also warned: the test triangle's POSITION has no min/max, which the validator calls an error.)
  EXPECT_EQ(std::count(loaded.warnings.begin(), loaded.warnings.end(),
                       "nodes[0].rotation: is not a unit quaternion; normalised"),
            1);
}

TEST(Modes, StripAndFanBecomeTriangleLists) {
  const std::vector<float> quad = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const Scene strip = loadGltf(writeTinyGltf("strip", quad, {0, 1, 2, 3}, 5, R"({"mesh":0})")).scene;
  // A strip 0 1 2 3 is the triangles (0 1 2) and (2 1 3), both counter-clockwise.
  EXPECT_EQ(strip.drawnTriangleCount(), 2u);
  for (const glm::vec3& n : normalsOf(strip.meshes[0].primitives[0])) expectNear(n, {0, 0, 1});
  const Scene fan = loadGltf(writeTinyGltf("fan", {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {}, 6, R"({"mesh":0})")).scene;
  EXPECT_EQ(fan.drawnTriangleCount(), 2u);
  for (const glm::vec3& n : normalsOf(fan.meshes[0].primitives[0])) expectNear(n, {0, 0, 1});
}

TEST(Modes, LinesAreKeptWithTheirMode) {
  const LoadedScene loaded = loadGltf(writeTinyGltf("lines", kTriangle, {0, 1}, 1, R"({"mesh":0})"));
  EXPECT_EQ(loaded.scene.stats.skippedPrimitives, 0u);
  EXPECT_EQ(loaded.scene.drawnTriangleCount(), 0u);
  ASSERT_EQ(loaded.scene.meshes[0].primitives.size(), 1u);
  EXPECT_EQ(loaded.scene.meshes[0].primitives[0].mode, PrimitiveMode::Lines);
  EXPECT_EQ(loaded.scene.meshes[0].primitives[0].indices, (std::vector<std::uint32_t>{0, 1}));
  EXPECT_FALSE(loaded.scene.framing.bounds.empty());  // lines are framed like any drawn vertex
}

// Each invalid file names the place of its one defect (tests/data/README.md).
struct InvalidCase {
  const char* file;
  const char* where;
  const char* reasonStart;
};

class InvalidFile : public ::testing::TestWithParam<InvalidCase> {};

TEST_P(InvalidFile, NamesThePlaceAndTheReason) {
  const InvalidCase c = GetParam();
  try {
    loadGltf(kData + "/" + c.file);
    FAIL() << c.file << " loaded";
  } catch (const InputError& e) {
    EXPECT_EQ(e.path(), kData + "/" + c.file);
    EXPECT_EQ(e.where(), c.where);
    EXPECT_EQ(e.reason().rfind(c.reasonStart, 0), 0u) << e.reason();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Data, InvalidFile,
    ::testing::Values(
        InvalidCase{"not_gltf.gltf", "", "not a glTF file"},
        InvalidCase{"invalid_json.gltf", "", "invalid JSON: parse error at line 7"},
        InvalidCase{"truncated.glb", "glb header", "declares 604 bytes but the file has 580"},
        InvalidCase{"accessor_out_of_bounds.gltf", "accessors[0]", "offset 0, 4 elements"},
        InvalidCase{"bufferview_out_of_bounds.gltf", "bufferViews[1]", "bytes 36 + 12"},
        InvalidCase{"index_out_of_range.gltf", "meshes[0].primitives[0].indices", "index 7 at position 2"},
        InvalidCase{"missing_bin.gltf", "buffers[0].uri", "\"missing_bin.bin\" names no file"},
        InvalidCase{"bad_accessor_index.gltf", "meshes[0].primitives[0].attributes.POSITION", "refers to accessors[9]"},
        InvalidCase{"wrong_component_type.gltf", "meshes[0].primitives[0].attributes.POSITION",
                    "accessors[0] is {VEC3, UNSIGNED_BYTE}; POSITION must be one of {VEC3, FLOAT}"},
        InvalidCase{"node_cycle.gltf", "nodes[0]", "node 0 is its own ancestor"},
        InvalidCase{"does_not_exist.gltf", "", "cannot open: No such file or directory"}));

namespace {

// A quad with positions, unit normals and texture coordinates, written as glTF in one of two layouts:
// each attribute in its own tightly packed bufferView with 32-bit indices (read by one bulk copy), or
// all three interleaved in one bufferView of stride 32 with 16-bit indices (read element by element).
const std::vector<float> kQuadPositions = {-1, -1, 0, 1, -1, 0.5f, 1, 1, 0, -1, 1, -0.25f};
const std::vector<float> kQuadNormals = {0, 0, 1, 0, 1, 0, 1, 0, 0, 0, 0, -1};
const std::vector<float> kQuadUvs = {0.1f, 0.2f, 0.9f, 0.125f, 0.75f, 1, 0, 0.5f};
const std::vector<std::uint32_t> kQuadIndices = {0, 1, 2, 0, 2, 3};

std::string writeQuad(const std::string& name, bool interleaved) {
  std::string bytes, views, accessors;
  const auto append = [&bytes](const void* data, std::size_t size) {
    bytes.append(static_cast<const char*>(data), size);
  };
  const auto view = [&](std::size_t offset, std::size_t length, int stride) {
    views += std::string(views.empty() ? "" : ",") + R"({"buffer":0,"byteOffset":)" + std::to_string(offset) +
             R"(,"byteLength":)" + std::to_string(length) +
             (stride ? R"(,"byteStride":)" + std::to_string(stride) : "") + "}";
  };
  const auto accessor = [&](int viewIndex, std::size_t offset, const char* type, int componentType, std::size_t count,
                            const std::string& bounds) {
    accessors += std::string(accessors.empty() ? "" : ",") + R"({"bufferView":)" + std::to_string(viewIndex) +
                 R"(,"byteOffset":)" + std::to_string(offset) + R"(,"componentType":)" + std::to_string(componentType) +
                 R"(,"count":)" + std::to_string(count) + R"(,"type":")" + type + "\"" + bounds + "}";
  };
  const std::string positionBounds = R"(,"min":[-1,-1,-0.25],"max":[1,1,0.5])";
  if (interleaved) {
    for (std::size_t v = 0; v < 4; ++v) {
      append(&kQuadPositions[3 * v], 12);
      append(&kQuadNormals[3 * v], 12);
      append(&kQuadUvs[2 * v], 8);
    }
    view(0, 128, 32);
    accessor(0, 0, "VEC3", 5126, 4, positionBounds);
    accessor(0, 12, "VEC3", 5126, 4, "");
    accessor(0, 24, "VEC2", 5126, 4, "");
    const std::vector<std::uint16_t> indices(kQuadIndices.begin(), kQuadIndices.end());
    append(indices.data(), 12);
    view(128, 12, 0);
    accessor(1, 0, "SCALAR", 5123, 6, "");
  } else {
    append(kQuadPositions.data(), 48);
    append(kQuadNormals.data(), 48);
    append(kQuadUvs.data(), 32);
    append(kQuadIndices.data(), 24);
    view(0, 48, 0);
    view(48, 48, 0);
    view(96, 32, 0);
    view(128, 24, 0);
    accessor(0, 0, "VEC3", 5126, 4, positionBounds);
    accessor(1, 0, "VEC3", 5126, 4, "");
    accessor(2, 0, "VEC2", 5126, 4, "");
    accessor(3, 0, "SCALAR", 5125, 6, "");
  }
  const std::string json =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
      R"("meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2},"indices":3}]}],)"
      R"("accessors":[)" +
      accessors + R"(],"bufferViews":[)" + views + R"(],"buffers":[{"byteLength":)" + std::to_string(bytes.size()) +
      R"(,"uri":"data:application/octet-stream;base64,)" + base64(bytes) + R"("}]})";
  std::string path = kOutput + "/" + name + ".gltf";
  std::ofstream(path) << json;
  return path;
}

}  // namespace

// Both layouts must give exactly the values written: the bulk copy of packed floats and 32-bit
// indices, and the strided reads of interleaved floats and 16-bit indices.
TEST(Layouts, PackedAndInterleavedReadTheValuesWritten) {
  for (const bool interleaved : {false, true}) {
    SCOPED_TRACE(interleaved ? "interleaved" : "packed");
    const LoadedScene loaded = loadGltf(writeQuad(interleaved ? "quad_interleaved" : "quad_packed", interleaved), {});
    ASSERT_EQ(loaded.scene.meshes.size(), 1u);
    ASSERT_EQ(loaded.scene.meshes[0].primitives.size(), 1u);
    const Primitive& p = loaded.scene.meshes[0].primitives[0];
    EXPECT_EQ(p.positions().values, kQuadPositions);
    ASSERT_NE(p.find(Attribute::Normal), nullptr);
    EXPECT_EQ(p.find(Attribute::Normal)->values, kQuadNormals);
    ASSERT_NE(p.find(Attribute::Texcoord, 0), nullptr);
    EXPECT_EQ(p.find(Attribute::Texcoord, 0)->values, kQuadUvs);
    EXPECT_EQ(p.indices, kQuadIndices);
  }
}

// The images of a file decode together on the machine's cores (image/image_decode.h): each one to the
// pixels it was encoded from, and a truncated one among them reported as itself, the others unharmed.
TEST(ImageDecode, ImagesDecodedTogetherEachAsAlone) {
  std::vector<EncodedImage> images;
  std::vector<Image> sources;
  for (int i = 0; i < 7; ++i) {
    Image source(5 + i, 3 + 2 * i);
    for (std::size_t b = 0; b < source.rgba.size(); ++b)
      source.rgba[b] = static_cast<std::uint8_t>((b * 37 + static_cast<std::size_t>(11 * i)) & 255);
    const std::string png = encodePng(source);
    EncodedImage encoded;
    encoded.bytes.assign(png.begin(), png.end());
    ASSERT_EQ(readImageHeader(encoded.bytes.data(), encoded.bytes.size(), encoded.header), "");
    images.push_back(std::move(encoded));
    sources.push_back(std::move(source));
  }
  images[3].bytes.resize(images[3].bytes.size() / 2);
  std::vector<DecodedImage> decoded;
  std::vector<std::string> problems;
  decodeImages(images, decoded, problems);
  ASSERT_EQ(decoded.size(), images.size());
  ASSERT_EQ(problems.size(), images.size());
  EXPECT_FALSE(problems[3].empty());
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (i == 3) continue;
    EXPECT_EQ(problems[i], "") << i;
    EXPECT_EQ(decoded[i].width, sources[i].width) << i;
    EXPECT_EQ(decoded[i].height, sources[i].height) << i;
    EXPECT_EQ(decoded[i].pixels, sources[i].rgba) << i;  // a mix-up between images would differ
  }
}

// Generated tangents follow glTF's normal-texture convention: u runs along the tangent and the
// bitangent (normal x tangent x w) up the image, towards -v. A quad facing +Z whose u grows with x and
// v with -y (an upright image) gets w = +1; its mirror image in v gets w = -1.
TEST(Tangents, GeneratedBitangentPointsUpTheImage) {
  for (const float vSign : {1.0f, -1.0f}) {
    SCOPED_TRACE(vSign);
    Primitive p;
    p.streams.push_back({Attribute::Position, 0, 3, ComponentType::Float, false, {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}});
    p.streams.push_back({Attribute::Normal, 0, 3, ComponentType::Float, false, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}});
    const float v0 = 0.5f + 0.5f * vSign, v1 = 0.5f - 0.5f * vSign;
    p.streams.push_back({Attribute::Texcoord, 0, 2, ComponentType::Float, false, {0, v0, 1, v0, 1, v1, 0, v1}});
    p.indices = {0, 1, 2, 0, 2, 3};
    generateTangents(p, 0);
    const VertexStream* t = p.find(Attribute::Tangent);
    ASSERT_NE(t, nullptr);
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(t->at(i), glm::vec4(1, 0, 0, vSign));
  }
}

// Without uvs (a material that still reads the frame): +X made perpendicular to each normal, w = +1; +Y
// where the normal lies along X.
TEST(Tangents, AxisTangentsFromTheNormalsAlone) {
  Primitive p;
  const float s = std::sqrt(0.5f);
  p.streams.push_back({Attribute::Position, 0, 3, ComponentType::Float, false, {0, 0, 0, 1, 0, 0, 0, 1, 0}});
  p.streams.push_back({Attribute::Normal, 0, 3, ComponentType::Float, false, {0, 0, 1, s, 0, s, 1, 0, 0}});
  generateAxisTangents(p);
  const VertexStream* t = p.find(Attribute::Tangent);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->at(0), glm::vec4(1, 0, 0, 1));
  const glm::vec4 tilted = t->at(1);
  EXPECT_NEAR(tilted.x, s, 1e-6f);
  EXPECT_NEAR(tilted.z, -s, 1e-6f);
  EXPECT_EQ(t->at(2), glm::vec4(0, 1, 0, 1));
}

// The loader generates tangents for an anisotropic material (from the normals alone here: the triangle
// has no uvs) and none for a plain one.
TEST(Tangents, AnisotropicMaterialsGetAFrame) {
  const std::string plain = writeTinyGltf("tangents_plain", kTriangle, {}, 4, R"({"mesh":0})");
  std::ifstream in(plain);
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto withMaterial = [&](const std::string& name, const std::string& material) {
    std::string text = json;
    text.replace(text.find(R"("mode":4)"), 8, R"("mode":4,"material":0)");
    text.insert(text.size() - 1, R"(,"materials":[)" + material + "]");
    const std::string path = kOutput + "/" + name + ".gltf";
    std::ofstream(path) << text;
    return loadGltf(path).scene;
  };
  EXPECT_EQ(loadGltf(plain).scene.meshes[0].primitives[0].find(Attribute::Tangent), nullptr);
  const Scene anisotropic =
      withMaterial("tangents_anisotropic", R"({"extensions":{"KHR_materials_anisotropy":{"anisotropyStrength":1}}})");
  const VertexStream* t = anisotropic.meshes[0].primitives[0].find(Attribute::Tangent);
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->at(0), glm::vec4(1, 0, 0, 1));  // the flat normal is +Z
}

// KHR_materials_diffuse_transmission as its text gives it: the factors (defaults 0 and white), the factor
// texture linear and the colour texture sRGB; excluded with unlit (drawn without it, with a warning);
// a factor out of [0, 1] refused at its place.
TEST(Materials, DiffuseTransmissionIsReadAsItsTextDefines) {
  const std::string plain = writeTinyGltf("diffuse_transmission_plain", kTriangle, {}, 4, R"({"mesh":0})");
  std::ifstream in(plain);
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto withMaterial = [&](const std::string& name, const std::string& material) {
    std::string text = json;
    text.replace(text.find(R"("mode":4)"), 8, R"("mode":4,"material":0)");
    text.insert(text.size() - 1, R"(,"materials":[)" + material + R"(],"textures":[{},{}])");
    std::string path = kOutput + "/" + name + ".gltf";
    std::ofstream(path) << text;
    return path;
  };
  const Scene defaults = loadGltf(withMaterial("diffuse_transmission_defaults",
                                               R"({"extensions":{"KHR_materials_diffuse_transmission":{}}})"))
                             .scene;
  ASSERT_TRUE(defaults.materials[0].diffuseTransmission);
  EXPECT_EQ(defaults.materials[0].diffuseTransmission->factor, 0.0f);
  EXPECT_EQ(defaults.materials[0].diffuseTransmission->colorFactor, glm::vec3(1.0f));
  EXPECT_TRUE(defaults.materials[0].has(MaterialFeature::DiffuseTransmission));

  const Scene given = loadGltf(withMaterial("diffuse_transmission_given", R"({"extensions":{
      "KHR_materials_diffuse_transmission":{"diffuseTransmissionFactor":0.25,"diffuseTransmissionTexture":{"index":0},
      "diffuseTransmissionColorFactor":[1,0.9,0.85],"diffuseTransmissionColorTexture":{"index":1,"texCoord":1}}}})"))
                          .scene;
  const DiffuseTransmission& d = *given.materials[0].diffuseTransmission;
  EXPECT_EQ(d.factor, 0.25f);
  EXPECT_EQ(d.colorFactor, glm::vec3(1.0f, 0.9f, 0.85f));
  EXPECT_EQ(d.texture.texture, 0);
  EXPECT_EQ(d.texture.colorSpace, ColorSpace::Linear);
  EXPECT_EQ(d.colorTexture.texture, 1);
  EXPECT_EQ(d.colorTexture.texCoord, 1);
  EXPECT_EQ(d.colorTexture.colorSpace, ColorSpace::Srgb);
  EXPECT_EQ(given.materials[0].slots()[static_cast<std::size_t>(TextureSlot::DiffuseTransmissionColor)],
            &d.colorTexture);

  const LoadedScene unlit = loadGltf(withMaterial(
      "diffuse_transmission_unlit",
      R"({"extensions":{"KHR_materials_unlit":{},"KHR_materials_diffuse_transmission":{"diffuseTransmissionFactor":1}}})"));
  EXPECT_FALSE(unlit.scene.materials[0].diffuseTransmission);
  EXPECT_TRUE(std::any_of(unlit.warnings.begin(), unlit.warnings.end(), [](const std::string& w) {
    return w.find("must not be used with KHR_materials_unlit") != std::string::npos;
  }));

  // Outside its schema, but the validator does not read this extension: the file is valid, drawn
  // without the diffuse transmission, with a warning naming the value.
  const LoadedScene outOfRange = loadGltf(
      withMaterial("diffuse_transmission_range",
                   R"({"extensions":{"KHR_materials_diffuse_transmission":{"diffuseTransmissionFactor":1.5}}})"));
  EXPECT_FALSE(outOfRange.scene.materials[0].diffuseTransmission);
  EXPECT_TRUE(std::any_of(outOfRange.warnings.begin(), outOfRange.warnings.end(), [](const std::string& w) {
    return w.find(
               "materials[0].extensions.KHR_materials_diffuse_transmission.diffuseTransmissionFactor: value 1.5 "
               "is out of range: must be from 0 to 1 (VALUE_NOT_IN_RANGE); drawn without") != std::string::npos;
  }));
  // A value its textureInfo's schema refuses is one too: drawn without, as the warning says, although
  // the builder never reads that value.
  const LoadedScene badTexture = loadGltf(withMaterial("diffuse_transmission_texture_range", R"({"extensions":{
      "KHR_materials_diffuse_transmission":{"diffuseTransmissionTexture":{"index":0,"strength":5}}}})"));
  EXPECT_FALSE(badTexture.scene.materials[0].diffuseTransmission);
  EXPECT_TRUE(std::any_of(badTexture.warnings.begin(), badTexture.warnings.end(), [](const std::string& w) {
    return w.find("diffuseTransmissionTexture.strength: value 5 is out of range (VALUE_NOT_IN_RANGE); drawn without") !=
           std::string::npos;
  }));
}
