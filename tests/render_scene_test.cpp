// The renderer on hand-built scenes (no loader), on OSMesa: texture colour spaces, texture coordinate
// sets and transforms, alpha modes and the blending order, double-sided faces, points and lines, the
// tone maps and exposure, emissive strength, unlit, the file's lights against the default ones, the
// image-based light, skinning, morph targets and the file's cameras. Each test states the value the
// specification gives and, where a wrong implementation could pass by accident, shows the check fails
// on a deliberately wrong input. The images are written to QUATVIEW_TEST_OUTPUT_DIR for looking at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "host/offscreen_host.h"
#include "ibl/environment.h"
#include "image/png.h"
#include "render/draft_mesh.h"
#include "render/renderer.h"
#include "render/view_camera.h"
#include "test_backend.h"

using namespace quatview;

namespace {

constexpr int kSize = 64;

struct Offscreen {
  static Offscreen& get() {
    static Offscreen instance;
    return instance;
  }
  std::unique_ptr<OffscreenHost> host = test::createTestHost();
  std::unique_ptr<Renderer> renderer = std::make_unique<Renderer>(host->loader());
};

// Renders `scene` (kept alive by the caller) and writes the picture as NAME.png for looking at.
Image render(const Scene& scene, const ViewSettings& view, const std::string& name, int size = kSize) {
  Renderer& r = *Offscreen::get().renderer;
  r.setScene(scene);
  r.render(view, size, size);
  Image image = r.readPixels();
  writePng(std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/render_scene." + name + ".png", image);
  return image;
}

glm::ivec4 pixel(const Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}
glm::ivec4 centre(const Image& image) { return pixel(image, image.width / 2, image.height / 2); }

// The 8-bit sRGB code of a linear value (IEC 61966-2-1), rounded.
int srgb(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  const double encoded = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return static_cast<int>(std::lround(encoded * 255));
}

VertexStream stream(Attribute attribute, int components, std::vector<float> values, int set = 0) {
  VertexStream s;
  s.attribute = attribute;
  s.set = set;
  s.components = components;
  s.values = std::move(values);
  return s;
}

// A square of half-size `half` in the plane z, facing +Z, uv (0,0) at the top left.
Primitive square(float half = 1.0f, float z = 0.0f) {
  Primitive p;
  p.streams.push_back(stream(Attribute::Position, 3, {-half, -half, z, half, -half, z, half, half, z, -half, half, z}));
  p.streams.push_back(stream(Attribute::Normal, 3, {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}));
  p.streams.push_back(stream(Attribute::Texcoord, 2, {0, 1, 1, 1, 1, 0, 0, 0}));
  p.streams.push_back(stream(Attribute::Tangent, 4, {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}));
  p.indices = {0, 1, 2, 0, 2, 3};
  p.sourceVertexCount = 4;
  return p;
}

// A unit sphere: rings x segments quads, unit normals, uv and tangents along +u.
Primitive sphere(int rings = 24, int segments = 48) {
  std::vector<float> positions, normals, uvs, tangents;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const float v = static_cast<float>(r) / static_cast<float>(rings);
      const float u = static_cast<float>(s) / static_cast<float>(segments);
      const float theta = v * 3.14159265f, phi = u * 2 * 3.14159265f;
      const glm::vec3 n(std::sin(theta) * std::sin(phi), std::cos(theta), std::sin(theta) * std::cos(phi));
      positions.insert(positions.end(), {n.x, n.y, n.z});
      normals.insert(normals.end(), {n.x, n.y, n.z});
      uvs.insert(uvs.end(), {u, v});
      tangents.insert(tangents.end(), {std::cos(phi), 0, -std::sin(phi), 1});
    }
  Primitive p;
  p.streams.push_back(stream(Attribute::Position, 3, positions));
  p.streams.push_back(stream(Attribute::Normal, 3, normals));
  p.streams.push_back(stream(Attribute::Texcoord, 2, uvs));
  p.streams.push_back(stream(Attribute::Tangent, 4, tangents));
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const auto a = static_cast<std::uint32_t>(r * (segments + 1) + s);
      const auto b = a + static_cast<std::uint32_t>(segments + 1);
      p.indices.insert(p.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  p.sourceVertexCount = p.vertexCount();
  return p;
}

// A scene of `nodes` (roots: those without a parent), meshes and materials, framed at its rest pose
// as the loader frames one: the box of every drawn vertex and the sphere through its corners.
Scene sceneOf(std::vector<Mesh> meshes, std::vector<Node> nodes, std::vector<Material> materials = {}) {
  Scene scene;
  scene.meshes = std::move(meshes);
  scene.nodes = std::move(nodes);
  scene.materials = std::move(materials);
  for (std::size_t n = 0; n < scene.nodes.size(); ++n)
    for (int c : scene.nodes[n].children) scene.nodes[static_cast<std::size_t>(c)].parent = static_cast<int>(n);
  std::vector<int> stack;
  for (std::size_t n = scene.nodes.size(); n-- > 0;)
    if (scene.nodes[n].parent < 0) {
      scene.roots.insert(scene.roots.begin(), static_cast<int>(n));
      stack.push_back(static_cast<int>(n));
    }
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    scene.traversal.push_back(n);
    const Node& node = scene.nodes[static_cast<std::size_t>(n)];
    if (node.mesh >= 0) scene.drawnNodes.push_back(n);
    for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back(*c);
  }
  const Pose pose = restPose(scene);
  for (int n : scene.drawnNodes)
    for (const Primitive& p :
         scene.meshes[static_cast<std::size_t>(scene.nodes[static_cast<std::size_t>(n)].mesh)].primitives)
      for (std::size_t v = 0; v < p.vertexCount(); ++v)
        scene.framing.bounds.extend(
            glm::vec3(pose.world[static_cast<std::size_t>(n)] * glm::vec4(glm::vec3(p.positions().at(v)), 1)));
  scene.framing.sphere.center = (scene.framing.bounds.min + scene.framing.bounds.max) * 0.5f;
  scene.framing.sphere.radius = glm::length(scene.framing.bounds.max - scene.framing.bounds.min) * 0.5f;
  return scene;
}

// One node drawing one primitive with one material.
Scene single(Primitive primitive, Material material) {
  primitive.material = 0;
  Mesh mesh;
  mesh.primitives.push_back(std::move(primitive));
  Node node;
  node.mesh = 0;
  return sceneOf({mesh}, {node}, {std::move(material)});
}

ViewSettings orthoView(Shading shading = Shading::Lit, ToneMap toneMap = ToneMap::None) {
  ViewSettings view;
  view.projection = Projection::Orthographic;
  view.background = glm::vec3(0.0f);
  view.shading = shading;
  view.toneMap = toneMap;
  return view;
}

Material unlitMaterial(glm::vec4 color) {
  Material m;
  m.unlit = true;
  m.baseColorFactor = color;
  return m;
}

Texture solidTexture(std::vector<std::uint8_t> rgba, int width, int height) {
  Texture t;
  t.width = width;
  t.height = height;
  t.rgba = std::move(rgba);
  t.sampler.magFilter = Filter::Nearest;
  t.sampler.minFilter = Filter::Nearest;
  t.sampler.mipFilter = std::nullopt;
  return t;
}

}  // namespace

