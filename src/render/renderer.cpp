#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <optional>

#include <glad/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "render/environment_gpu.h"
#include "render/frame_lights.h"
#include "render/frame_pass.h"
#include "render/gl_object.h"
#include "render/gpu_blocks.h"
#include "render/gpu_scene.h"
#include "render/ground_grid.h"
#include "render/ground_shadow.h"
#include "render/overlays.h"
#include "render/render_targets.h"
#include "render/selection_outline.h"
#include "render/shader_interface.h"
#include "render/shader_variants.h"
#include "render/shaders.h"
#include "render/view_camera.h"
#include "scene/node_visibility.h"

namespace quatview {
namespace {

// GL 4.3 names, not in the generated 3.3 core loader.
constexpr GLenum kMaxFramebufferWidth = 0x9315;   // GL_MAX_FRAMEBUFFER_WIDTH
constexpr GLenum kMaxFramebufferHeight = 0x9316;  // GL_MAX_FRAMEBUFFER_HEIGHT

// The prefiltered level the environment background shows: blurred, so the model stands out.
constexpr float kBackgroundRoughness = 0.5f;  // as environment.h recommends

// The modes computed by the measuring variant (each pixel exactly what docs/TESTING.md says).
bool measuringShading(Shading shading) {
  return shading == Shading::Normals || shading == Shading::Silhouette || shading == Shading::Coordinates;
}

// The constant a vertex attribute has where a primitive has no stream for it.
glm::vec4 attributeDefault(AttributeLocation location) {
  switch (location) {
    case AttributeLocation::Normal: return {0, 0, 1, 0};
    case AttributeLocation::Tangent: return {1, 0, 0, 1};
    case AttributeLocation::Color0: return {1, 1, 1, 1};
    case AttributeLocation::Joints0:
    case AttributeLocation::Weights0:
    case AttributeLocation::Joints1:
    case AttributeLocation::Weights1: return {0, 0, 0, 0};  // no influence
    default: return {0, 0, 0, 1};
  }
}

// One primitive of one node, in the order it is drawn.
struct DrawItem {
  int node = -1;
  const GpuPrimitive* primitive = nullptr;
  int materialIndex = -1;  // into the scene's materials (-1: glTF's default), after the variant
  const Material* material = nullptr;
  bool skinned = false;  // its node's joints move it
  float viewDepth = 0;   // of the primitive's box centre; blended items are drawn far to near
  // EXT_mesh_gpu_instancing: drawn once per instance from instanceFirst in the frame's instance texels
  // (instanceCount 0: not instanced); `mirrored` when these instances' world matrices flip the winding.
  int instanceFirst = 0, instanceCount = 0;
  bool mirrored = false;
};

// A frame's primitives: the opaque and masked ones, in a lit frame those of them with
// KHR_materials_transmission apart (drawn after the others, far to near, over the transmission target),
// then the blended ones far to near.
struct DrawLists {
  std::vector<DrawItem> opaque, transmissive, blended;
  // Whether the frame draws the transmission target first: it draws a transmissive primitive.
  bool transmits() const {
    const auto transmits = [](const DrawItem& item) { return item.material->has(MaterialFeature::Transmission); };
    return !transmissive.empty() || std::any_of(blended.begin(), blended.end(), transmits);
  }
};

// The frame render() drew last, for readPixels() and present().
struct ShownFrame {
  Framebuffers* target = nullptr;
  bool transparent = false;  // drawn over nothing: its resolved edges are premultiplied
};

}  // namespace

struct Renderer::Impl {
  ShaderVariants variants;
  std::unique_ptr<ShaderProgram> background;
  GLint backgroundInverseProjection = -1, backgroundLevel = -1;
  GlVertexArray emptyVertexArray;  // the background's full-screen triangle has no attributes
  GlBuffer frameBlock;             // the Frame uniform block
  const Scene* scene = nullptr;
  std::unique_ptr<GpuScene> gpu;
  Pose pose;
  std::optional<Framing> framing;  // replaces the scene's rest framing
  std::shared_ptr<const PrefilteredEnvironment> environment;
  EnvironmentTextures environmentTextures;
  Framebuffers framebuffers;              // FrameQuality::Full
  Framebuffers draft;                     // FrameQuality::Draft: single-sampled
  TransmissionTarget transmissionTarget;  // made the first time a frame draws a transmissive primitive
  ShownFrame shown{&framebuffers};
  MeasureTargets measure;
  PickTarget pickTarget;              // made by the first pick
  SelectionOutline selectionOutline;  // made by the first outline
  int pickItem = 0;                   // the pick pass's draw item + 1, for the picking variant's uPickItem
  std::vector<int> instanceOfTexel;   // the frame's instance texels: which instance of its node each is
  GroundGrid grid;
  GroundShadow shadow;
  BufferTexture instances;            // the frame's instance matrices (kInstanceTexels per instance)
  std::vector<float> instanceTexels;  // their staging copy, kept between frames
  GLint samples = 1;
  RenderLimits limits;
  RenderStats stats;

