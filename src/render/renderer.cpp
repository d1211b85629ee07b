#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <glad/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "render/environment_gpu.h"
#include "render/frame_lights.h"
#include "render/gpu_blocks.h"
#include "render/gpu_scene.h"
#include "render/overlays.h"
#include "render/render_targets.h"
#include "render/shader_interface.h"
#include "render/shader_variants.h"
#include "render/shaders.h"
#include "render/view_camera.h"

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
  const Material* material = nullptr;
  float viewDepth = 0;  // of the primitive's box centre; blended items are drawn far to near
};

}  // namespace

struct Renderer::Impl {
  ShaderVariants variants;
  std::unique_ptr<ShaderProgram> background;
  GLint backgroundInverseProjection = -1, backgroundLevel = -1;
  GLuint emptyVertexArray = 0;  // the background's full-screen triangle has no attributes
  GLuint frameBuffer = 0;       // the Frame uniform block
  const Scene* scene = nullptr;
  std::unique_ptr<GpuScene> gpu;
  Pose pose;
  std::optional<Framing> framing;  // replaces the scene's rest framing
  std::shared_ptr<const PrefilteredEnvironment> environment;
  EnvironmentTextures environmentTextures;
  Framebuffers framebuffers;                  // FrameQuality::Full
  Framebuffers draft;                         // FrameQuality::Draft: single-sampled
  const Framebuffers* shown = &framebuffers;  // the last frame drawn
  MeasureTargets measure;
  GroundGrid grid;
  GLint samples = 1;
  RenderLimits limits;
  RenderStats stats;
  bool resolved = false;        // the resolve target holds the last frame
  bool transparent = false;     // the last frame was drawn over nothing (BackgroundKind::None)
  bool draftShading = false;    // the frame being drawn is a lit draft (the drag-time variant)
  bool draftGeometry = false;   // the frame being drawn is a draft: coarser lists where a mesh has one
  bool punctualLights = false;  // the frame being drawn has punctual lights
  bool debugViews = false;      // the frame being drawn is in a mode other than Lit

  const Framing& currentFraming() const { return framing ? *framing : scene->framing; }
  bool imageLight(const ViewSettings& view) const { return environment && view.environmentLight; }
  void resolve();  // the draw target's samples into the resolve target, once per frame
  void drawBackground(const ViewSettings& view, const ViewCamera& camera);
  void uploadFrame(const ViewSettings& view, const ViewCamera& camera);
  void drawScene(const ViewSettings& view, int width, int height, bool blending);
  void draw(const DrawItem& item, const ViewCamera& camera, bool measuring, const MeshProgram*& bound);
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
  glGenBuffers(1, &impl_->frameBuffer);
  glBindBuffer(GL_UNIFORM_BUFFER, impl_->frameBuffer);
  glBufferData(GL_UNIFORM_BUFFER, sizeof(FrameBlock), nullptr, GL_DYNAMIC_DRAW);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  glGenVertexArrays(1, &impl_->emptyVertexArray);
  // The lit program of plain materials under the image light (the default light) now, while a host may
  // still be loading the model; every other variant when a frame first needs it.
  VariantKey first;
  first.textures = false;
  first.lights = false;
  first.colors = false;
  impl_->variants.get(first);
}

Renderer::~Renderer() {
  impl_->gpu.reset();
  glDeleteBuffers(1, &impl_->frameBuffer);
  glDeleteVertexArrays(1, &impl_->emptyVertexArray);
}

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

void Renderer::Impl::uploadFrame(const ViewSettings& view, const ViewCamera& camera) {
  FrameBlock frame;
  frame.projection = camera.projection;
  const Bounds& bounds = currentFraming().bounds;
  const glm::vec3 size = bounds.empty() ? glm::vec3(0.0f) : bounds.max - bounds.min;
  frame.boundsMin = glm::vec4(bounds.empty() ? glm::vec3(0.0f) : bounds.min, 0.0f);
  frame.boundsInverseSize =
      glm::vec4(size.x > 0 ? 1 / size.x : 0, size.y > 0 ? 1 / size.y : 0, size.z > 0 ? 1 / size.z : 0, 0.0f);
  frame.shading = static_cast<std::int32_t>(view.shading);
  frame.toneMap = static_cast<std::int32_t>(view.toneMap);
  frame.exposure = std::exp2(view.exposure);
  frame.orthographic = camera.orthographic ? 1 : 0;
  frame.energyCompensation = view.energyCompensation ? 1 : 0;
  if (imageLight(view)) {
    frame.environment = 1;
    frame.environmentLevels = static_cast<float>(environmentTextures.levels());
    for (std::size_t i = 0; i < 9; ++i) frame.irradiance[i] = glm::vec4(environment->irradiance[i], 0.0f);
  }
  const FrameLights lights = frameLights(*scene, pose, camera.modelView, imageLight(view));
  frame.lightCount = static_cast<std::int32_t>(lights.lights.size());
  std::copy(lights.lights.begin(), lights.lights.end(), frame.lights);
  stats.lightsDrawn = frame.lightCount;
  punctualLights = frame.lightCount > 0;
  debugViews = view.shading != Shading::Lit;
  stats.lightsDropped = lights.dropped;
  glBindBuffer(GL_UNIFORM_BUFFER, frameBuffer);
  glBufferSubData(GL_UNIFORM_BUFFER, 0, sizeof frame, &frame);
  glBindBuffer(GL_UNIFORM_BUFFER, 0);
  glBindBufferBase(GL_UNIFORM_BUFFER, kFrameBlockBinding, frameBuffer);
}