// ---- Materials -------------------------------------------------------------------------------------

// Base colour textures are sRGB (decoded before use), metallic-roughness textures linear (glTF 3.9.2).
// The debug views show the decoded base colour sRGB-encoded again (so 128 stays 128) and roughness as
// its linear value (128 stays 128): a roughness texture wrongly decoded as sRGB shows 55.
TEST(RenderMaterials, EachSlotReadsItsOwnColourSpace) {
  for (const bool wrongSpace : {false, true}) {
    Material m;
    m.baseColorTexture.texture = 0;
    m.baseColorTexture.colorSpace = ColorSpace::Srgb;
    m.metallicRoughnessTexture.texture = 0;
    m.metallicRoughnessTexture.colorSpace = wrongSpace ? ColorSpace::Srgb : ColorSpace::Linear;
    Scene scene = single(square(), m);
    scene.textures.push_back(solidTexture({128, 128, 128, 255}, 1, 1));
    const std::string suffix = wrongSpace ? ".wrong" : "";
    const glm::ivec4 base = centre(render(scene, orthoView(Shading::BaseColor), "base_color" + suffix));
    EXPECT_NEAR(base.r, 128, 1);
    const glm::ivec4 roughness = centre(render(scene, orthoView(Shading::Roughness), "roughness" + suffix));
    if (wrongSpace)
      EXPECT_NEAR(roughness.g, 55, 1);  // sRGB-decoded 128, the mistake this test catches
    else
      EXPECT_NEAR(roughness.g, 128, 1);
  }
}

// Each slot uses its own TEXCOORD set and KHR_texture_transform: a texture red on its left half and
// green on its right, sampled at u = 0.25 (set 0), at u = 0.75 (set 1), and at 0.25 + offset 0.5.
TEST(RenderMaterials, TexcoordSetsAndTransforms) {
  const auto colourAt = [](int set, glm::vec2 offset, const std::string& name) {
    Primitive p = square();
    p.streams.push_back(stream(Attribute::Texcoord, 2, {0.75f, 0.5f, 0.75f, 0.5f, 0.75f, 0.5f, 0.75f, 0.5f}, 1));
    p.find(Attribute::Texcoord, 0)->values = {0.25f, 0.5f, 0.25f, 0.5f, 0.25f, 0.5f, 0.25f, 0.5f};
    Material m = unlitMaterial(glm::vec4(1.0f));
    m.baseColorTexture.texture = 0;
    m.baseColorTexture.colorSpace = ColorSpace::Srgb;
    m.baseColorTexture.texCoord = set;
    m.baseColorTexture.transform.offset = offset;
    Scene scene = single(p, m);
    scene.textures.push_back(solidTexture({255, 0, 0, 255, 0, 255, 0, 255}, 2, 1));
    return centre(render(scene, orthoView(Shading::BaseColor), name));
  };
  EXPECT_EQ(colourAt(0, glm::vec2(0.0f), "texcoord0"), glm::ivec4(255, 0, 0, 255));
  EXPECT_EQ(colourAt(1, glm::vec2(0.0f), "texcoord1"), glm::ivec4(0, 255, 0, 255));
  EXPECT_EQ(colourAt(0, glm::vec2(0.5f, 0.0f), "texcoord0_offset"), glm::ivec4(0, 255, 0, 255));
}

// MASK: fragments under the cutoff are discarded (the background shows), the others opaque.
TEST(RenderMaterials, MaskDiscardsUnderTheCutoff) {
  for (const float alpha : {0.4f, 0.6f}) {
    Material m = unlitMaterial(glm::vec4(1.0f, 1.0f, 1.0f, alpha));
    m.alphaMode = AlphaMode::Mask;
    m.alphaCutoff = 0.5f;
    const glm::ivec4 c = centre(render(single(square(), m), orthoView(), "mask_" + std::to_string(alpha)));
    EXPECT_EQ(c, alpha < 0.5f ? glm::ivec4(0, 0, 0, 255) : glm::ivec4(255, 255, 255, 255));
  }
}

// BLEND composites back to front whatever the file's order: a red square (alpha 0.5) in front of a blue
// one (alpha 0.5) over black gives red/2 + (blue/2)/2 = (128, 0, 64); drawn in the wrong order it would
// be (64, 0, 128).
TEST(RenderMaterials, BlendedPrimitivesAreSortedBackToFront) {
  for (const bool nearFirst : {false, true}) {
    Material red = unlitMaterial(glm::vec4(1, 0, 0, 0.5f)), blue = unlitMaterial(glm::vec4(0, 0, 1, 0.5f));
    red.alphaMode = blue.alphaMode = AlphaMode::Blend;
    Primitive nearSquare = square(1.0f, 0.5f), farSquare = square(1.0f, -0.5f);
    nearSquare.material = nearFirst ? 0 : 1;
    farSquare.material = nearFirst ? 1 : 0;
    Mesh mesh;
    mesh.primitives =
        nearFirst ? std::vector<Primitive>{nearSquare, farSquare} : std::vector<Primitive>{farSquare, nearSquare};
    Node node;
    node.mesh = 0;
    const Scene scene =
        sceneOf({mesh}, {node}, nearFirst ? std::vector<Material>{red, blue} : std::vector<Material>{blue, red});
    const glm::ivec4 c = centre(render(scene, orthoView(), nearFirst ? "blend_near_first" : "blend_far_first"));
    EXPECT_NEAR(c.r, 128, 1);
    EXPECT_EQ(c.g, 0);
    EXPECT_NEAR(c.b, 64, 1);
  }
}