  const Framing& currentFraming() const { return framing ? *framing : scene->framing; }
  FramePass framePass(const ViewSettings& view, int width, int height, std::optional<FrameQuality> quality) const;
  void drawFrame(const ViewSettings& view, const FramePass& pass, int width, int height);
  void castShadow(const ViewSettings& view, const FramePass& pass);
  void uploadFrame(const ViewSettings& view, const FramePass& pass);
  void drawBackground(const ViewCamera& camera);
  void bindEnvironment();
  void bindSheen(const DrawLists& lists, bool imageLight);
  DrawLists drawLists(const ViewCamera& camera, const ViewSettings& view, bool transmission);
  void drawTransmissionTarget(const DrawLists& lists, const FramePass& pass, int width, int height);
  void addInstanced(DrawLists& lists, const ViewCamera& camera, int variant, int n);
  void drawOpaque(const DrawLists& lists, const FramePass& pass, const MeshProgram*& bound);
  void drawBlended(const DrawLists& lists, const FramePass& pass, const MeshProgram*& bound);
  void drawEdges(const DrawLists& lists, const FramePass& pass, const MeshProgram*& bound);
  void draw(const DrawItem& item, const FramePass& pass, const MeshProgram*& bound);
  void setTransforms(const DrawItem& item, const MeshProgram& program, const ViewCamera& camera) const;
  void bindDeformation(const DrawItem& item, const MeshProgram& program) const;
  void bindMaterial(const DrawItem& item, const VariantKey& key, bool twoSided) const;
  void drawElements(const GpuPrimitive& p, const FramePass& pass, int instanceCount);
};

Renderer::Renderer(GlLoader load) : impl_(std::make_unique<Impl>()) {
  const int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(load));
  if (version == 0) throw SystemError("cannot load OpenGL functions from the context");
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 33)
    throw SystemError("OpenGL 3.3 core is needed; the context has " + std::to_string(GLAD_VERSION_MAJOR(version)) +
                      "." + std::to_string(GLAD_VERSION_MINOR(version)));
  GLint maxSamples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  impl_->samples = std::clamp<GLint>(maxSamples, 1, kWantedSamples);
  GLint renderbuffer = 0, texture = 0, viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  GLint width = std::min({renderbuffer, texture, viewport[0]});
  GLint height = std::min({renderbuffer, texture, viewport[1]});
  if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) >= 43) {  // framebuffer limits are GL 4.3
    GLint framebufferWidth = 0, framebufferHeight = 0;
    glGetIntegerv(kMaxFramebufferWidth, &framebufferWidth);
    glGetIntegerv(kMaxFramebufferHeight, &framebufferHeight);
    if (framebufferWidth > 0) width = std::min(width, framebufferWidth);
    if (framebufferHeight > 0) height = std::min(height, framebufferHeight);
  }
  while (glGetError() != GL_NO_ERROR) {
  }
  impl_->limits = {width, height, impl_->samples};
  impl_->frameBlock = GlBuffer::make();
  glBindBuffer(GL_UNIFORM_BUFFER, impl_->frameBlock.get());
  glBufferData(GL_UNIFORM_BUFFER, sizeof(FrameBlock), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  impl_->emptyVertexArray = GlVertexArray::make();
  // The lit program of plain materials under the image light (the default light) now, while a host may
  // still be loading the model; every other variant when a frame first needs it.
  VariantKey first;
  first.textures = false;
  first.lights = false;
  first.colors = false;
  impl_->variants.get(first);
}

Renderer::~Renderer() = default;

void Renderer::setScene(const Scene& scene) {
  impl_->gpu.reset();
  impl_->gpu = std::make_unique<GpuScene>(scene);
  impl_->scene = &scene;
  impl_->pose = restPose(scene);
  impl_->framing.reset();
}

void Renderer::setPose(const Pose& pose) {
  impl_->pose = pose;
  if (impl_->gpu) impl_->gpu->uploadPose(*impl_->scene, pose);
}

void Renderer::setFraming(const Framing& framing) { impl_->framing = framing; }

void Renderer::setEnvironment(std::shared_ptr<const PrefilteredEnvironment> environment) {
  if (environment) impl_->environmentTextures.upload(*environment);
  impl_->environment = std::move(environment);
}

// `quality`: a frame of render()'s framebuffers; none: the measuring target's (renderMeasured).
FramePass Renderer::Impl::framePass(const ViewSettings& view, int width, int height,
                                    std::optional<FrameQuality> quality) const {
  FramePass pass;
  pass.measuring = measuringShading(view.shading);
  pass.debugViews = view.shading != Shading::Lit;
  pass.imageLight = environment && view.environmentLight;
  pass.background = !pass.measuring && view.backgroundKind == BackgroundKind::Environment && environment;
  pass.blending = quality.has_value();
  // Coordinates keep the background transparent, so coverage is the alpha channel; so does --background none.
  pass.transparent = quality && view.backgroundKind == BackgroundKind::None && !pass.measuring;
  // A lit draft shades with the drag-time variant; the debug views are cheap and stay as they are.
  pass.draftShading = quality == FrameQuality::Draft && view.shading == Shading::Lit;
  pass.draftGeometry = quality == FrameQuality::Draft;
  pass.grid = view.grid && !pass.measuring;
  pass.shadow = view.shadow && !pass.measuring && scene && !currentFraming().bounds.empty();
  pass.wireframe = view.wireframe && !pass.measuring;
  if (scene) {
    pass.camera = viewCamera(*scene, pose, currentFraming(), view, width, height);
    pass.lights = frameLights(*scene, pose, pass.camera.modelView, pass.imageLight);
  }
  return pass;
}