void Renderer::Impl::drawBackground(const ViewSettings& view, const ViewCamera& camera) {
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
  glBindVertexArray(emptyVertexArray);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindVertexArray(0);
  glDepthMask(GL_TRUE);
  (void)view;
}

void Renderer::Impl::draw(const DrawItem& item, const ViewCamera& camera, bool measuring, const MeshProgram*& bound) {
  const Node& node = scene->nodes[static_cast<std::size_t>(item.node)];
  const GpuPrimitive& p = *item.primitive;
  const bool skinned = node.skin >= 0 && p.hasJoints && static_cast<std::size_t>(node.skin) < pose.joints.size();
  const Material& m = *item.material;
  const TextureRef* refs[kTextureSlotCount] = {&m.baseColorTexture,    &m.metallicRoughnessTexture, &m.normalTexture,
                                               &m.occlusionTexture,    &m.emissiveTexture,          &m.specularTexture,
                                               &m.specularColorTexture};
  GLuint textures[kTextureSlotCount];
  bool textured = false;  // the material has a texture slot (one without an image reads the white texture)
  for (int i = 0; i < kTextureSlotCount; ++i) {
    textures[i] = gpu->texture(refs[i]->texture, refs[i]->colorSpace);
    textured = textured || refs[i]->present();
  }
  VariantKey key;
  key.measuring = measuring;
  key.skinned = skinned;
  key.morphed = p.morphTargets > 0;
  key.textures = textured;
  key.lights = punctualLights && !measuring;
  key.draft = draftShading && !measuring;
  key.debugViews = debugViews && !measuring;
  key.colors = (p.presentLocations & (1u << static_cast<unsigned>(AttributeLocation::Color0))) != 0;
  const MeshProgram& program = variants.get(key);
  if (&program != bound) {
    glUseProgram(program.program->id());
    bound = &program;
  }
  const glm::mat4& world = pose.world[static_cast<std::size_t>(item.node)];
  // A skinned mesh's own node transform is ignored (glTF 3.7.3.3): its joints carry the world.
  const glm::mat4 modelView = skinned ? camera.modelView : camera.modelView * world;
  const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(modelView)));
  // A mirroring transform flips the winding, so front faces are clockwise (glTF 2.0, 3.7.4).
  glFrontFace(!skinned && glm::determinant(glm::mat3(world)) < 0 ? GL_CW : GL_CCW);
  glUniformMatrix4fv(program.modelView, 1, GL_FALSE, glm::value_ptr(modelView));
  glUniformMatrix3fv(program.normalMatrix, 1, GL_FALSE, glm::value_ptr(normalMatrix));
  glUniformMatrix4fv(program.world, 1, GL_FALSE, glm::value_ptr(world));
  glUniform1i(program.hasNormals, p.hasNormals ? 1 : 0);
  glUniform1i(program.hasTangents, p.hasTangents ? 1 : 0);
  if (key.morphed) {
    glUniform1i(program.morphTargetCount, p.morphTargets);
    glUniform1i(program.morphWeightOffset, gpu->weightOffset(item.node));
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::MorphDeltas));
    glBindTexture(GL_TEXTURE_BUFFER, p.morphDeltas.texture());
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::MorphWeights));
    glBindTexture(GL_TEXTURE_BUFFER, gpu->weights());
  }
  if (skinned) {
    glUniform1i(program.jointOffset, gpu->jointOffset(node.skin));
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::Joints));
    glBindTexture(GL_TEXTURE_BUFFER, gpu->joints());
  }
  if (m.doubleSided)
    glDisable(GL_CULL_FACE);
  else
    glEnable(GL_CULL_FACE);
  glBindBufferBase(GL_UNIFORM_BUFFER, kMaterialBlockBinding, gpu->materialBuffer(p.material));
  // Measuring reads the base colour's alpha only; a variant without textures samples none.
  const int slotsUsed = !textured ? 0 : measuring ? 1 : kTextureSlotCount;
  for (int i = 0; i < slotsUsed; ++i) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::BaseColor) + static_cast<GLenum>(i));
    glBindTexture(GL_TEXTURE_2D, textures[i]);
  }
  // Generic attribute constants are context state, not vertex-array state: set them per draw.
  for (unsigned l = 0; l < kAttributeLocationCount; ++l)
    if (!(p.presentLocations & (1u << l))) {
      const glm::vec4 value = attributeDefault(static_cast<AttributeLocation>(l));
      glVertexAttrib4f(l, value.x, value.y, value.z, value.w);
    }
  glBindVertexArray(p.vertexArray);
  const bool coarse = draftGeometry && p.draftCount > 0;
  if (coarse) {
    // The vertex array's element buffer is its own state: the draft's list for this draw, then back.
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.draftIndexBuffer);
    glDrawElements(p.mode, p.draftCount, GL_UNSIGNED_INT, nullptr);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.indexBuffer);
  } else if (p.indexed) {
    glDrawElements(p.mode, p.count, GL_UNSIGNED_INT, nullptr);
  } else {
    glDrawArrays(p.mode, 0, p.count);
  }
  if (p.mode == GL_TRIANGLES) stats.trianglesDrawn += static_cast<std::size_t>(coarse ? p.draftCount : p.count) / 3;
}