// A double-sided square seen from behind is drawn with its normal flipped towards the viewer (glTF
// 3.9.5); single-sided, its back is culled.
TEST(RenderMaterials, DoubleSidedBackFacesFlipTheirNormal) {
  Node turned;
  turned.mesh = 0;
  std::get<TRS>(turned.rest).rotation = glm::angleAxis(3.14159265f, glm::vec3(0, 1, 0));  // the square faces -Z
  for (const bool doubleSided : {true, false}) {
    Material m;
    m.doubleSided = doubleSided;
    Primitive p = square();
    p.material = 0;
    Mesh mesh;
    mesh.primitives.push_back(p);
    const Scene scene = sceneOf({mesh}, {turned}, {m});
    const glm::ivec4 c =
        centre(render(scene, orthoView(Shading::ShadingNormal), doubleSided ? "double_sided" : "single_sided"));
    if (doubleSided)
      EXPECT_EQ(c, glm::ivec4(128, 128, 255, 255));  // n = +Z, towards the viewer
    else
      EXPECT_EQ(c, glm::ivec4(0, 0, 0, 255));
  }
}

// The tone maps and exposure on an unlit colour of 0.25 (KHR_materials_unlit: the base colour is the
// radiance): none gives sRGB(0.25 * 2^EV); Khronos PBR Neutral leaves values under its compression start
// less the 0.04 offset (0.5 -> 0.46).
TEST(RenderMaterials, ExposureAndToneMaps) {
  const Scene scene = single(square(), unlitMaterial(glm::vec4(0.25f, 0.25f, 0.25f, 1)));
  ViewSettings view = orthoView();
  EXPECT_NEAR(centre(render(scene, view, "tonemap_none")).r, srgb(0.25), 1);
  view.exposure = 1.0f;
  EXPECT_NEAR(centre(render(scene, view, "tonemap_none_ev1")).r, srgb(0.5), 1);
  view.toneMap = ToneMap::PbrNeutral;
  EXPECT_NEAR(centre(render(scene, view, "tonemap_neutral_ev1")).r, srgb(0.46), 1);
  view.exposure = 4.0f;  // 4.0: compressed below 1, never clipped
  const int compressed = centre(render(scene, view, "tonemap_neutral_ev4")).r;
  EXPECT_LT(compressed, 255);
  EXPECT_GT(compressed, srgb(0.9));
  view.toneMap = ToneMap::Aces;
  EXPECT_LT(centre(render(scene, view, "tonemap_aces_ev4")).r, 255);
}

// Emissive = factor x texture x KHR_materials_emissive_strength, added to the reflected light: on a
// black surface that reflects nothing (KHR_materials_specular factor 0 turns the dielectric specular
// off) the pixel is exactly the emission.
TEST(RenderMaterials, EmissiveStrength) {
  Material m;
  m.baseColorFactor = glm::vec4(0, 0, 0, 1);
  m.metallicFactor = 0.0f;
  m.specularFactor = 0.0f;
  m.emissiveFactor = glm::vec3(0.1f, 0.2f, 0.05f);
  m.emissiveStrength = 4.0f;
  const glm::ivec4 c = centre(render(single(sphere(), m), orthoView(), "emissive_strength"));
  EXPECT_NEAR(c.r, srgb(0.4), 1);
  EXPECT_NEAR(c.g, srgb(0.8), 1);
  EXPECT_NEAR(c.b, srgb(0.2), 1);
}

// Points and lines are 1 pixel; without NORMAL they show base colour + emissive, unlit (glTF 3.9.7).
// Framed on the unit sphere, a pixel is 2.1 / 64 scene units (kFramingMargin 1.05): the points and the
// line sit on pixel centres, so each covers whole pixels.
TEST(RenderMaterials, PointsAndLinesWithoutNormalsAreUnlit) {
  Material m;
  m.baseColorFactor = glm::vec4(0.5f, 0.5f, 0.5f, 1);
  m.emissiveFactor = glm::vec3(0.25f, 0, 0);
  const float step = 2.1f / kSize, rowCentre = step / 2;
  Primitive line;
  line.mode = PrimitiveMode::LineStrip;
  line.streams.push_back(stream(Attribute::Position, 3, {-0.8f, rowCentre, 0, 0, rowCentre, 0, 0.8f, rowCentre, 0}));
  Primitive points;
  points.mode = PrimitiveMode::Points;
  const float x = 15.5f * step;
  points.streams.push_back(stream(Attribute::Position, 3, {-x, rowCentre, 0, x, rowCentre, 0, x, -x, 0}));
  const glm::ivec4 expected(srgb(0.75), srgb(0.5), srgb(0.5), 255);
  for (const auto& [primitive, name] : {std::pair{line, "line_strip"}, std::pair{points, "points"}}) {
    Scene scene = single(primitive, m);
    scene.framing.bounds = Bounds{glm::vec3(-1), glm::vec3(1)};
    scene.framing.sphere = BoundingSphere{glm::vec3(0), 1.0f};
    const Image image = render(scene, orthoView(), name);
    int covered = 0, touched = 0;
    for (int py = 0; py < image.height; ++py)
      for (int px = 0; px < image.width; ++px) {
        if (pixel(image, px, py) == expected) ++covered;
        if (pixel(image, px, py) != glm::ivec4(0, 0, 0, 255)) ++touched;
      }
    if (std::string(name) == "points") {
      EXPECT_EQ(covered, 3);
      EXPECT_EQ(touched, 3);
    } else {
      EXPECT_NEAR(covered, 1.6 / step, 1.5);  // 1.6 scene units long
      EXPECT_LE(touched, covered + 2);        // one pixel wide: only its two end pixels partly covered
    }
  }
}

// ---- Lights ----------------------------------------------------------------------------------------

namespace {

// A grey dielectric sphere; with `light` >= 0 a directional light on a node turned so it shines
// along -X (onto the sphere's +X side).
Scene litSphere(bool withLight) {
  Material m;
  m.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1);
  m.metallicFactor = 0.0f;
  m.roughnessFactor = 0.5f;
  Primitive p = sphere();
  p.material = 0;
  Mesh mesh;
  mesh.primitives.push_back(p);
  Node body;
  body.mesh = 0;
  std::vector<Node> nodes = {body};
  Scene scene;
  if (withLight) {
    Node lamp;
    lamp.light = 0;
    std::get<TRS>(lamp.rest).rotation = glm::angleAxis(3.14159265f / 2, glm::vec3(0, 1, 0));  // -Z to -X
    std::get<TRS>(lamp.rest).translation = glm::vec3(5, 0, 0);
    nodes.push_back(lamp);
  }
  scene = sceneOf({mesh}, nodes, {m});
  if (withLight) {
    Light light;
    light.intensity = 3.0f;
    scene.lights.push_back(light);
    scene.framing = sceneOf({mesh}, {body}, {m}).framing;  // framed on the sphere
  }
  return scene;
}

int brightness(const Image& image, int x, int y) { return pixel(image, x, y).r; }

}  // namespace