void Renderer::Impl::uploadFrame(const ViewSettings& view, const FramePass& pass) {
  FrameBlock frame;
  frame.projection = pass.camera.projection;
  const Bounds& bounds = currentFraming().bounds;
  const glm::vec3 size = bounds.empty() ? glm::vec3(0.0f) : bounds.max - bounds.min;
  frame.boundsMin = glm::vec4(bounds.empty() ? glm::vec3(0.0f) : bounds.min, 0.0f);
  frame.boundsInverseSize =
      glm::vec4(size.x > 0 ? 1 / size.x : 0, size.y > 0 ? 1 / size.y : 0, size.z > 0 ? 1 / size.z : 0, 0.0f);
  frame.shading = static_cast<std::int32_t>(view.shading);
  frame.toneMap = static_cast<std::int32_t>(view.toneMap);
  frame.exposure = std::exp2(view.exposure);
  frame.orthographic = pass.camera.orthographic ? 1 : 0;
  frame.energyCompensation = view.energyCompensation ? 1 : 0;
  if (pass.imageLight) {
    frame.environment = 1;
    frame.environmentLevels = static_cast<float>(environmentTextures.levels());
    for (std::size_t i = 0; i < 9; ++i) frame.irradiance[i] = glm::vec4(environment->irradiance[i], 0.0f);
  }
  frame.lightCount = static_cast<std::int32_t>(pass.lights.lights.size());
  std::copy(pass.lights.lights.begin(), pass.lights.lights.end(), frame.lights);
  glBindBuffer(GL_UNIFORM_BUFFER, frameBlock.get());
  glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof frame, &frame);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, frameBlock.get());
}

void Renderer::Impl::drawBackground(const ViewCamera& camera) {
  if (!background) {
    const std::string prelude = shaderPrelude(VariantKey{}) + shaders::kBlocksGlsl + shaders::kShadingGlsl;
    background = std::make_unique<ShaderProgram>(prelude + shaders::kBackgroundVert, prelude + shaders::kBackgroundFrag,
                                                 "background");
    bindProgramInterface(*background);
    backgroundInverseProjection = background->uniform("uInverseProjection");
    backgroundLevel = background->uniform("uLevel");
  }
  glUseProgram(background->id());
  const glm::mat4 inverse = glm::inverse(camera.perspectiveForBackground);
  glUniformMatrix4fv(backgroundInverseProjection, 1, GL_FALSE, glm::value_ptr(inverse));
  glUniform1f(backgroundLevel, kBackgroundRoughness * static_cast<float>(environmentTextures.levels() - 1));
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::Environment));
  glBindTexture(GL_TEXTURE_CUBE_MAP, environmentTextures.cube());
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glBindVertexArray(emptyVertexArray.get());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
}

void Renderer::Impl::bindEnvironment() {
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::Environment));
  glBindTexture(GL_TEXTURE_CUBE_MAP, environmentTextures.cube());
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::BrdfLut));
  glBindTexture(GL_TEXTURE_2D, environmentTextures.brdfTable());
}

// What a lit frame with a sheen reads: the table (its albedo, under every light) and, under the image
// light, the Charlie-prefiltered cube, made the first time: a scene without a sheen never computes it.
void Renderer::Impl::bindSheen(const DrawLists& lists, bool imageLight) {
  const auto sheen = [](const DrawItem& item) { return item.material->has(MaterialFeature::Sheen); };
  if (std::none_of(lists.opaque.begin(), lists.opaque.end(), sheen) &&
      std::none_of(lists.blended.begin(), lists.blended.end(), sheen))
    return;
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::BrdfLut));
  glBindTexture(GL_TEXTURE_2D, environmentTextures.brdfTable());
  if (!imageLight) return;
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::SheenEnvironment));
  glBindTexture(GL_TEXTURE_CUBE_MAP, environmentTextures.sheenCube(*environment));
}

namespace {

const Material kDefaultMaterial;  // glTF's default: white, opaque, single-sided

// What the opaque and masked primitives are drawn with: the depth tested and written, back faces culled
// (a material's own culling is set per draw), no blending.
void setOpaqueState() {
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
}

const Material* materialOf(const Scene& scene, int index) {
  return index >= 0 ? &scene.materials[static_cast<std::size_t>(index)] : &kDefaultMaterial;
}

void appendColumns(std::vector<float>& out, const float* columns, int count, int rows) {
  for (int c = 0; c < count; ++c) {
    for (int r = 0; r < rows; ++r) out.push_back(columns[c * rows + r]);
    if (rows == 3) out.push_back(0.0f);
  }
}

}  // namespace

// An instanced node's instances into the frame's texels, the ones that keep the winding first, then
// the mirroring ones (front faces clockwise): each group one instanced draw per opaque primitive. A
// blended primitive is drawn instance by instance, sorted with the rest as separate nodes would be.
// A skinned primitive follows its joints once (pose.h instanceWorldMatrices).
void Renderer::Impl::addInstanced(DrawLists& lists, const ViewCamera& camera, int variant, int n) {
  const Node& node = scene->nodes[static_cast<std::size_t>(n)];
  const std::vector<glm::mat4> worlds = instanceWorldMatrices(node, pose.world[static_cast<std::size_t>(n)]);
  const int first = static_cast<int>(instanceTexels.size()) / kInstanceTexels;
  std::vector<glm::mat4> modelViews;  // in texel order
  int kept = 0;
  for (int group = 0; group < 2; ++group)
    for (const glm::mat4& world : worlds) {
      const bool mirrored = glm::determinant(glm::mat3(world)) < 0;
      if (mirrored != (group == 1)) continue;
      if (!mirrored) ++kept;
      const glm::mat4 modelView = camera.modelView * world;
      const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
      appendColumns(instanceTexels, glm::value_ptr(modelView), 4, 4);
      appendColumns(instanceTexels, glm::value_ptr(normalMatrix), 3, 3);
      appendColumns(instanceTexels, glm::value_ptr(world), 4, 4);
      modelViews.push_back(modelView);
      instanceOfTexel.push_back(static_cast<int>(&world - worlds.data()));
    }
  const int count = static_cast<int>(worlds.size());
  const bool skinnedNode = node.skin >= 0 && static_cast<std::size_t>(node.skin) < pose.joints.size();
  for (const GpuPrimitive& p : gpu->mesh(node.mesh)) {
    const int index = variantMaterial(p.material, p.variantMaterials, variant);
    const Material* m = materialOf(*scene, index);
    if (skinnedNode && p.hasJoints) {
      (m->alphaMode == AlphaMode::Blend ? lists.blended : lists.opaque).push_back({n, &p, index, m, true, 0.0f});
      continue;
    }
    if (m->alphaMode == AlphaMode::Blend) {
      for (int i = 0; i < count; ++i)
        lists.blended.push_back({n, &p, index, m, false,
                                 -(modelViews[static_cast<std::size_t>(i)] * glm::vec4(p.center, 1.0f)).z, first + i, 1,
                                 i >= kept});
      continue;
    }
    if (kept > 0) lists.opaque.push_back({n, &p, index, m, false, 0.0f, first, kept, false});
    if (count > kept) lists.opaque.push_back({n, &p, index, m, false, 0.0f, first + kept, count - kept, true});
  }
}