// Draws the scene into the framebuffer bound now: opaque and masked primitives, then blended ones far
// to near over them without writing depth (when `blending`; the measuring pass draws them all opaque).
void Renderer::Impl::drawScene(const ViewSettings& view, int width, int height, bool blending) {
  glViewport(0, 0, width, height);
  if (!scene) return;
  const ViewCamera camera = viewCamera(*scene, pose, currentFraming(), view, width, height);
  uploadFrame(view, camera);
  const bool measuring = measuringShading(view.shading);
  if (!measuring && view.backgroundKind == BackgroundKind::Environment && environment) drawBackground(view, camera);
  if (imageLight(view)) {
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::Environment));
    glBindTexture(GL_TEXTURE_CUBE_MAP, environmentTextures.cube());
    glActiveTexture(GL_TEXTURE0 + static_cast<GLenum>(TextureUnit::BrdfLut));
    glBindTexture(GL_TEXTURE_2D, environmentTextures.brdfTable());
  }
  static const Material kDefaultMaterial;  // glTF's default: white, opaque, single-sided
  std::vector<DrawItem> opaque, blended;
  for (int n : scene->drawnNodes) {
    const Node& node = scene->nodes[static_cast<std::size_t>(n)];
    const glm::mat4 modelView = camera.modelView * pose.world[static_cast<std::size_t>(n)];
    for (const GpuPrimitive& p : gpu->mesh(node.mesh)) {
      const Material* m = p.material >= 0 ? &scene->materials[static_cast<std::size_t>(p.material)] : &kDefaultMaterial;
      const float depth = -(modelView * glm::vec4(p.center, 1.0f)).z;
      (m->alphaMode == AlphaMode::Blend ? blended : opaque).push_back({n, &p, m, depth});
    }
  }
  std::stable_sort(blended.begin(), blended.end(),
                   [](const DrawItem& a, const DrawItem& b) { return a.viewDepth > b.viewDepth; });
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glCullFace(GL_BACK);
  glPointSize(view.pointSize);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
  const MeshProgram* bound = nullptr;
  for (const DrawItem& item : opaque) draw(item, camera, measuring, bound);
  if (view.grid && !measuring) {  // overlays.h: under blended primitives, behind opaque ones
    grid.draw(currentFraming(), view.up, camera, transparent);
    bound = nullptr;
  }
  if (blending) {
    glEnable(GL_BLEND);
    if (transparent)  // coverage accumulates: alpha over alpha (the colour stays premultiplied until read)
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    else
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);  // keep the target opaque
    glDepthMask(GL_FALSE);
  }
  for (const DrawItem& item : blended) draw(item, camera, measuring, bound);
  if (view.wireframe && !measuring) {
    // overlays.h: every triangle's edges over the picture; the measuring variant, whose fragment
    // shader is the cheapest (the blend sets the colour), a third of the lit one's cost.
    const WireframeState edges;
    for (const std::vector<DrawItem>* items : {&opaque, &blended})
      for (const DrawItem& item : *items)
        if (item.primitive->mode == GL_TRIANGLES) draw(item, camera, true, bound);
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
  stats.programsCompiled = variants.stats().programs;
  stats.compileMilliseconds = variants.stats().milliseconds;
}

