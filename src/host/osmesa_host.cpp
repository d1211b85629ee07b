#include "host/offscreen_host.h"

#include <string>
#include <vector>

#include <GL/osmesa.h>

#include "core/error.h"
#include "host/backend_claim.h"
#include "host/shared_library.h"

namespace quatview {
namespace {

// libOSMesa's entry points, looked up when the first OSMesa context is made (osmesa.h declares them;
// nothing here calls them directly, so the executable does not need the library to start).
struct OsmesaApi {
  SharedLibrary library{"libOSMesa.so.8", "libosmesa6"};
  decltype(&OSMesaCreateContextAttribs) createContextAttribs =
      library.get<decltype(&OSMesaCreateContextAttribs)>("OSMesaCreateContextAttribs");
  decltype(&OSMesaMakeCurrent) makeCurrent = library.get<decltype(&OSMesaMakeCurrent)>("OSMesaMakeCurrent");
  decltype(&OSMesaDestroyContext) destroyContext = library.get<decltype(&OSMesaDestroyContext)>("OSMesaDestroyContext");
  decltype(&OSMesaGetIntegerv) getIntegerv = library.get<decltype(&OSMesaGetIntegerv)>("OSMesaGetIntegerv");
  decltype(&OSMesaGetProcAddress) getProcAddress = library.get<decltype(&OSMesaGetProcAddress)>("OSMesaGetProcAddress");
};

const OsmesaApi& osmesa() {
  static const OsmesaApi api;
  return api;
}

GlFunction osmesaProc(const char* name) { return reinterpret_cast<GlFunction>(osmesa().getProcAddress(name)); }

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
    context_ = osmesa().createContextAttribs(attributes, nullptr);
    if (!context_) throw SystemError("OSMesa cannot create an OpenGL 3.3 core context");
    // The renderer draws into its own framebuffer objects, so the context's own buffer can be tiny.
    if (!osmesa().makeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
      osmesa().destroyContext(context_);
      throw SystemError("OSMesa cannot make its context current");
    }
    osmesa().getIntegerv(OSMESA_MAX_WIDTH, &maxWidth_);
    osmesa().getIntegerv(OSMESA_MAX_HEIGHT, &maxHeight_);
    // Through the context's own entry point: the host does not load glad.
    using GetString = const GLubyte* (*)(GLenum);
    const auto getString = reinterpret_cast<GetString>(osmesaProc("glGetString"));
    const GLubyte* renderer = getString ? getString(GL_RENDERER) : nullptr;
    renderer_ = renderer ? reinterpret_cast<const char*>(renderer) : "unknown renderer";
  }
  ~OsmesaHost() override { osmesa().destroyContext(context_); }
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