// The file's lights belong to the scene: turning the model turns its light with it. The default lights
// stay with the camera: a turned sphere looks the same.
TEST(RenderLights, FileLightsTurnWithTheModelDefaultLightsStay) {
  const Scene lit = litSphere(true);
  ViewSettings view = orthoView(Shading::Lit, ToneMap::PbrNeutral);
  const Image front = render(lit, view, "file_light");
  const int left = kSize / 2 - kSize / 4, right = kSize / 2 + kSize / 4, mid = kSize / 2;
  EXPECT_GT(brightness(front, right, mid), 100);  // +X side lit
  EXPECT_EQ(brightness(front, left, mid), 0);     // -X side: no light, no environment
  view.orientation = glm::angleAxis(3.14159265f, glm::vec3(0, 1, 0));
  const Image turned = render(lit, view, "file_light_turned");
  EXPECT_EQ(brightness(turned, right, mid), 0);
  EXPECT_GT(brightness(turned, left, mid), 100);

  const Scene plain = litSphere(false);
  const Image still = render(plain, orthoView(Shading::Lit, ToneMap::PbrNeutral), "default_lights");
  ViewSettings turnedView = orthoView(Shading::Lit, ToneMap::PbrNeutral);
  turnedView.orientation = glm::angleAxis(3.14159265f, glm::vec3(0, 1, 0));
  const Image stillTurned = render(plain, turnedView, "default_lights_turned");
  for (const auto& [x, y] : {std::pair{left, mid}, std::pair{right, mid}, std::pair{mid, mid - kSize / 5}})
    EXPECT_NEAR(brightness(still, x, y), brightness(stillTurned, x, y), 2) << x << "," << y;
  EXPECT_GT(brightness(still, left, mid - kSize / 8), 60);  // the key light: upper left
}

// A point light's range ends its light (KHR_lights_punctual): at 4 from the sphere's surface, a range
// of 3 leaves the sphere black and a range of 8 lights it.
TEST(RenderLights, PointLightRange) {
  for (const float range : {3.0f, 8.0f}) {
    Scene scene = litSphere(true);
    scene.lights[0].type = LightType::Point;
    scene.lights[0].intensity = 40.0f;
    scene.lights[0].range = range;
    const Image image = render(scene, orthoView(Shading::Lit, ToneMap::PbrNeutral),
                               "point_range_" + std::to_string(static_cast<int>(range)));
    const int lit = brightness(image, kSize / 2 + kSize / 4, kSize / 2);
    if (range < 4)
      EXPECT_EQ(lit, 0);
    else
      EXPECT_GT(lit, 40);
  }
}

// ---- Image-based light -----------------------------------------------------------------------------

namespace {

// A constant environment of radiance `radiance`: every level of every face, and E(n)/pi = radiance, a
// single SH coefficient (Y00 = 0.282095).
std::shared_ptr<PrefilteredEnvironment> uniformEnvironment(float radiance) {
  auto environment = std::make_shared<PrefilteredEnvironment>();
  environment->size = 8;
  for (int size = 8; size >= 1; size /= 2)
    environment->levels.emplace_back(static_cast<std::size_t>(6 * size * size * 3), radiance);
  environment->irradiance[0] = glm::vec3(radiance / 0.282095f);
  return environment;
}

Image renderLit(const Scene& scene, std::shared_ptr<const PrefilteredEnvironment> environment, const ViewSettings& view,
                const std::string& name) {
  Renderer& r = *Offscreen::get().renderer;
  r.setEnvironment(std::move(environment));
  Image image = render(scene, view, name);
  r.setEnvironment(nullptr);
  return image;
}

Material plainMaterial(float metallic, float roughness) {
  Material m;
  m.metallicFactor = metallic;
  m.roughnessFactor = roughness;
  return m;
}

}  // namespace

// The white furnace: under a uniform environment a white surface reflects exactly the environment, for
// a dielectric (diffuse and specular mixed by the Fresnel term, both the environment's value) and for a
// metal (the split-sum Fresnel with multiple scattering sums to 1 for f0 = 1), at any roughness.
TEST(RenderEnvironment, WhiteFurnace) {
  for (const float metallic : {0.0f, 1.0f})
    for (const float roughness : {0.2f, 0.6f, 1.0f}) {
      const std::string name = "furnace_m" + std::to_string(static_cast<int>(metallic)) + "_r" +
                               std::to_string(static_cast<int>(roughness * 10));
      const Image image =
          renderLit(single(sphere(), plainMaterial(metallic, roughness)), uniformEnvironment(0.5f), orthoView(), name);
      for (const int offset : {0, kSize / 5}) {
        const int x = kSize / 2 + offset, y = kSize / 2, value = pixel(image, x, y).r;
        EXPECT_NEAR(value, srgb(0.5), 1) << name << " offset " << offset;
      }
    }
}

// Occlusion darkens the image-based light only: (1 + strength (ao - 1)) with ao the texture's red.
TEST(RenderEnvironment, OcclusionStrength) {
  for (const float strength : {1.0f, 0.5f}) {
    Material m = plainMaterial(0.0f, 1.0f);
    m.occlusionTexture.texture = 0;
    m.occlusionStrength = strength;
    Scene scene = single(square(), m);
    scene.textures.push_back(solidTexture({128, 255, 255, 255}, 1, 1));
    const double ao = 1.0 + strength * (128.0 / 255.0 - 1.0);
    const Image image =
        renderLit(scene, uniformEnvironment(0.5f), orthoView(), "occlusion_" + std::to_string(strength));
    EXPECT_NEAR(centre(image).r, srgb(0.5 * ao), 1);
  }
}

// The environment is fixed to the camera, so turning a mirror changes what it reflects: bright only on
// the +Y face, a mirror facing the viewer reflects +Z (black), tilted up by 45 degrees it reflects +Y.
TEST(RenderEnvironment, TurningTheModelChangesItsReflections) {
  auto environment = uniformEnvironment(0.0f);
  for (auto& level : environment->levels) {
    const std::size_t face = level.size() / 6;
    std::fill(level.begin() + static_cast<std::ptrdiff_t>(2 * face),
              level.begin() + static_cast<std::ptrdiff_t>(3 * face),
              1.0f);  // +Y
  }
  const Scene mirror = single(square(), plainMaterial(1.0f, 0.0f));
  ViewSettings view = orthoView();
  EXPECT_EQ(centre(renderLit(mirror, environment, view, "mirror_front")).r, 0);
  view.orientation = glm::angleAxis(-3.14159265f / 4, glm::vec3(1, 0, 0));  // normal turned up
  EXPECT_EQ(centre(renderLit(mirror, environment, view, "mirror_up")).r, 255);
  view.orientation = glm::angleAxis(3.14159265f / 4, glm::vec3(1, 0, 0));
  EXPECT_EQ(centre(renderLit(mirror, environment, view, "mirror_down")).r, 0);
}