void Renderer::render(const ViewSettings& view, int width, int height, FrameQuality quality) {
  Impl& d = *impl_;
  // Samples 0, not 1: Mesa takes a request for 1 sample as multisampled (the smallest count it has, 4).
  Framebuffers& target = quality == FrameQuality::Full ? d.framebuffers : d.draft;
  target.ensure(width, height, quality == FrameQuality::Full ? d.samples : 0);
  d.shown = &target;
  glBindFramebuffer(GL_FRAMEBUFFER, target.draw());
  // Coordinates keep the background transparent, so coverage is the alpha channel; so does --background none.
  d.transparent = view.backgroundKind == BackgroundKind::None && !measuringShading(view.shading);
  if (view.shading == Shading::Coordinates || d.transparent)
    glClearColor(0, 0, 0, 0);
  else
    glClearColor(view.background.r, view.background.g, view.background.b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  // A lit draft shades with the drag-time variant; the debug views are cheap and stay as they are.
  d.draftShading = quality == FrameQuality::Draft && view.shading == Shading::Lit;
  d.draftGeometry = quality == FrameQuality::Draft;
  if (d.draftGeometry && d.gpu && !d.gpu->hasDrafts()) d.gpu->uploadDrafts(draftIndices(*d.scene));
  d.stats.trianglesDrawn = 0;
  d.drawScene(view, width, height, true);
  d.draftShading = d.draftGeometry = false;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  d.resolved = false;  // resolved on demand: a window resolves straight onto its own framebuffer
}

MeasuredFrame Renderer::renderMeasured(const ViewSettings& view, int width, int height, Shading image) {
  Impl& d = *impl_;
  d.stats.trianglesDrawn = 0;
  d.measure.ensure(width, height);
  glBindFramebuffer(GL_FRAMEBUFFER, d.measure.framebuffer());
  const float transparent[4] = {0, 0, 0, 0};
  const float far[4] = {std::numeric_limits<float>::infinity(), 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, transparent);
  glClearBufferfv(GL_COLOR, 1, far);
  glClear(GL_DEPTH_BUFFER_BIT);
  ViewSettings coordinates = view;
  coordinates.shading = image == Shading::Normals ? Shading::Normals : Shading::Coordinates;
  d.drawScene(coordinates, width, height, false);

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

void Renderer::Impl::resolve() {
  if (resolved) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, shown->draw());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, shown->resolved());
  glBlitFramebuffer(0, 0, shown->width(), shown->height(), 0, 0, shown->width(), shown->height(), GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  resolved = true;
}

const RenderLimits& Renderer::limits() const { return impl_->limits; }

std::uint64_t frameBytes(int width, int height, bool lit, bool measuring, int samples) {
  const auto pixels = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height);
  std::uint64_t perPixel = 0;
  if (lit) perPixel += 8 * static_cast<std::uint64_t>(samples) + 4 + 4;
  if (measuring) perPixel += 24 + 20 + 12;
  return pixels * perPixel;
}

Image Renderer::readPixels() {
  impl_->resolve();
  const Framebuffers& f = *impl_->shown;
  Image image(f.width(), f.height());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, f.resolved());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, f.width(), f.height(), GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  flipRows(image);  // GL's rows come bottom-up
  // Over nothing, a resolved edge pixel is colour x coverage (the empty samples are 0,0,0,0): PNG wants
  // straight alpha.
  if (impl_->transparent)
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      const unsigned alpha = image.rgba[i + 3];
      if (alpha == 0 || alpha == 255) continue;
      for (std::size_t c = 0; c < 3; ++c)
        image.rgba[i + c] = static_cast<std::uint8_t>(std::min(255u, (image.rgba[i + c] * 255u + alpha / 2) / alpha));
    }
  return image;
}

void Renderer::present(int framebufferWidth, int framebufferHeight) const {
  Impl& d = *impl_;
  const Framebuffers& f = *d.shown;
  const bool sameSize = f.width() == framebufferWidth && f.height() == framebufferHeight;
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  if (!d.resolved && (sameSize || f.samples() <= 1)) {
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
  d.resolve();  // a different size (or a driver that cannot resolve across formats): resolve, then scale
  glBindFramebuffer(GL_READ_FRAMEBUFFER, f.resolved());
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, f.width(), f.height(), 0, 0, framebufferWidth, framebufferHeight, GL_COLOR_BUFFER_BIT,
                    sameSize ? GL_NEAREST : GL_LINEAR);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

std::string Renderer::description() const {
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "?");
  };
  return "OpenGL " + text(GL_VERSION) + ", " + text(GL_RENDERER) + ", " + std::to_string(impl_->samples) + "x MSAA";
}

const RenderStats& Renderer::stats() const {
  impl_->stats.programsCompiled = impl_->variants.stats().programs;
  impl_->stats.compileMilliseconds = impl_->variants.stats().milliseconds;
  return impl_->stats;
}

}  // namespace quatview