// `transmission`: the frame is lit and full, so transmissive primitives go apart (DrawLists).
DrawLists Renderer::Impl::drawLists(const ViewCamera& camera, const ViewSettings& view, bool transmission) {
  DrawLists lists;
  instanceTexels.clear();
  instanceOfTexel.clear();
  const int variant = view.variant;
  // Only the outline's hiding and isolating make a mask: without them every drawn node is drawn.
  const std::vector<bool> drawn = view.hiddenNodes.empty() && view.isolatedNode < 0
                                      ? std::vector<bool>{}
                                      : shownNodes(*scene, view.hiddenNodes, view.isolatedNode);
  for (int n : scene->drawnNodes) {
    if (!drawn.empty() && !drawn[static_cast<std::size_t>(n)]) continue;
    const Node& node = scene->nodes[static_cast<std::size_t>(n)];
    if (!node.instances.empty()) {
      addInstanced(lists, camera, variant, n);
      continue;
    }
    const glm::mat4 modelView = camera.modelView * pose.world[static_cast<std::size_t>(n)];
    const bool skinnedNode = node.skin >= 0 && static_cast<std::size_t>(node.skin) < pose.joints.size();
    for (const GpuPrimitive& p : gpu->mesh(node.mesh)) {
      const int index = variantMaterial(p.material, p.variantMaterials, variant);
      const Material* m = materialOf(*scene, index);
      const float depth = -(modelView * glm::vec4(p.center, 1.0f)).z;
      (m->alphaMode == AlphaMode::Blend ? lists.blended : lists.opaque)
          .push_back({n, &p, index, m, skinnedNode && p.hasJoints, depth});
    }
  }
  if (!instanceTexels.empty()) instances.upload(instanceTexels, GL_RGBA32F);
  const auto farToNear = [](const DrawItem& a, const DrawItem& b) { return a.viewDepth > b.viewDepth; };
  std::stable_sort(lists.blended.begin(), lists.blended.end(), farToNear);
  if (transmission) {
    const auto transmissive = [](const DrawItem& item) { return item.material->has(MaterialFeature::Transmission); };
    std::copy_if(lists.opaque.begin(), lists.opaque.end(), std::back_inserter(lists.transmissive), transmissive);
    lists.opaque.erase(std::remove_if(lists.opaque.begin(), lists.opaque.end(), transmissive), lists.opaque.end());
    std::stable_sort(lists.transmissive.begin(), lists.transmissive.end(), farToNear);
  }
  return lists;
}

// Into the framebuffer bound now, cleared: the background, opaque and masked primitives, the grid,
// then blended ones far to near over them without writing depth (when the pass blends), then the
// wireframe over everything.
void Renderer::Impl::drawFrame(const ViewSettings& view, const FramePass& pass, int width, int height) {
  if (scene && pass.shadow) castShadow(view, pass);  // into its own target, before the frame's
  glViewport(0, 0, width, height);
  if (!scene) return;
  uploadFrame(view, pass);
  stats.lightsDrawn = static_cast<int>(pass.lights.lights.size());
  stats.lightsDropped = pass.lights.dropped;
  const bool lit = !pass.measuring && !pass.debugViews && !pass.draftShading;
  const DrawLists lists = drawLists(pass.camera, view, lit && pass.blending);
  const bool transmits = lit && pass.blending && lists.transmits();
  if (pass.imageLight) bindEnvironment();
  if (lit) bindSheen(lists, pass.imageLight);
  glPointSize(view.pointSize);
  if (transmits) drawTransmissionTarget(lists, pass, width, height);
  if (pass.background) drawBackground(pass.camera);
  setOpaqueState();
  const MeshProgram* bound = nullptr;
  drawOpaque(lists, pass, bound);
  if (pass.shadow) {  // on the ground behind the opaque primitives, under the grid's lines
    shadow.draw(groundShadowCamera(currentFraming(), view.up), groundGridPlane(currentFraming(), view.up), pass.camera,
                pass.transparent);
    bound = nullptr;
  }
  for (const DrawItem& item : lists.transmissive) draw(item, pass, bound);
  if (pass.grid) {  // overlays.h: under blended primitives, behind opaque ones
    grid.draw(currentFraming(), view.up, pass.camera, pass.transparent);
    bound = nullptr;
  }
  drawBlended(lists, pass, bound);
  if (pass.wireframe) drawEdges(lists, pass.edges(), bound);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
}