// --background environment shows the environment behind the model, exposed and tone mapped like it.
TEST(RenderEnvironment, BackgroundShowsTheEnvironment) {
  ViewSettings view = orthoView();
  view.backgroundKind = BackgroundKind::Environment;
  const Image image = renderLit(single(sphere(), plainMaterial(0, 1)), uniformEnvironment(0.5f), view, "background");
  EXPECT_EQ(pixel(image, 1, 1), glm::ivec4(srgb(0.5), srgb(0.5), srgb(0.5), 255));
  view.backgroundKind = BackgroundKind::Color;
  EXPECT_EQ(
      pixel(renderLit(single(sphere(), plainMaterial(0, 1)), uniformEnvironment(0.5f), view, "background_color"), 1, 1),
      glm::ivec4(0, 0, 0, 255));
}

// ---- Skins, morph targets, cameras -----------------------------------------------------------------

namespace {

// A skinned sphere: joint 0 at rest, joint 1 turned 60 degrees about Z and moved; each vertex weighted
// from joint 0 at the bottom to joint 1 at the top (two weights, the rest 0). The mesh's own node is
// moved far away: the specification says a skinned mesh ignores its node's transform.
struct SkinnedCase {
  Scene skinned, expected;  // `expected`: the same vertices transformed on the CPU, drawn static
  Pose pose;                // the skinned scene's pose, joint matrices filled in by hand
};

SkinnedCase skinnedSphere(int jointCount) {
  SkinnedCase c;
  Primitive p = sphere(12, 24);
  const std::size_t vertices = p.vertexCount();
  std::vector<float> joints, weights;
  const float last = static_cast<float>(jointCount - 1);
  for (std::size_t v = 0; v < vertices; ++v) {
    const float top = std::clamp((p.positions().at(v).y + 1) / 2, 0.0f, 1.0f);
    joints.insert(joints.end(), {0, last, 0, 0});
    weights.insert(weights.end(), {1 - top, top, 0, 0});
  }
  p.streams.push_back(stream(Attribute::Joints, 4, joints));
  p.streams.push_back(stream(Attribute::Weights, 4, weights));
  p.material = 0;
  Mesh mesh;
  mesh.primitives.push_back(p);
  std::vector<Node> nodes(1);
  nodes[0].mesh = 0;
  nodes[0].skin = 0;
  std::get<TRS>(nodes[0].rest).translation = glm::vec3(50, 0, 0);  // ignored
  Skin skin;
  std::vector<glm::mat4> jointMatrices;
  for (int j = 0; j < jointCount; ++j) {
    Node joint;
    if (j == jointCount - 1) {
      std::get<TRS>(joint.rest).rotation = glm::angleAxis(1.0471976f, glm::vec3(0, 0, 1));
      std::get<TRS>(joint.rest).translation = glm::vec3(0.3f, 0.2f, 0);
    }
    nodes.push_back(joint);
    skin.joints.push_back(static_cast<int>(nodes.size()) - 1);
    skin.inverseBindMatrices.emplace_back(1.0f);
    jointMatrices.push_back(toMatrix(joint.rest));
  }
  Material m = plainMaterial(0.0f, 0.5f);
  c.skinned = sceneOf({mesh}, nodes, {m});
  c.skinned.skins.push_back(skin);
  c.pose = restPose(c.skinned);
  c.pose.joints = {jointMatrices};

  // The blend of the joint matrices on the CPU, for positions, normals (inverse transpose) and tangents.
  Primitive posed = p;
  posed.streams.resize(4);  // POSITION, NORMAL, TEXCOORD_0, TANGENT
  for (std::size_t v = 0; v < vertices; ++v) {
    const glm::mat4 blend = weights[4 * v] * jointMatrices[0] + weights[4 * v + 1] * jointMatrices.back();
    const glm::mat3 normalBlend = weights[4 * v] * glm::transpose(glm::inverse(glm::mat3(jointMatrices[0]))) +
                                  weights[4 * v + 1] * glm::transpose(glm::inverse(glm::mat3(jointMatrices.back())));
    const glm::vec3 position = blend * glm::vec4(glm::vec3(p.positions().at(v)), 1);
    const glm::vec3 normal = normalBlend * glm::vec3(p.find(Attribute::Normal)->at(v));
    const glm::vec3 tangent = glm::mat3(blend) * glm::vec3(p.find(Attribute::Tangent)->at(v));
    std::copy(&position.x, &position.x + 3, &posed.streams[0].values[3 * v]);
    std::copy(&normal.x, &normal.x + 3, &posed.streams[1].values[3 * v]);
    std::copy(&tangent.x, &tangent.x + 3, &posed.streams[3].values[4 * v]);
  }
  c.expected = single(posed, m);
  c.skinned.framing = c.expected.framing;  // both framed on the posed vertices
  return c;
}

// The largest difference of any channel of any pixel.
int maxDifference(const Image& a, const Image& b) {
  int largest = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) largest = std::max(largest, std::abs(a.rgba[i] - b.rgba[i]));
  return largest;
}

Image renderPosed(const Scene& scene, const Pose& pose, const ViewSettings& view, const std::string& name) {
  Renderer& r = *Offscreen::get().renderer;
  r.setScene(scene);
  r.setPose(pose);
  r.render(view, kSize, kSize);
  Image image = r.readPixels();
  writePng(std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/render_scene." + name + ".png", image);
  return image;
}

}  // namespace

// GPU skinning equals the same blend of joint matrices done on the CPU, lit and in the coordinates mode
// (the posed scene position), with 2 joints and with 300 (the joints are a buffer texture, not a small
// uniform array). The pose with identity joint matrices differs: the check sees skinning.
TEST(RenderAnimation, SkinningMatchesTheCpuBlend) {
  for (const int jointCount : {2, 300}) {
    const SkinnedCase c = skinnedSphere(jointCount);
    for (const Shading shading : {Shading::Lit, Shading::Coordinates, Shading::Normals}) {
      ViewSettings view = orthoView(shading, ToneMap::PbrNeutral);
      view.orientation = glm::angleAxis(0.5f, glm::normalize(glm::vec3(1, 1, 0)));
      const std::string name = "skin" + std::to_string(jointCount) + "_" + std::to_string(static_cast<int>(shading));
      const Image skinned = renderPosed(c.skinned, c.pose, view, name);
      const Image expected = render(c.expected, view, name + ".expected");
      EXPECT_LE(maxDifference(skinned, expected), 2) << name;
      Pose unposed = c.pose;
      for (glm::mat4& j : unposed.joints[0]) j = glm::mat4(1.0f);
      EXPECT_GT(maxDifference(renderPosed(c.skinned, unposed, view, name + ".unposed"), expected), 100) << name;
    }
  }
}

