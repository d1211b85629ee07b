// One process, one backend at a time (host/backend_claim.h): glad's pointers are process-global, so a host
// of another backend is refused while one lives, and allowed once it has ended; a renderer on the second
// backend then draws what the first drew. Needs EGL (scripts/setup.sh installs Mesa's).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include <glm/gtc/quaternion.hpp>

#include "core/error.h"
#include "gltf/gltf_loader.h"
#include "host/offscreen_host.h"
#include "image/image.h"
#include "render/renderer.h"

using namespace quatview;

namespace {

Image renderDefaultModel(Backend backend, float degrees) {
  static const LoadedScene loaded = loadGltf(QUATVIEW_DEFAULT_MODEL);
  const auto host = createOffscreenHost(backend);
  Renderer renderer(host->loader());
  renderer.setScene(loaded.scene);
  ViewSettings view;
  view.orientation = glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0));
  renderer.render(view, 96, 96);
  return renderer.readPixels();
}

TEST(BackendClaim, AnotherBackendIsRefusedWhileOneLives) {
  const auto osmesa = createOffscreenHost(Backend::Osmesa);
  EXPECT_EQ(osmesa->description().rfind("osmesa (", 0), 0u) << osmesa->description();
  try {
    createOffscreenHost(Backend::Egl);
    FAIL() << "an EGL host was made while an OSMesa host lives";
  } catch (const SystemError& e) {
    EXPECT_NE(std::string(e.what()).find("one process uses one OpenGL backend at a time"), std::string::npos)
        << e.what();
  }
  // The same backend twice is no conflict: the same entry points.
  EXPECT_NO_THROW(createOffscreenHost(Backend::Osmesa));
}

TEST(BackendClaim, TheOtherBackendMayStartOnceTheFirstHasEnded) {
  createOffscreenHost(Backend::Osmesa).reset();
  const auto egl = createOffscreenHost(Backend::Egl);
  EXPECT_EQ(egl->description().rfind("egl ", 0), 0u) << egl->description();
  EXPECT_THROW(createOffscreenHost(Backend::Osmesa), SystemError);
}

TEST(BackendClaim, OneProcessDrawsTheSamePixelsOnEitherBackend) {
  const Image osmesa = renderDefaultModel(Backend::Osmesa, 30);
  const Image egl = renderDefaultModel(Backend::Egl, 30);
  EXPECT_EQ(osmesa.rgba, egl.rgba);
  // The comparison can fail: 1 degree more is another picture.
  EXPECT_NE(osmesa.rgba, renderDefaultModel(Backend::Egl, 31).rgba);
}

}  // namespace