// The scene seen from under the ground by the cheapest program (the measuring one), every primitive as
// an opaque two-sided surface, into the shadow's depth target; then the blur. Leaves the frame's
// framebuffers bound as they were.
void Renderer::Impl::castShadow(const ViewSettings& view, const FramePass& pass) {
  GLint drawTarget = 0, readTarget = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawTarget);
  glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readTarget);
  const GroundShadowCamera camera = groundShadowCamera(currentFraming(), view.up);
  FramePass casting;
  casting.camera.modelView = camera.view;
  casting.camera.projection = camera.projection;
  casting.camera.orthographic = true;
  casting.measuring = true;
  casting.blending = false;
  casting.twoSided = true;
  casting.draftGeometry = pass.draftGeometry;
  ViewSettings silhouette = view;
  silhouette.shading = Shading::Silhouette;
  uploadFrame(silhouette, casting);
  shadow.beginCasting();
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  const DrawLists lists = drawLists(casting.camera, view, false);
  const MeshProgram* bound = nullptr;
  for (const std::vector<DrawItem>* items : {&lists.opaque, &lists.blended})
    for (const DrawItem& item : *items) draw(item, casting, bound);
  shadow.finishCasting();
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawTarget));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readTarget));
}

// KHR_materials_transmission's first pass, into `transmissionTarget` (the framebuffer bound before is bound
// again after): the environment background where the frame has it and the opaque and masked
// primitives, lit as the frame but in linear radiance, then its mip levels; bound for the transmissive
// draws with the split-sum table their Fresnel weight reads.
void Renderer::Impl::drawTransmissionTarget(const DrawLists& lists, const FramePass& pass, int width, int height) {
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  transmissionTarget.ensure(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, transmissionTarget.framebuffer());
  glViewport(0, 0, width, height);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const auto setTarget = [&](float linear) {
    const glm::vec4 target(linear, std::log2(static_cast<float>(transmissionTarget.width())), 0.0f, 0.0f);
    glBindBuffer(GL_UNIFORM_BUFFER, frameBlock.get());
    glBufferSubData(GL_UNIFORM_BUFFER, offsetof(FrameBlock, transmissionTarget), sizeof target, &target);
    glBindBuffer(GL_UNIFORM_BUFFER, 0);
  };
  setTarget(1.0f);
  if (pass.background) drawBackground(pass.camera);
  setOpaqueState();
  const MeshProgram* bound = nullptr;
  drawOpaque(lists, pass, bound);
  setTarget(0.0f);
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::Transmission));
  glBindTexture(GL_TEXTURE_2D, transmissionTarget.texture());
  glGenerateMipmap(GL_TEXTURE_2D);
  glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::BrdfLut));
  glBindTexture(GL_TEXTURE_2D, environmentTextures.brdfTable());
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  glViewport(0, 0, width, height);
}

void Renderer::Impl::drawOpaque(const DrawLists& lists, const FramePass& pass, const MeshProgram*& bound) {
  for (const DrawItem& item : lists.opaque) draw(item, pass, bound);
}

void Renderer::Impl::drawBlended(const DrawLists& lists, const FramePass& pass, const MeshProgram*& bound) {
  if (pass.blending) {
    glEnable(GL_BLEND);
    if (pass.transparent)  // coverage accumulates: alpha over alpha (the colour stays premultiplied until read)
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    else
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // keep the target opaque
    glDepthMask(GL_FALSE);
  }
  for (const DrawItem& item : lists.blended) draw(item, pass, bound);
}

// overlays.h: every triangle's edges over the picture, in `edges` (FramePass::edges()).
void Renderer::Impl::drawEdges(const DrawLists& lists, const FramePass& edges, const MeshProgram*& bound) {
  const WireframeState state;
  for (const std::vector<DrawItem>* items : {&lists.opaque, &lists.blended})
    for (const DrawItem& item : *items)
      if (item.primitive->mode == GL_TRIANGLES) draw(item, edges, bound);
}

void Renderer::Impl::draw(const DrawItem& item, const FramePass& pass, const MeshProgram*& bound) {
  const VariantKey key = variantKey(*item.material, *item.primitive, item.skinned, item.instanceCount > 0, pass);
  const MeshProgram& program = variants.get(key);
  if (&program != bound) {
    glUseProgram(program.program->id());
    bound = &program;
  }
  setTransforms(item, program, pass.camera);
  if (program.pickItem >= 0) glUniform1i(program.pickItem, pickItem);
  bindDeformation(item, program);
  bindMaterial(item, key, pass.twoSided);
  drawElements(*item.primitive, pass, item.instanceCount);
}

void Renderer::Impl::setTransforms(const DrawItem& item, const MeshProgram& program, const ViewCamera& camera) const {
  if (item.instanceCount > 0) {  // the matrices are the instances' texels
    glFrontFace(item.mirrored ? GL_CW : GL_CCW);
    glUniform1i(program.instanceOffset, item.instanceFirst);
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::Instances));
    glBindTexture(GL_TEXTURE_BUFFER, instances.texture());
    glUniform1i(program.hasNormals, item.primitive->hasNormals ? 1 : 0);
    glUniform1i(program.hasTangents, item.primitive->hasTangents ? 1 : 0);
    return;
  }
  const glm::mat4& world = pose.world[static_cast<std::size_t>(item.node)];
  // A skinned mesh's own node transform is ignored (glTF 3.7.3.3): its joints carry the world.
  const glm::mat4 modelView = item.skinned ? camera.modelView : camera.modelView * world;
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
  // A mirroring transform flips the winding, so front faces are clockwise (glTF 2.0, 3.7.4).
  glFrontFace(!item.skinned && glm::determinant(glm::mat3(world)) < 0 ? GL_CW : GL_CCW);
  glUniformMatrix4fv(program.modelView, 1, GL_FALSE, glm::value_ptr(modelView));
  glUniformMatrix3fv(program.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
  glUniformMatrix4fv(program.world, 1, GL_FALSE, glm::value_ptr(world));
  glUniform1i(program.hasNormals, item.primitive->hasNormals ? 1 : 0);
  glUniform1i(program.hasTangents, item.primitive->hasTangents ? 1 : 0);
}

