#pragma once
// Draws a Scene at an orientation into the renderer's own framebuffer (4x MSAA where available, then
// resolved). The renderer never creates a context and never includes a windowing header: a host makes
// its context current and hands over its getProcAddress.
#include <cstdint>
#include <memory>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/framing.h"
#include "image/float_image.h"
#include "image/image.h"
#include "scene/scene.h"

namespace quatview {

// A GL entry point and the host function that finds one by name (the shape of GLADloadfunc,
// glfwGetProcAddress and OSMesaGetProcAddress).
using GlFunction = void (*)();
using GlLoader = GlFunction (*)(const char* name);

// What the fragments show: the lit picture, or one of the measuring modes (docs/TESTING.md).
enum class Shading {
  Lit,          // base colour under the camera's key, fill and ambient lights (the default)
  Unlit,        // base colour only
  Normals,      // the view-space normal n as colour n * 0.5 + 0.5
  Silhouette,   // white where the model is
  Coordinates,  // the rest-pose scene position normalised to the bounding box, alpha = coverage
};

// Everything that decides the picture besides the scene.
struct ViewSettings {
  glm::quat orientation{1, 0, 0, 0};  // unit; turns the model about its bounding sphere centre
  Projection projection = Projection::Perspective;
  glm::vec3 background{0.16f, 0.17f, 0.19f};  // sRGB, 0-1
  float zoom = 1.0f;                          // > 0; 1 fits the bounding sphere (see frameSphere)
  glm::vec2 pan{0.0f};                        // camera offset in its x/y plane, in bounding-sphere radii
  Shading shading = Shading::Lit;
};

// A measuring frame: one sample per pixel, no blending, float values.
struct MeasuredFrame {
  FloatImage coordinates;  // RGBA: rest-pose scene position normalised to the bounds; alpha 1 covered, 0 not
  FloatImage depth;  // 1 channel: linear depth (distance along the view direction), scene units; +inf where not covered
};

// Samples per pixel the renderer asks for (fewer if the implementation has fewer).
inline constexpr int kWantedSamples = 4;

// Budget of one frame's memory (bytes), checked before any framebuffer is allocated; `--max-frame-bytes`
// raises it. 1 GiB is a 4096x4096 lit render at 4x MSAA (640 MiB) or measuring pass (896 MiB), and
// 16384x1638 lit at 4x MSAA.
inline constexpr std::uint64_t kDefaultMaxFrameBytes = std::uint64_t{1} << 30;

// The memory a frame of width x height takes, GL targets and the copies read back together: a lit frame
// 8 bytes (RGBA8 + 24-bit depth) per sample, 4 for the resolve target and 4 read back; a measuring frame
// (coordinates, or --depth) 24 on the GL side (RGBA32F, R32F, depth), 20 read back and up to 12 for the
// file's copy. `lit` and `measuring` may both be set (a lit render with --depth).
std::uint64_t frameBytes(int width, int height, bool lit, bool measuring, int samples = kWantedSamples);

// The largest framebuffer the context supports: the minimum of GL_MAX_RENDERBUFFER_SIZE,
// GL_MAX_TEXTURE_SIZE, GL_MAX_VIEWPORT_DIMS and (GL 4.3+) GL_MAX_FRAMEBUFFER_WIDTH/HEIGHT, and the
// sample count of the MSAA target.
struct RenderLimits {
  int maxWidth = 0, maxHeight = 0;  // pixels
  int samples = 1;                  // of the MSAA draw target
};

class Renderer {
 public:
  // Loads GL through `load` (the context must be current); throws SystemError below GL 3.3 core.
  explicit Renderer(GlLoader load);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads `scene`, replacing any previous one. The scene must outlive the renderer's use of it.
  void setScene(const Scene& scene);
  // Draws the scene into the offscreen framebuffer of width x height pixels (> 0) and resolves it.
  void render(const ViewSettings& view, int width, int height);
  // Draws the Coordinates mode and the linear depth, single-sampled in float, and reads both back.
  MeasuredFrame renderMeasured(const ViewSettings& view, int width, int height);
  // The last frame, resolved first if it was not yet, as RGBA8, top row first.
  Image readPixels();
  // What this context can draw (queried once, when the renderer is made).
  const RenderLimits& limits() const;
  // Copies the last resolved frame onto the context's default framebuffer (a window), scaled to fit
  // framebufferWidth x framebufferHeight pixels.
  void present(int framebufferWidth, int framebufferHeight) const;
  // "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe (LLVM 15.0.6, 256 bits), 4x MSAA"
  std::string description() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quatview
