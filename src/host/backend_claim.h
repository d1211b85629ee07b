#pragma once
// The one-backend rule of offscreen_host.h. The renderer loads every GL function into glad's process-global
// pointers from the host it is given (glad is generated without --mx); OSMesa's and EGL's entry points are
// different functions, so a second backend's renderer would redirect the first one's calls. Every live
// host holds a claim on its backend; a claim on another backend while one is held throws SystemError.
#include "host/offscreen_host.h"

namespace quatview {

class BackendClaim {
 public:
  explicit BackendClaim(Backend backend);
  ~BackendClaim();
  BackendClaim(const BackendClaim&) = delete;
  BackendClaim& operator=(const BackendClaim&) = delete;
};

}  // namespace quatview