// The morph targets' deltas and weights, and the joints.
void Renderer::Impl::bindDeformation(const DrawItem& item, const MeshProgram& program) const {
  const GpuPrimitive& p = *item.primitive;
  if (p.morphTargets > 0) {
    glUniform1i(program.morphTargetCount, p.morphTargets);
    glUniform1i(program.morphWeightOffset, gpu->weightOffset(item.node));
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::MorphDeltas));
    glBindTexture(GL_TEXTURE_BUFFER, p.morphDeltas.texture());
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::MorphWeights));
    glBindTexture(GL_TEXTURE_BUFFER, gpu->weights());
  }
  if (item.skinned) {
    glUniform1i(program.jointOffset, gpu->jointOffset(scene->nodes[static_cast<std::size_t>(item.node)].skin));
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::Joints));
    glBindTexture(GL_TEXTURE_BUFFER, gpu->joints());
  }
}

// Culling, the material's uniform block and the textures `key` samples.
void Renderer::Impl::bindMaterial(const DrawItem& item, const VariantKey& key, bool twoSided) const {
  const Material& m = *item.material;
  if (m.doubleSided || twoSided)
    glDisable(GL_CULL_FACE);
  else
    glEnable(GL_CULL_FACE);
  glBindBufferBase(GL_UNIFORM_BUFFER, kMaterialBlockBinding, gpu->materialBuffer(item.materialIndex));
  // Measuring reads the base colour's alpha only; a variant without textures samples none; the layer
  // extensions' slots are bound for the variants that read them.
  const auto slots = m.slots();
  const std::size_t slotsUsed = !key.textures ? 0 : key.measuring ? 1 : slots.size();
  for (std::size_t i = 0; i < slotsUsed; ++i) {
    const MaterialFeature feature = kTextureSlotInfo[i].feature;
    if (feature != MaterialFeature::Core && !key.has(feature)) continue;
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(slotUnit(i)));
    glBindTexture(GL_TEXTURE_2D, gpu->texture(slots[i]->texture, slots[i]->colorSpace));
  }
}

// The vertex array, the constants of its missing attributes, and the draw call (the draft's list
// where the pass draws coarse geometry and the primitive has one).
// `instanceCount` 0: one plain draw; else one instanced draw of that many.
void Renderer::Impl::drawElements(const GpuPrimitive& p, const FramePass& pass, int instanceCount) {
  // Generic attribute constants are context state, not vertex-array state: set them per draw.
  for (unsigned l = 0; l < kAttributeLocationCount; ++l)
    if (!(p.presentLocations & (1u << l))) {
      const glm::vec4 value = attributeDefault(static_cast<AttributeLocation>(l));
      glVertexAttrib4f(l, value.x, value.y, value.z, value.w);
    }
  glBindVertexArray(p.vertexArray.get());
  const bool coarse = pass.draftGeometry && p.draftCount > 0;
  if (coarse) {
    // The vertex array's element buffer is its own state: the draft's list for this draw, then back.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.draftIndexBuffer.get());
    if (instanceCount > 0)
      glDrawElementsInstanced(p.mode, p.draftCount, GL_UNSIGNED_INT, nullptr, instanceCount);
    else
      glDrawElements(p.mode, p.draftCount, GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.indexBuffer.get());
  } else if (p.indexed) {
    if (instanceCount > 0)
      glDrawElementsInstanced(p.mode, p.count, GL_UNSIGNED_INT, nullptr, instanceCount);
    else
      glDrawElements(p.mode, p.count, GL_UNSIGNED_INT, nullptr);
  } else if (instanceCount > 0) {
    glDrawArraysInstanced(p.mode, 0, p.count, instanceCount);
  } else {
    glDrawArrays(p.mode, 0, p.count);
  }
  if (p.mode == GL_TRIANGLES)
    stats.trianglesDrawn += static_cast<std::size_t>(coarse ? p.draftCount : p.count) / 3 *
                            static_cast<std::size_t>(std::max(instanceCount, 1));
}

