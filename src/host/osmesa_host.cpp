#include "host/offscreen_host.h"

#include <string>
#include <vector>

#include <GL/osmesa.h>

#include "core/error.h"
#include "host/backend_claim.h"

namespace quatview {
namespace {

GlFunction osmesaProc(const char* name) { return reinterpret_cast<GlFunction>(OSMesaGetProcAddress(name)); }

class OsmesaHost final : public OffscreenHost {
 public:
  OsmesaHost() {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw SystemError("OSMesa cannot create an OpenGL 3.3 core context");
    // The renderer draws into its own framebuffer objects, so the context's own buffer can be tiny.
    if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      OSMesaDestroyContext(context_);
      throw SystemError("OSMesa cannot make its context current");
    }
    OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &maxWidth_);
    OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &maxHeight_);
    // Through the context's own entry point: the host does not load glad.
    using GetString = const GLubyte* (*)(GLenum);
    const auto getString = reinterpret_cast<GetString>(osmesaProc("glGetString"));
    const GLubyte* renderer = getString ? getString(GL_RENDERER) : nullptr;
    renderer_ = renderer ? reinterpret_cast<const char*>(renderer) : "unknown renderer";
  }
  ~OsmesaHost() override { OSMesaDestroyContext(context_); }
  GlLoader loader() const override { return &osmesaProc; }
  int maxWidth() const override { return maxWidth_; }
  int maxHeight() const override { return maxHeight_; }
  std::string description() const override { return "osmesa (" + renderer_ + ")"; }

 private:
  BackendClaim claim_{Backend::Osmesa};  // first: taken before the context is made
  OSMesaContext context_ = nullptr;
  GLint maxWidth_ = 0, maxHeight_ = 0;
  std::vector<unsigned char> buffer_ = std::vector<unsigned char>(4);
  std::string renderer_;
};

}  // namespace

std::unique_ptr<OffscreenHost> createOsmesaHost() { return std::make_unique<OsmesaHost>(); }

}  // namespace quatview
