#include "host/egl_host.h"

#include <dirent.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

// Only the types and constants: libEGL is opened on first use (shared_library.h).
#define EGL_EGL_PROTOTYPES 0
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "core/error.h"
#include "host/backend_claim.h"
#include "host/shared_library.h"

namespace quatview {
namespace {

// libEGL's (glvnd's) core entry points; the extensions' come from eglGetProcAddress.
struct EglApi {
  SharedLibrary library{"libEGL.so.1", "libegl1"};
  PFNEGLGETPROCADDRESSPROC getProcAddress = library.get<PFNEGLGETPROCADDRESSPROC>("eglGetProcAddress");
  PFNEGLGETERRORPROC getError = library.get<PFNEGLGETERRORPROC>("eglGetError");
  PFNEGLQUERYSTRINGPROC queryString = library.get<PFNEGLQUERYSTRINGPROC>("eglQueryString");
  PFNEGLINITIALIZEPROC initialize = library.get<PFNEGLINITIALIZEPROC>("eglInitialize");
  PFNEGLBINDAPIPROC bindApi = library.get<PFNEGLBINDAPIPROC>("eglBindAPI");
  PFNEGLCHOOSECONFIGPROC chooseConfig = library.get<PFNEGLCHOOSECONFIGPROC>("eglChooseConfig");
  PFNEGLCREATECONTEXTPROC createContext = library.get<PFNEGLCREATECONTEXTPROC>("eglCreateContext");
  PFNEGLMAKECURRENTPROC makeCurrent = library.get<PFNEGLMAKECURRENTPROC>("eglMakeCurrent");
  PFNEGLDESTROYCONTEXTPROC destroyContext = library.get<PFNEGLDESTROYCONTEXTPROC>("eglDestroyContext");
};

const EglApi& egl() {
  static const EglApi api;
  return api;
}

constexpr unsigned kGlRenderer = 0x1F01;  // GL_RENDERER: the host includes no GL header (glad is the renderer's)

GlFunction eglProc(const char* name) { return reinterpret_cast<GlFunction>(egl().getProcAddress(name)); }

template <typename Function>
Function eglFunction(const char* name) {
  return reinterpret_cast<Function>(egl().getProcAddress(name));
}

// An extension list is space-separated names; a name must match a whole word.
bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t length = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += length)
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return true;
  return false;
}

std::string eglErrorText() {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(egl().getError()));
  return text;
}

const char* clientExtensions() { return egl().queryString(EGL_NO_DISPLAY, EGL_EXTENSIONS); }

struct Device {
  EGLDeviceEXT handle;
  bool hardware;
};

// Hardware first (in EGL's order), then the software devices.
std::vector<Device> listDevices() {
  const char* client = clientExtensions();
  if (!hasExtension(client, "EGL_EXT_device_enumeration") || !hasExtension(client, "EGL_EXT_platform_device"))
    return {};
  const auto queryDevices = eglFunction<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  const auto queryString = eglFunction<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  EGLint count = 0;
  if (!queryDevices || !queryString || !queryDevices(0, nullptr, &count) || count <= 0) return {};
  std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
  if (!queryDevices(count, handles.data(), &count)) return {};
  handles.resize(static_cast<std::size_t>(count));
  std::vector<Device> hardware, software;
  for (EGLDeviceEXT handle : handles) {
    const char* extensions = queryString(handle, EGL_EXTENSIONS);
    // Mesa marks llvmpipe's device; a GPU's device names its DRM node.
    const bool drm = hasExtension(extensions, "EGL_EXT_device_drm");
    const char* file = drm ? queryString(handle, EGL_DRM_DEVICE_FILE_EXT) : nullptr;
    const bool isHardware =
        !hasExtension(extensions, "EGL_MESA_device_software") && (drm || (file != nullptr && *file != '\0'));
    (isHardware ? hardware : software).push_back({handle, isHardware});
  }
  hardware.insert(hardware.end(), software.begin(), software.end());
  return hardware;
}

class EglHost final : public OffscreenHost {
 public:
  EglHost(EGLDisplay display, EGLContext context, std::string description)
      : display_(display), context_(context), description_(std::move(description)) {}
  // The display stays initialised for the life of the process: EGL hands out the same display for a
  // device every time, so eglTerminate would end other hosts' contexts on it (and Mesa 22.3's driver
  // loses 112 bytes when it is unloaded, which LeakSanitizer reports; kept, valgrind finds no leak).
  ~EglHost() override {
    egl().makeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    egl().destroyContext(display_, context_);
  }
  EglHost(const EglHost&) = delete;
  EglHost& operator=(const EglHost&) = delete;
  GlLoader loader() const override { return &eglProc; }
  int maxWidth() const override { return 0; }  // no buffer of its own: only the framebuffer limits bind
  int maxHeight() const override { return 0; }
  std::string description() const override { return description_; }

 private:
  BackendClaim claim_{Backend::Egl};
  EGLDisplay display_;
  EGLContext context_;
  std::string description_;
};