void Renderer::render(const ViewSettings& view, int width, int height, FrameQuality quality) {
  Impl& d = *impl_;
  const FramePass pass = d.framePass(view, width, height, quality);
  // Samples 0, not 1: Mesa takes a request for 1 sample as multisampled (the smallest count it has, 4).
  Framebuffers& target = quality == FrameQuality::Full ? d.framebuffers : d.draft;
  target.ensure(width, height, quality == FrameQuality::Full ? d.samples : 0);
  glBindFramebuffer(GL_FRAMEBUFFER, target.draw());
  if (view.shading == Shading::Coordinates || pass.transparent)
    glClearColor(0, 0, 0, 0);
  else
    glClearColor(view.background.r, view.background.g, view.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (pass.draftGeometry && d.gpu && !d.gpu->hasDrafts()) d.gpu->makeDrafts(*d.scene);
  d.stats.trianglesDrawn = 0;
  d.drawFrame(view, pass, width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  target.drawn();  // resolved on demand: a window resolves straight onto its own framebuffer
  d.shown = {&target, pass.transparent};
}

MeasuredFrame Renderer::renderMeasured(const ViewSettings& view, int width, int height, Shading image) {
  Impl& d = *impl_;
  ViewSettings coordinates = view;
  coordinates.shading = image == Shading::Normals ? Shading::Normals : Shading::Coordinates;
  const FramePass pass = d.framePass(coordinates, width, height, std::nullopt);
  d.stats.trianglesDrawn = 0;
  d.measure.ensure(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, d.measure.framebuffer());
  const float transparent[4] = {0, 0, 0, 0};
  const float far[4] = {std::numeric_limits<float>::infinity(), 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, transparent);
  glClearBufferfv(GL_COLOR, 1, far);
  glClear(GL_DEPTH_BUFFER_BIT);
  d.drawFrame(coordinates, pass, width, height);

  MeasuredFrame frame{FloatImage(width, height, 4), FloatImage(width, height, 1)};
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, frame.coordinates.data.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, width, height, GL_RED, GL_FLOAT, frame.depth.data.data());
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  flipRows(frame.coordinates);  // GL's rows come bottom-up
  flipRows(frame.depth);
  return frame;
}

std::optional<SurfacePick> Renderer::pick(const ViewSettings& view, int width, int height, int x, int y) {
  Impl& d = *impl_;
  if (!d.scene || x < 0 || y < 0 || x >= width || y >= height) return std::nullopt;
  ViewSettings coordinates = view;
  coordinates.shading = Shading::Coordinates;
  FramePass pass = d.framePass(coordinates, width, height, std::nullopt);
  pass.picking = true;
  const std::size_t trianglesDrawn = d.stats.trianglesDrawn;  // the stats stay the last frame's
  d.pickTarget.ensure();
  glBindFramebuffer(GL_FRAMEBUFFER, d.pickTarget.framebuffer());
  const float zero[4] = {0, 0, 0, 0};
  const float far[4] = {std::numeric_limits<float>::infinity(), 0, 0, 0};
  const GLint none[4] = {0, 0, 0, 0};
  for (int i = 0; i < PickTarget::kColorAttachments - 1; ++i) glClearBufferfv(GL_COLOR, i, i == 1 ? far : zero);
  glClearBufferiv(GL_COLOR, PickTarget::kColorAttachments - 1, none);
  glClear(GL_DEPTH_BUFFER_BIT);
  // The frame's viewport moved so that its pixel (x, y) (GL's rows bottom-up) is the target's one pixel.
  glViewport(-x, y + 1 - height, width, height);
  d.uploadFrame(coordinates, pass);
  const DrawLists lists = d.drawLists(pass.camera, view, false);
  setOpaqueState();
  std::vector<const DrawItem*> items;
  const MeshProgram* bound = nullptr;
  for (const std::vector<DrawItem>* group : {&lists.opaque, &lists.blended})
    for (const DrawItem& item : *group) {
      items.push_back(&item);
      d.pickItem = static_cast<int>(items.size());
      d.draw(item, pass, bound);
    }
  d.pickItem = 0;
  float world[4], depth = 0, model[4], viewNormal[4], modelNormal[4];
  GLint ids[4] = {0, 0, 0, 0};
  const auto read = [](int attachment, GLenum format, GLenum type, void* out) {
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(attachment));
    glReadPixels(0, 0, 1, 1, format, type, out);
  };
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  read(0, GL_RGBA, GL_FLOAT, world);
  read(1, GL_RED, GL_FLOAT, &depth);
  read(2, GL_RGBA, GL_FLOAT, model);
  read(3, GL_RGBA, GL_FLOAT, viewNormal);
  read(4, GL_RGBA, GL_FLOAT, modelNormal);
  read(5, GL_RGBA_INTEGER, GL_INT, ids);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
  d.stats.trianglesDrawn = trianglesDrawn;
  if (ids[0] <= 0 || static_cast<std::size_t>(ids[0]) > items.size()) return std::nullopt;
  const DrawItem& item = *items[static_cast<std::size_t>(ids[0] - 1)];
  const Node& node = d.scene->nodes[static_cast<std::size_t>(item.node)];
  SurfacePick picked;
  picked.node = item.node;
  picked.mesh = node.mesh;
  picked.primitive = static_cast<int>(item.primitive - d.gpu->mesh(node.mesh).data());
  picked.material = item.materialIndex;
  picked.triangle = ids[1];
  if (ids[2] >= 0 && static_cast<std::size_t>(ids[2]) < d.instanceOfTexel.size())
    picked.instance = d.instanceOfTexel[static_cast<std::size_t>(ids[2])];
  picked.world = glm::vec3(world[0], world[1], world[2]);
  picked.model = glm::vec3(model[0], model[1], model[2]);
  // A normal goes from view to scene space by the transpose of the camera's turn (n_view = M^-T n_scene).
  picked.normal = glm::normalize(glm::transpose(glm::mat3(pass.camera.modelView)) *
                                 glm::vec3(viewNormal[0], viewNormal[1], viewNormal[2]));
  picked.modelNormal = glm::normalize(glm::vec3(modelNormal[0], modelNormal[1], modelNormal[2]));
  picked.depth = depth;
  return picked;
}

