#pragma once
// The EGL host (egl_host.cpp), for the factory in offscreen_host.cpp.
#include <memory>

#include "host/offscreen_host.h"

namespace quatview {

// Whether EGL lists a hardware device (one Mesa does not mark EGL_MESA_device_software), without making
// a context. False, without asking EGL, when the machine has no GPU device node (/dev/dri, /dev/nvidiactl);
// false when libEGL has no vendor or no device enumeration.
bool eglHardwareDeviceExists();

// A 3.3 core context without a surface: on the first hardware device that makes one, else Mesa's software
// device, else Mesa's surfaceless platform. Throws SystemError naming what each attempt answered.
std::unique_ptr<OffscreenHost> createEglHost();

}  // namespace quatview
