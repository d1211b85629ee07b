#pragma once
// Draws a Scene at an orientation into the renderer's own framebuffer (4x MSAA where available, then
// resolved). The renderer never creates a context and never includes a windowing header: a host makes
// its context current and hands over its getProcAddress.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/framing.h"
#include "core/gl_loader.h"
#include "ibl/environment.h"
#include "image/float_image.h"
#include "image/image.h"
#include "render/surface_pick.h"
#include "render/view_settings.h"
#include "scene/pose.h"
#include "scene/scene.h"

namespace quatview {

// A measuring frame: one sample per pixel, no blending, float values.
struct MeasuredFrame {
  FloatImage
      coordinates;   // RGBA: rest-pose scene position normalised to the bounds (or the normal); alpha 1 covered, 0 not
  FloatImage depth;  // 1 channel: linear depth (distance along the view direction), scene units; +inf where not covered
};

// Samples per pixel the renderer asks for (fewer if the implementation has fewer).
inline constexpr int kWantedSamples = 4;

// What a frame costs. Full is what `render` draws: kWantedSamples per pixel. Draft is one sample per
// pixel, for a window while the pointer moves the view (the window draws it smaller and scales it up),
// and in the lit mode the drag-time shading (shaders/mesh.frag, DRAFT: the base colour under the image
// light's SH diffuse and one specular lookup, no other texture), and in a scene of more than
// kDraftTriangleBudget triangles coarser index lists into the same vertices (draft_mesh.h, made the
// first time a draft is drawn); it has its own framebuffers, so going back and forth between the two
// allocates nothing.
enum class FrameQuality { Full, Draft };

// Budget of one frame's memory (bytes), checked before any framebuffer is allocated; `--max-frame-bytes`
// raises it. 1 GiB is a 4096x4096 lit render at 4x MSAA (640 MiB) or measuring pass (896 MiB), and
// 16384x1638 lit at 4x MSAA.
inline constexpr std::uint64_t kDefaultMaxFrameBytes = std::uint64_t{1} << 30;

// The memory a frame of width x height takes, GL targets and the copies read back together: a lit frame
// 8 bytes (RGBA8 + 24-bit depth) per sample, 4 for the resolve target and 4 read back; a measuring frame
// (coordinates, or --depth) 24 on the GL side (RGBA32F, R32F, depth), 20 read back and up to 12 for the
// file's copy. `lit` and `measuring` may both be set (a lit render with --depth). `transmission`: a lit
// frame that draws a KHR_materials_transmission primitive adds its target, 16 (RGBA16F with its mip
// levels, 8 x 4/3, and a 24-bit depth).
std::uint64_t frameBytes(int width, int height, bool lit, bool measuring, int samples = kWantedSamples,
                         bool transmission = false);

// The largest framebuffer the context supports: the minimum of GL_MAX_RENDERBUFFER_SIZE,
// GL_MAX_TEXTURE_SIZE, GL_MAX_VIEWPORT_DIMS and (GL 4.3+) GL_MAX_FRAMEBUFFER_WIDTH/HEIGHT, and the
// sample count of the MSAA target.
struct RenderLimits {
  int maxWidth = 0, maxHeight = 0;  // pixels
  int samples = 1;                  // of the MSAA draw target
};

// What the renderer has done that costs or drops something, for `info`, benchmarks and tests.
struct RenderStats {
  int programsCompiled = 0;        // shader variants compiled so far (each tens of ms on llvmpipe)
  double compileMilliseconds = 0;  // their compile and link time
  int lightsDrawn = 0;             // punctual lights of the last frame
  int lightsDropped = 0;           // file lights beyond kMaxLights in the last frame
  std::size_t trianglesDrawn = 0;  // by the last render() or renderMeasured(), every pass counted
};

class Renderer {
 public:
  // Loads GL through `load` (the context must be current); throws SystemError below GL 3.3 core.
  explicit Renderer(GlLoader load);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads `scene`, replacing any previous one, at its rest pose and framing. The scene must outlive
  // the renderer's use of it. Its vertex data and texels are read here alone (a draft's coarser lists
  // are made from the GL copy): from then on the renderer reads the nodes, materials, skins, cameras,
  // lights, morph target counts and framing, all of which releaseUploadedData (scene.h) keeps.
  void setScene(const Scene& scene);
  // Draws the scene at `pose` (from pose.h, for this scene) from now on; copied.
  void setPose(const Pose& pose);
  // Fits the camera to `framing` instead of the scene's rest framing (an animation's, pose.h).
  void setFraming(const Framing& framing);
  // The image-based light (nullptr: none; then the default key and fill lights shine when the file has
  // no lights of its own). Uploaded once; kept alive by the renderer.
  void setEnvironment(std::shared_ptr<const PrefilteredEnvironment> environment);
  // Draws the scene into the offscreen framebuffer of width x height pixels (> 0) and resolves it.
  void render(const ViewSettings& view, int width, int height, FrameQuality quality = FrameQuality::Full);
  // Draws the Coordinates mode and the linear depth, single-sampled in float, and reads both back;
  // `image` Normals draws the normals (n * 0.5 + 0.5) instead of the coordinates (for 16-bit PNGs).
  MeasuredFrame renderMeasured(const ViewSettings& view, int width, int height, Shading image = Shading::Coordinates);
  // What a width x height frame of `view` draws at pixel (x, y) (top row 0): the measuring pass's
  // geometry (every primitive opaque, the full meshes, the same vertex stage as the frame) rasterised
  // into that one pixel; nothing where it shows the background or lies outside the frame.
  std::optional<SurfacePick> pick(const ViewSettings& view, int width, int height, int x, int y);
  // Outlines `node`'s primitives (`primitive` alone when >= 0) over the last frame render() drew, at
  // that frame's size and quality (selection_outline.h); before readPixels() or present().
  void outline(const ViewSettings& view, int node, int primitive = -1);
  // Where scene point `world` is seen in a width x height frame of `view`: the pixel position (top-left
  // corner 0,0; a pixel's centre at +0.5); nothing behind the camera.
  std::optional<glm::vec2> project(const ViewSettings& view, int width, int height, const glm::vec3& world) const;
  // The last frame, resolved first if it was not yet, as RGBA8, top row first.
  Image readPixels();
  // What this context can draw (queried once, when the renderer is made).
  const RenderLimits& limits() const;
  // Copies the last frame onto the context's default framebuffer (a window), scaled to fit
  // framebufferWidth x framebufferHeight pixels (bilinear when the sizes differ).
  // Resolves the frame first where it cannot go straight onto the window.
  void present(int framebufferWidth, int framebufferHeight);
  // The same scaled into the rectangle x, y, width, height (pixels, y down) of the framebuffer, the rest
  // of it cleared to `clear` (sRGB): the window while the help overlay takes its right side.
  void presentInto(int framebufferWidth, int framebufferHeight, int x, int y, int width, int height,
                   const glm::vec3& clear);
  // Waits until every command given has been drawn (glFinish): the time a frame took so far is then real.
  void finish();
  // Frees the draft framebuffers unless the last frame is a draft (the next draft makes them again):
  // they have the size of the last drag's window, which an idle window does not show.
  void releaseDraftTargets();
  // The window as shown (the context's default framebuffer's back buffer, before the swap: the HUD too),
  // as opaque RGBA8, top row first.
  Image readWindow(int framebufferWidth, int framebufferHeight);
  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), 4x MSAA"
  std::string description() const;
  RenderStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quatview
