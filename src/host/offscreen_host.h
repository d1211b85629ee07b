#pragma once
// An OpenGL 3.3 core context with no window and no X server, on one of two backends: OSMesa (Mesa's
// llvmpipe in the process) or EGL (a GPU through EGL_EXT_platform_device, or Mesa's software device or
// surfaceless platform). The commands ask the factory for a host; only src/host knows which one runs.
#include <memory>
#include <string>

#include "core/enum_info.h"
#include "core/gl_loader.h"

namespace quatview {

// Auto: an EGL hardware device when one exists, else OSMesa.
enum class Backend { Auto, Osmesa, Egl };
inline constexpr EnumInfo<Backend> kBackendInfo[] = {
    {"osmesa", Backend::Osmesa, "Mesa's llvmpipe in the process"},
    {"egl", Backend::Egl, "a GPU through EGL, or Mesa's software device"},
    {"auto", Backend::Auto, "EGL with a GPU if there is one, else OSMesa (the default)"},
};

class OffscreenHost {
 public:
  virtual ~OffscreenHost() = default;
  virtual GlLoader loader() const = 0;  // the context is current on the creating thread
  // The largest buffer the host itself can make (pixels; 0 when it sets no limit of its own). The renderer
  // draws into its own framebuffers, whose limits Renderer::limits() gives; a size must be within both.
  virtual int maxWidth() const = 0;
  virtual int maxHeight() const = 0;
  // Which backend and what draws, for diagnostics and tests: "osmesa (llvmpipe ...)", "egl device: ...".
  virtual std::string description() const = 0;
};

// Makes a context on the backend asked for, current on this thread. Never needs DISPLAY. Throws
// SystemError when the backend cannot make one, or when a host of another backend is alive in this process
// (glad's GL function pointers are process-global: one process draws through one backend at a time).
std::unique_ptr<OffscreenHost> createOffscreenHost(Backend backend);

// The OSMesa host alone (what Backend::Osmesa makes): a 3.3+ core context with a 24-bit depth buffer.
std::unique_ptr<OffscreenHost> createOsmesaHost();

// "auto", "osmesa", "egl": the spelling of --backend.
const char* backendName(Backend backend);

}  // namespace quatview
