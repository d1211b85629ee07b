// quatview verify: render (or read) the coordinates pass and recover the orientation from the pixels.
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands/commands.h"
#include "commands/node_choices.h"
#include "commands/render_session.h"
#include "commands/selector.h"
#include "core/error.h"
#include "core/rotation.h"
#include "image/float_image.h"
#include "image/image_sink.h"
#include "image/pfm.h"
#include "image/png.h"
#include "render/renderer.h"
#include "render/view_camera.h"
#include "verify/horn.h"
#include "verify/pixel_orientation.h"

namespace quatview {
namespace {

FloatImage readFloatImage(const std::string& path, std::uint64_t maxBytes) {
  try {
    return imageFormat(path) == ImageFormat::Pfm ? readPfm(path, maxBytes) : readPngFloat(path, maxBytes);
  } catch (const ImageError& e) {
    throw InputError(path, "", e.what());
  }
}

// A quaternion as JSON: [w, x, y, z], as the text form prints it.
nlohmann::ordered_json wxyz(const glm::quat& q) { return {q.w, q.x, q.y, q.z}; }

}  // namespace

int runVerify(const VerifyOptions& options) {
  const LoadedScene loaded = loadModelWithWarnings(options.model, options.load);
  const Scene& scene = loaded.scene;
  ViewSettings view = options.view;
  if (!options.camera.empty())
    view.camera = resolveSelector(options.model, "--camera", options.camera, namesOf(scene.cameras), "camera");
  if (!options.variant.empty())
    view.variant =
        resolveSelector(options.model, "--variant", options.variant, namesOf(scene.variants), "material variant");
  applyNodeChoices(options.model, options.nodes, scene, view);  // no --frame-node: the model's framing is measured
  FloatImage coordinates, depth;
  std::string drawnBy;  // the host's description, when verify renders
  if (!options.image.empty()) {
    coordinates = readFloatImage(options.image, options.maxImageBytes);
    depth = readFloatImage(options.depth, options.maxImageBytes);
    // The measurement keeps a point pair per covered pixel: bounded by the same budget.
    const std::uint64_t pairBytes = static_cast<std::uint64_t>(coordinates.width) *
                                    static_cast<std::uint64_t>(coordinates.height) * sizeof(PointPair);
    if (pairBytes > options.maxImageBytes)
      throw InputError(options.image, "",
                       "measuring " + std::to_string(coordinates.width) + "x" + std::to_string(coordinates.height) +
                           " pixels needs up to " + std::to_string(pairBytes) + " bytes, more than the limit of " +
                           std::to_string(options.maxImageBytes) + " (--max-image-bytes)");
  } else {
    const auto host = createRenderHost(options.backend);
    drawnBy = host->description();
    Renderer renderer(host->loader());
    requireSupportedSize(*host, renderer, options.width, options.height);
    renderer.setScene(scene);
    MeasuredFrame frame = renderer.renderMeasured(view, options.width, options.height);
    coordinates = std::move(frame.coordinates);
    depth = std::move(frame.depth);
  }
  // The camera the pixels were drawn with, split about the turn (render/view_camera.h).
  const ViewCamera drawn =
      viewCamera(scene, restPose(scene), scene.framing, view, coordinates.width, coordinates.height);
  PixelCamera camera;
  camera.bounds = scene.framing.bounds;
  camera.beforeTurn = drawn.beforeTurn;
  camera.afterTurn = drawn.afterTurn;
  camera.projection = drawn.projection;
  camera.orthographic = drawn.orthographic;
  PixelOrientation measured;
  try {
    measured = orientationFromPixels(coordinates, depth, camera);
  } catch (const std::invalid_argument& e) {
    throw InputError(options.image, "", e.what());
  }
  const glm::quat recovered(measured.rotation);
  const AxisAngle axisAngle = toAxisAngle(recovered);
  const double error = glm::degrees(static_cast<double>(angleBetween(recovered, options.view.orientation)));
  const bool matches = error <= options.maxErrorDegrees;
  if (options.json) {
    nlohmann::ordered_json j;
    if (!drawnBy.empty()) j["backend"] = drawnBy;
    j["requested"] = wxyz(options.view.orientation);
    j["recovered"] = wxyz(recovered);
    j["recoveredAxisAngle"] = {{"axis", {axisAngle.axis.x, axisAngle.axis.y, axisAngle.axis.z}},
                               {"degrees", glm::degrees(static_cast<double>(axisAngle.radians))}};
    j["pixels"] = measured.pixels;
    j["rmsResidual"] = measured.rmsResidual;
    j["conditioning"] = measured.conditioning;
    j["errorDegrees"] = error;
    j["allowedDegrees"] = options.maxErrorDegrees;
    j["result"] = matches ? "match" : "differ";
    std::cout << j.dump(2) << "\n";
    return matches ? kExitOk : kExitDiffer;
  }
  char line[256];
  if (!drawnBy.empty()) std::printf("backend: %s\n", drawnBy.c_str());
  std::printf("requested: %s\n", formatWxyz(options.view.orientation).c_str());
  std::printf("recovered: %s\n", formatWxyz(recovered).c_str());
  std::snprintf(line, sizeof line, "recovered axis-angle: %.6f,%.6f,%.6f,%.6f deg", axisAngle.axis.x, axisAngle.axis.y,
                axisAngle.axis.z, glm::degrees(static_cast<double>(axisAngle.radians)));
  std::printf("%s\n", line);
  std::printf("pixels: %zu, rms residual: %.3g scene units, conditioning: %.3g\n", measured.pixels,
              measured.rmsResidual, measured.conditioning);
  std::printf("error: %.6f deg (allowed %.6g)\nresult: %s\n", error, options.maxErrorDegrees,
              matches ? "match" : "differ");
  return matches ? kExitOk : kExitDiffer;
}

}  // namespace quatview