void Renderer::outline(const ViewSettings& view, int node, int primitive) {
  Impl& d = *impl_;
  if (!d.scene || node < 0 || static_cast<std::size_t>(node) >= d.scene->nodes.size()) return;
  const int meshIndex = d.scene->nodes[static_cast<std::size_t>(node)].mesh;
  if (meshIndex < 0 || primitive >= static_cast<int>(d.gpu->mesh(meshIndex).size())) return;
  Framebuffers& target = *d.shown.target;
  ViewSettings silhouette = view;
  silhouette.shading = Shading::Silhouette;
  FramePass pass = d.framePass(silhouette, target.width(), target.height(), std::nullopt);
  pass.draftGeometry = &target == &d.draft;  // the outline of what the draft drew
  const std::size_t trianglesDrawn = d.stats.trianglesDrawn;
  d.uploadFrame(silhouette, pass);
  const DrawLists lists = d.drawLists(pass.camera, view, false);
  d.selectionOutline.beginMask(target.width(), target.height());
  const MeshProgram* bound = nullptr;
  const std::vector<GpuPrimitive>& mesh = d.gpu->mesh(meshIndex);
  for (const std::vector<DrawItem>* group : {&lists.opaque, &lists.blended})
    for (const DrawItem& item : *group)
      if (item.node == node && (primitive < 0 || item.primitive == &mesh[static_cast<std::size_t>(primitive)]))
        d.draw(item, pass, bound);
  d.selectionOutline.draw(target.draw());
  target.drawn();
  d.stats.trianglesDrawn = trianglesDrawn;
  glActiveTexture(GL_TEXTURE0);
}

std::optional<glm::vec2> Renderer::project(const ViewSettings& view, int width, int height,
                                           const glm::vec3& world) const {
  const Impl& d = *impl_;
  if (!d.scene) return std::nullopt;
  const ViewCamera camera = viewCamera(*d.scene, d.pose, d.currentFraming(), view, width, height);
  const glm::vec4 clip = camera.projection * camera.modelView * glm::vec4(world, 1.0f);
  if (clip.w <= 0) return std::nullopt;
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return glm::vec2((ndc.x + 1) * 0.5f * static_cast<float>(width), (1 - ndc.y) * 0.5f * static_cast<float>(height));
}

const RenderLimits& Renderer::limits() const { return impl_->limits; }

std::uint64_t frameBytes(int width, int height, bool lit, bool measuring, int samples, bool transmission) {
  const auto pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  std::uint64_t perPixel = 0;
  if (lit) perPixel += 8 * static_cast<std::uint64_t>(samples) + 4 + 4;
  if (lit && transmission) perPixel += 16;
  if (measuring) perPixel += 24 + 20 + 12;
  return pixels * perPixel;
}

Image Renderer::readPixels() {
  Framebuffers& f = *impl_->shown.target;
  f.resolve();
  Image image(f.width(), f.height());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, f.resolved());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, f.width(), f.height(), GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  flipRows(image);  // GL's rows come bottom-up
  // Over nothing, a resolved edge pixel is colour x coverage (the empty samples are 0,0,0,0): PNG wants
  // straight alpha.
  if (impl_->shown.transparent)
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      const unsigned alpha = image.rgba[i + 3];
      if (alpha == 0 || alpha == 255) continue;
      for (std::size_t c = 0; c < 3; ++c)
        image.rgba[i + c] = static_cast<std::uint8_t>(std::min(255u, (image.rgba[i + c] * 255u + alpha / 2) / alpha));
    }
  return image;
}

void Renderer::present(int framebufferWidth, int framebufferHeight) {
  Framebuffers& f = *impl_->shown.target;
  const bool sameSize = f.width() == framebufferWidth && f.height() == framebufferHeight;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  if (!f.isResolved() && (sameSize || f.samples() <= 1)) {
    // One full-screen pass instead of two: resolve the samples straight onto the window, or scale a
    // single-sampled frame (a draft) straight up onto it.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, f.draw());
    glBlitFramebuffer(0, 0, f.width(), f.height(), 0, 0, framebufferWidth, framebufferHeight, GL_COLOR_BUFFER_BIT,
                      sameSize ? GL_NEAREST : GL_LINEAR);
    if (glGetError() == GL_NO_ERROR) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      return;
    }
  }
  presentInto(framebufferWidth, framebufferHeight, 0, 0, framebufferWidth, framebufferHeight, glm::vec3(0.0f));
}

void Renderer::presentInto(int framebufferWidth, int framebufferHeight, int x, int y, int width, int height,
                           const glm::vec3& clear) {
  Framebuffers& f = *impl_->shown.target;
  const bool whole = x == 0 && y == 0 && width == framebufferWidth && height == framebufferHeight;
  const bool sameSize = f.width() == width && f.height() == height;
  f.resolve();  // a different size (or a driver that cannot resolve across formats): resolve, then scale
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  if (!whole) {
    glClearColor(clear.r, clear.g, clear.b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, f.resolved());
  const int bottom = framebufferHeight - y - height;  // GL's rows go up
  glBlitFramebuffer(0, 0, f.width(), f.height(), x, bottom, x + width, bottom + height, GL_COLOR_BUFFER_BIT,
                    sameSize ? GL_NEAREST : GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void Renderer::finish() { glFinish(); }

void Renderer::releaseDraftTargets() {
  if (impl_->shown.target != &impl_->draft) impl_->draft = Framebuffers();
}

Image Renderer::readWindow(int framebufferWidth, int framebufferHeight) {
  Image image(framebufferWidth, framebufferHeight);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, framebufferWidth, framebufferHeight, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  flipRows(image);
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;  // the window is opaque
  return image;
}

std::string Renderer::description() const {
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  return "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER) + ", " + std::to_string(impl_->samples) + "x MSAA";
}

RenderStats Renderer::stats() const {
  RenderStats stats = impl_->stats;
  stats.programsCompiled = impl_->variants.stats().programs;
  stats.compileMilliseconds = impl_->variants.stats().milliseconds;
  return stats;
}

}  // namespace quatview