// Morph targets: position, normal and tangent deltas weighted by the pose, any number of targets (here
// 40, only the last weighted), equal to the deltas applied on the CPU.
TEST(RenderAnimation, MorphTargetsMatchTheCpuSum) {
  Primitive p = sphere(12, 24);
  const std::size_t vertices = p.vertexCount();
  p.targets.resize(40);
  MorphTarget& last = p.targets.back();
  for (std::size_t v = 0; v < vertices; ++v) {
    const glm::vec3 position(p.positions().at(v));
    last.position.emplace_back(0.5f * position.x, 0, 0);
    last.normal.emplace_back(0, 0.3f, 0);
  }
  const float weight = 0.6f;
  Primitive applied = p;
  applied.targets.clear();
  for (std::size_t v = 0; v < vertices; ++v)
    for (int k = 0; k < 3; ++k) {
      applied.streams[0].values[3 * v + static_cast<std::size_t>(k)] += weight * last.position[v][k];
      applied.streams[1].values[3 * v + static_cast<std::size_t>(k)] += weight * last.normal[v][k];
    }
  const Material m = plainMaterial(0.0f, 0.5f);
  Scene morphed = single(p, m);
  const Scene expected = single(applied, m);
  morphed.framing = expected.framing;
  morphed.meshes[0].weights.assign(40, 0.0f);
  Pose pose = restPose(morphed);
  pose.weights.assign(morphed.nodes.size(), {});
  pose.weights[0].assign(40, 0.0f);
  pose.weights[0][39] = weight;
  for (const Shading shading : {Shading::Lit, Shading::Coordinates}) {
    const ViewSettings view = orthoView(shading, ToneMap::PbrNeutral);
    const std::string name = "morph_" + std::to_string(static_cast<int>(shading));
    EXPECT_LE(maxDifference(renderPosed(morphed, pose, view, name), render(expected, view, name + ".expected")), 2);
    Pose rest = pose;
    rest.weights[0][39] = 0.0f;
    EXPECT_GT(
        maxDifference(renderPosed(morphed, rest, view, name + ".rest"), render(expected, view, name + ".expected")),
        100);
  }
}

// A file camera placed where the framing camera is (on +Z of the sphere centre at the fitted distance,
// 45 degrees vertical field of view) sees the same picture, and the orientation turns the model the same
// way seen from it.
TEST(RenderCameras, AFileCameraWhereTheFramingCameraIsSeesTheSame) {
  Scene scene = litSphere(false);
  scene.nodes[0].children = {};
  const Camera framing = frameSphere(scene.framing.sphere, kSize, kSize, Projection::Perspective);
  Node holder;
  holder.camera = 0;
  std::get<TRS>(holder.rest).translation = scene.framing.sphere.center + glm::vec3(0, 0, framing.distance);
  scene.nodes.push_back(holder);
  scene.roots.push_back(1);
  scene.traversal.push_back(1);
  SceneCamera camera;
  camera.yfov = kPerspectiveFovY;
  camera.znear = 0.01f;
  scene.cameras.push_back(camera);
  ViewSettings view = orthoView(Shading::Lit, ToneMap::PbrNeutral);
  view.projection = Projection::Perspective;
  view.orientation = glm::angleAxis(0.6f, glm::normalize(glm::vec3(0.2f, 1, 0.3f)));
  const Image framed = render(scene, view, "camera_framing");
  view.camera = 0;
  const Image through = render(scene, view, "camera_file");
  EXPECT_LE(maxDifference(framed, through), 1);
  std::get<TRS>(scene.nodes[1].rest).translation.x += 0.2f;  // moved: the check sees a different camera
  EXPECT_GT(maxDifference(framed, render(scene, view, "camera_file_moved")), 50);
}

// When the camera's aspect ratio differs from the image's, its field of view is fitted in by uniform
// scaling (glTF 3.10.3: no stretching): a 2:1 camera in a square image keeps its horizontal field and
// widens the vertical one to match.
TEST(RenderCameras, AspectRatioIsFittedWithoutStretching) {
  Scene scene = litSphere(false);
  Node holder;
  holder.camera = 0;
  scene.nodes.push_back(holder);
  scene.traversal.push_back(1);
  SceneCamera camera;
  camera.yfov = 0.5f;
  camera.aspectRatio = 2.0f;
  camera.znear = 0.1f;
  camera.zfar = 100.0f;
  scene.cameras.push_back(camera);
  ViewSettings view;
  view.camera = 0;
  const ViewCamera square = viewCamera(scene, restPose(scene), scene.framing, view, 64, 64);
  const float horizontal = 1 / (2 * std::tan(0.25f));  // x scale of the camera's own 2:1 projection
  EXPECT_NEAR(square.projection[0][0], horizontal, 1e-5);
  EXPECT_NEAR(square.projection[1][1], horizontal, 1e-5);  // square pixels
  const ViewCamera wide = viewCamera(scene, restPose(scene), scene.framing, view, 128, 64);
  EXPECT_NEAR(wide.projection[1][1], 1 / std::tan(0.25f), 1e-5);  // the same aspect: yfov as given
  EXPECT_NEAR(wide.projection[0][0], horizontal, 1e-5);
}

// ---- Drafts (the window while dragging) -------------------------------------------------------------

namespace {

// Pixels covered (alpha > 0) in one image, and in both of two.
struct Coverage {
  int first = 0, both = 0, either = 0;
  double iou() const { return either ? static_cast<double>(both) / either : 1.0; }
};
Coverage coverage(const Image& a, const Image& b) {
  Coverage c;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool inA = a.pixel(x, y)[3] > 0, inB = b.pixel(x, y)[3] > 0;
      c.first += inA;
      c.both += inA && inB;
      c.either += inA || inB;
    }
  return c;
}

// PSNR (dB) of the RGB of the pixels either image covers: what a draft loses where the model is.
double coveredPsnr(const Image& a, const Image& b) {
  double squared = 0;
  std::size_t samples = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      if (a.pixel(x, y)[3] == 0 && b.pixel(x, y)[3] == 0) continue;
      for (int c = 0; c < 3; ++c) {
        const double d = double(a.pixel(x, y)[c]) - double(b.pixel(x, y)[c]);
        squared += d * d;
      }
      samples += 3;
    }
  return samples == 0 || squared == 0 ? INFINITY : 20 * std::log10(255 / std::sqrt(squared / double(samples)));
}

