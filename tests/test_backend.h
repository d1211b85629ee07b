#pragma once
// The backend the in-process render tests draw on: QUATVIEW_TEST_BACKEND=osmesa|egl|auto in the
// environment (docs/TESTING.md, "Backends"), OSMesa by default.
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "host/offscreen_host.h"

namespace quatview::test {

inline std::unique_ptr<OffscreenHost> createTestHost() {
  const char* chosen = std::getenv("QUATVIEW_TEST_BACKEND");
  const std::string name = chosen ? chosen : "osmesa";
  for (Backend backend : {Backend::Osmesa, Backend::Egl, Backend::Auto})
    if (name == backendName(backend)) return createOffscreenHost(backend);
  throw std::invalid_argument("QUATVIEW_TEST_BACKEND=" + name + " is not osmesa, egl or auto");
}

}  // namespace quatview::test