// A 3.3 core context on an initialised display, current without a surface (the renderer draws into its
// own framebuffers). Returns nullptr and says why in `reason`.
std::unique_ptr<OffscreenHost> makeHost(EGLDisplay display, const std::string& kind, std::string& reason) {
  const char* extensions = egl().queryString(display, EGL_EXTENSIONS);
  EGLContext context = EGL_NO_CONTEXT;
  auto fail = [&](const std::string& why) -> std::unique_ptr<OffscreenHost> {
    reason = kind + ": " + why;
    if (context != EGL_NO_CONTEXT) {
      egl().makeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
      egl().destroyContext(display, context);
    }
    return nullptr;
  };
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) return fail("no EGL_KHR_surfaceless_context");
  if (!egl().bindApi(EGL_OPENGL_API)) return fail("no desktop OpenGL (eglBindAPI " + eglErrorText() + ")");
  // No surface is ever made, so any config that renders OpenGL will do (or none, where EGL allows it).
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
    EGLint found = 0;
    if (!egl().chooseConfig(display, wanted, &config, 1, &found) || found < 1)
      return fail("no OpenGL config (eglChooseConfig " + eglErrorText() + ")");
  }
  const EGLint attributes[] = {
      EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 3, EGL_CONTEXT_OPENGL_PROFILE_MASK,
      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  context = egl().createContext(display, config, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) return fail("no OpenGL 3.3 core context (eglCreateContext " + eglErrorText() + ")");
  if (!egl().makeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
    return fail("cannot make the context current (eglMakeCurrent " + eglErrorText() + ")");
  using GetString = const unsigned char* (*)(unsigned);
  const auto getString = reinterpret_cast<GetString>(eglProc("glGetString"));
  const unsigned char* renderer = getString ? getString(kGlRenderer) : nullptr;
  const std::string name = renderer ? reinterpret_cast<const char*>(renderer) : "unknown renderer";
  return std::make_unique<EglHost>(display, context, "egl " + kind + ": " + name);
}

std::unique_ptr<OffscreenHost> tryDisplay(EGLenum platform, void* nativeDisplay, const std::string& kind,
                                          std::vector<std::string>& reasons) {
  const auto getPlatformDisplay = eglFunction<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  if (!getPlatformDisplay) {
    reasons.push_back(kind + ": no eglGetPlatformDisplayEXT");
    return nullptr;
  }
  EGLDisplay display = getPlatformDisplay(platform, nativeDisplay, nullptr);
  if (display == EGL_NO_DISPLAY) {
    reasons.push_back(kind + ": no display (" + eglErrorText() + ")");
    return nullptr;
  }
  EGLint major = 0, minor = 0;
  if (!egl().initialize(display, &major, &minor)) {
    reasons.push_back(kind + ": eglInitialize failed (" + eglErrorText() + ")");
    return nullptr;
  }
  std::string reason;
  auto host = makeHost(display, kind, reason);
  if (!host) reasons.push_back(reason);
  return host;
}

// A GPU's EGL device needs a kernel device node: one in /dev/dri (Mesa's drivers, NVIDIA's open one) or
// NVIDIA's control node. Looked for first, so that without one `auto` loads no EGL vendor (the vendor and
// DRM libraries cost a snapshot more than they would save on llvmpipe).
bool gpuDeviceNodeExists() {
  if (access("/dev/nvidiactl", F_OK) == 0) return true;
  DIR* dri = opendir("/dev/dri");
  if (!dri) return false;
  bool found = false;
  while (const dirent* entry = readdir(dri)) found = found || entry->d_name[0] != '.';
  closedir(dri);
  return found;
}

}  // namespace

bool eglHardwareDeviceExists() {
  if (!gpuDeviceNodeExists()) return false;
  for (const Device& device : listDevices())
    if (device.hardware) return true;
  return false;
}

std::unique_ptr<OffscreenHost> createEglHost() {
  const BackendClaim creating(Backend::Egl);  // refused before any context is made; the host takes its own
  std::vector<std::string> reasons;
  const std::vector<Device> devices = listDevices();
  if (devices.empty()) reasons.emplace_back("no EGL device");
  for (const Device& device : devices)
    if (auto host =
            tryDisplay(EGL_PLATFORM_DEVICE_EXT, device.handle, device.hardware ? "device" : "software device", reasons))
      return host;
  if (hasExtension(clientExtensions(), "EGL_MESA_platform_surfaceless")) {
    if (auto host = tryDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "surfaceless", reasons)) return host;
  } else {
    reasons.emplace_back("no EGL_MESA_platform_surfaceless");
  }
  std::string why;
  for (const std::string& reason : reasons) why += (why.empty() ? "" : "; ") + reason;
  const char* client = clientExtensions();
  if (client == nullptr || *client == '\0') why = "libEGL found no EGL vendor library (Debian: libegl-mesa0)";
  throw SystemError("EGL cannot make an OpenGL 3.3 core context: " + why);
}

}  // namespace quatview