// Pixels of a base-color view whose colour is `color`'s (within 8 levels): one part's share of a frame.
int pixelsOf(const Image& image, glm::ivec3 color) {
  int n = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::ivec4 p = pixel(image, x, y);
      n += p.a > 0 && std::abs(p.r - color.r) <= 8 && std::abs(p.g - color.g) <= 8 && std::abs(p.b - color.b) <= 8;
    }
  return n;
}

// A cooling-fin stack: `fins` thin discs (radius 1, `thickness` thick, 0.1 apart along y) of `segments`
// sides, their flat faces and rims each with their own vertices (the hard edge a glTF exporter splits).
Primitive finStack(int fins = 20, float thickness = 0.04f, int segments = 48) {
  std::vector<float> positions, normals;
  Primitive p;
  const auto vertex = [&](glm::vec3 at, glm::vec3 n) {
    positions.insert(positions.end(), {at.x, at.y, at.z});
    normals.insert(normals.end(), {n.x, n.y, n.z});
    return static_cast<std::uint32_t>(positions.size() / 3 - 1);
  };
  for (int f = 0; f < fins; ++f) {
    const float y0 = 0.1f * static_cast<float>(f) - 0.95f, y1 = y0 + thickness;
    for (const float y : {y0, y1}) {  // the two faces: a fan about the centre, facing out
      const glm::vec3 n(0, y == y1 ? 1 : -1, 0);
      const std::uint32_t centre = vertex({0, y, 0}, n);
      for (int s = 0; s <= segments; ++s) {
        const float a = 2 * 3.14159265f * static_cast<float>(s) / static_cast<float>(segments);
        vertex({std::cos(a), y, -std::sin(a)}, n);
      }
      for (int s = 0; s < segments; ++s) {
        const std::uint32_t a = centre + 1 + static_cast<std::uint32_t>(s);
        if (y == y1)
          p.indices.insert(p.indices.end(), {centre, a, a + 1});
        else
          p.indices.insert(p.indices.end(), {centre, a + 1, a});
      }
    }
    const auto rim = static_cast<std::uint32_t>(positions.size() / 3);
    for (int s = 0; s <= segments; ++s) {
      const float a = 2 * 3.14159265f * static_cast<float>(s) / static_cast<float>(segments);
      const glm::vec3 n(std::cos(a), 0, -std::sin(a));
      vertex({n.x, y0, n.z}, n);
      vertex({n.x, y1, n.z}, n);
    }
    for (int s = 0; s < segments; ++s) {
      const std::uint32_t a = rim + 2 * static_cast<std::uint32_t>(s);
      p.indices.insert(p.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
    }
  }
  p.streams.push_back(stream(Attribute::Position, 3, positions));
  p.streams.push_back(stream(Attribute::Normal, 3, normals));
  p.sourceVertexCount = p.vertexCount();
  return p;
}

// The triangles of `indices` that face against their vertices' normals (a flipped or folded draft).
std::size_t flippedTriangles(const Primitive& p, const std::vector<std::uint32_t>& indices) {
  const std::vector<float>& pos = p.positions().values;
  const std::vector<float>& nor = p.streams[1].values;
  std::size_t flipped = 0;
  const auto at = [](const std::vector<float>& v, std::uint32_t i) {
    const std::size_t k = std::size_t{i} * 3;
    return glm::vec3(v[k], v[k + 1], v[k + 2]);
  };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    const glm::vec3 face = glm::cross(at(pos, b) - at(pos, a), at(pos, c) - at(pos, a));
    // Not the poles' slivers (no area to shade, their winding rounding's).
    flipped += glm::length(face) > 1e-9f && glm::dot(face, at(nor, a) + at(nor, b) + at(nor, c)) < 0;
  }
  return flipped;
}

// The sphere beside a fin stack, each its own material (green, red) and node, above the draft budget.
Scene finnedScene(Primitive fins) {
  Primitive ball = sphere(160, 320);
  ball.material = 0;
  fins.material = 1;
  Mesh ballMesh, finMesh;
  ballMesh.primitives.push_back(std::move(ball));
  finMesh.primitives.push_back(std::move(fins));
  Node left, right;
  left.mesh = 0;
  std::get<TRS>(left.rest).translation = glm::vec3(-1.5f, 0, 0);
  right.mesh = 1;
  std::get<TRS>(right.rest).translation = glm::vec3(1.5f, 0, 0);
  Material green, red;
  green.baseColorFactor = glm::vec4(0, 1, 0, 1);
  red.baseColorFactor = glm::vec4(1, 0, 0, 1);
  return sceneOf({ballMesh, finMesh}, {left, right}, {green, red});
}

}  // namespace

