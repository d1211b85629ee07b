#include "host/offscreen_host.h"

#include <mutex>
#include <string>

#include "core/error.h"
#include "host/backend_claim.h"
#include "host/egl_host.h"

namespace quatview {
namespace {

std::mutex claimMutex;
Backend claimedBackend = Backend::Auto;  // meaningful while claimCount > 0
int claimCount = 0;

}  // namespace

BackendClaim::BackendClaim(Backend backend) {
  const std::lock_guard<std::mutex> lock(claimMutex);
  if (claimCount > 0 && claimedBackend != backend)
    throw SystemError(std::string("cannot make an ") + backendName(backend) + " context while an " +
                      backendName(claimedBackend) + " context exists: one process uses one OpenGL backend at a time");
  claimedBackend = backend;
  ++claimCount;
}

BackendClaim::~BackendClaim() {
  const std::lock_guard<std::mutex> lock(claimMutex);
  --claimCount;
}

const char* backendName(Backend backend) { return enumName(kBackendInfo, backend); }

std::unique_ptr<OffscreenHost> createOffscreenHost(Backend backend) {
  switch (backend) {
    case Backend::Osmesa: return createOsmesaHost();
    case Backend::Egl: return createEglHost();
    case Backend::Auto: break;
  }
  // A GPU when there is one. On llvmpipe both backends draw the same pixels, and OSMesa costs less (no EGL
  // vendor, DRM or device enumeration to load: docs/PERFORMANCE.md, "Backends").
  return eglHardwareDeviceExists() ? createEglHost() : createOsmesaHost();
}

}  // namespace quatview