// A draft of a scene above kDraftTriangleBudget draws coarser lists into the same vertices: at most
// the budget (and not a handful), the same silhouette within a few edge pixels, and the full frame
// after it is the full frame before it byte for byte (the draft's element buffer is not left bound).
// The silhouette check fails on a mesh missing half its triangles.
TEST(RenderDrafts, ABigMeshDrawsFewerTrianglesWithTheSameSilhouette) {
  Scene scene = single(sphere(160, 320), Material{});  // 102,400 triangles
  ASSERT_GT(scene.drawnTriangleCount(), kDraftTriangleBudget);
  Renderer& r = *Offscreen::get().renderer;
  const ViewSettings view = orthoView(Shading::Coordinates);
  const Image full = render(scene, view, "draft_full", 128);
  EXPECT_EQ(r.stats().trianglesDrawn, scene.drawnTriangleCount());
  r.render(view, 128, 128, FrameQuality::Draft);
  const std::size_t drafted = r.stats().trianglesDrawn;
  EXPECT_LE(drafted, kDraftTriangleBudget);
  EXPECT_GT(drafted, kDraftTriangleBudget / 4);
  const Image draft = r.readPixels();
  writePng(std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/render_scene.draft_coarse.png", draft);
  EXPECT_GT(coverage(full, draft).iou(), 0.97);
  r.render(view, 128, 128);
  EXPECT_EQ(r.readPixels().rgba, full.rgba);
  EXPECT_EQ(r.stats().trianglesDrawn, scene.drawnTriangleCount());

  Scene half = scene;
  std::vector<std::uint32_t>& indices = half.meshes[0].primitives[0].indices;
  indices.resize(indices.size() / 2);
  EXPECT_LT(coverage(full, render(half, view, "draft_half", 128)).iou(), 0.97);
}

// A draft keeps every part: a stack of ten fins 0.08 thick seen edge on (each 3 pixels of a 256-pixel
// frame) keeps at least 80% of its pixels in the draft (a vertex-clustering draft folds each fin's two
// faces into one and the stack vanishes edge on). The check fails on the stack with half its fins lost.
TEST(RenderDrafts, ADraftKeepsThinParts) {
  const Scene scene = finnedScene(finStack());
  ASSERT_GT(scene.drawnTriangleCount(), kDraftTriangleBudget);
  Renderer& r = *Offscreen::get().renderer;
  const ViewSettings view = orthoView(Shading::BaseColor);
  const glm::ivec3 red(255, 0, 0);
  const int full = pixelsOf(render(scene, view, "draft_fins_full", 512), red);
  r.render(view, 512, 512, FrameQuality::Draft);
  ASSERT_LT(r.stats().trianglesDrawn, scene.drawnTriangleCount());
  const Image draft = r.readPixels();
  writePng(std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/render_scene.draft_fins.png", draft);
  ASSERT_GT(full, 2000);
  EXPECT_GT(pixelsOf(draft, red), full * 8 / 10);

  Primitive halfTheFins = finStack();
  halfTheFins.indices.resize(halfTheFins.indices.size() / 2);
  const Scene lost = finnedScene(halfTheFins);
  render(lost, view, "draft_fins_lost_full", 512);
  r.render(view, 512, 512, FrameQuality::Draft);
  EXPECT_LT(pixelsOf(r.readPixels(), red), full * 8 / 10);
}

// A lit draft shades as the full frame does, up to its one sample and the drag-time shading: over the
// model's pixels its PSNR against the full frame at the same size stays above 30 dB; and none of a fin
// stack's draft triangles faces against its vertices' normals (a flipped or folded triangle shades
// dark). Both checks fail on a draft of the same mesh with its triangles turned over.
TEST(RenderDrafts, ALitDraftShadesAsTheFullFrame) {
  Material grey;
  grey.baseColorFactor = glm::vec4(0.8f, 0.8f, 0.8f, 1);
  grey.roughnessFactor = 0.5f;
  const Primitive ball = sphere(160, 320);
  const Scene scene = single(ball, grey);
  Renderer& r = *Offscreen::get().renderer;
  r.setEnvironment(studioEnvironment());  // the window's light
  struct Reset {
    Renderer& r;
    ~Reset() { r.setEnvironment(nullptr); }
  } reset{r};
  ViewSettings view = orthoView(Shading::Lit, ToneMap::PbrNeutral);
  view.orientation = glm::angleAxis(0.6f, glm::normalize(glm::vec3(1, 1, 0)));
  const Image full = render(scene, view, "draft_lit_full", 128);
  r.render(view, 128, 128, FrameQuality::Draft);
  const Image draft = r.readPixels();
  writePng(std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/render_scene.draft_lit.png", draft);
  EXPECT_GT(coveredPsnr(draft, full), 30.0);
  const Primitive fins = finStack();  // hard edges, fans, and its flat faces' borders with the rims
  const std::vector<std::uint32_t> coarse = draftIndices(fins.positions().values, fins.indices, 0.1);
  ASSERT_FALSE(coarse.empty());
  EXPECT_LT(coarse.size(), fins.indices.size() / 2);
  EXPECT_EQ(flippedTriangles(fins, fins.indices), 0u);
  EXPECT_EQ(flippedTriangles(fins, coarse), 0u);

  Primitive turned = ball;
  for (std::size_t t = 0; t < turned.indices.size(); t += 3) std::swap(turned.indices[t + 1], turned.indices[t + 2]);
  const Scene over = single(turned, grey);
  r.setScene(over);
  r.render(view, 128, 128, FrameQuality::Draft);
  EXPECT_LT(coveredPsnr(r.readPixels(), full), 30.0);
  Primitive finsOver = fins;
  for (std::size_t t = 0; t < finsOver.indices.size(); t += 3)
    std::swap(finsOver.indices[t + 1], finsOver.indices[t + 2]);
  EXPECT_GT(flippedTriangles(finsOver, draftIndices(finsOver.positions().values, finsOver.indices, 0.1)),
            coarse.size() / 3 / 2);
}

// A scene within the budget is drawn whole in a draft; so is each small primitive of a big scene.
TEST(RenderDrafts, SmallMeshesAreDrawnWhole) {
  Scene scene = single(sphere(), Material{});
  Renderer& r = *Offscreen::get().renderer;
  render(scene, orthoView(), "draft_small");
  r.render(orthoView(), kSize, kSize, FrameQuality::Draft);
  EXPECT_EQ(r.stats().trianglesDrawn, scene.drawnTriangleCount());

  const Primitive big = sphere(160, 320), small = sphere(16, 32);
  const double share = draftShare(big.triangleCount() + small.triangleCount());
  ASSERT_LT(share, 1.0);
  EXPECT_EQ(draftShare(kDraftTriangleBudget), 1.0);
  EXPECT_TRUE(draftIndices(big.positions().values, big.indices, 1.0).empty());
  EXPECT_TRUE(draftIndices(small.positions().values, small.indices, share).empty());  // kDraftMinTriangles: whole
  const std::vector<std::uint32_t> coarse = draftIndices(big.positions().values, big.indices, share);
  ASSERT_FALSE(coarse.empty());
  EXPECT_EQ(coarse.size() % 3, 0u);
  EXPECT_LT(coarse.size(), big.indices.size());
  const std::size_t vertices = big.vertexCount();
  EXPECT_TRUE(std::all_of(coarse.begin(), coarse.end(), [&](std::uint32_t i) { return i < vertices; }));
}

// The renderer reads a scene's vertex data in setScene alone (the drafts come from the GL copy): a
// scene whose arrays were released after the upload, as a lone render releases them, draws the same
// draft, coarser lists and all, and the same full frame.
TEST(RenderDrafts, AReleasedSceneDrawsTheSameDraft) {
  const Scene scene = single(sphere(160, 320), Material{});
  Renderer& r = *Offscreen::get().renderer;
  const ViewSettings view = orthoView(Shading::Normals);
  const Image full = render(scene, view, "draft_kept_full", 128);
  r.render(view, 128, 128, FrameQuality::Draft);
  const std::size_t drafted = r.stats().trianglesDrawn;
  const Image draft = r.readPixels();
  ASSERT_LT(drafted, scene.drawnTriangleCount());

  Scene released = scene;
  r.setScene(released);
  releaseUploadedData(released);
  r.render(view, 128, 128, FrameQuality::Draft);
  EXPECT_EQ(r.stats().trianglesDrawn, drafted);
  EXPECT_EQ(r.readPixels().rgba, draft.rgba);
  r.render(view, 128, 128);
  EXPECT_EQ(r.readPixels().rgba, full.rgba);
}
