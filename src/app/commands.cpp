#include "app/commands.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <nlohmann/json.hpp>

#include "app/render_session.h"
#include "app/selector.h"
#include "core/error.h"
#include "core/files.h"
#include "core/rotation.h"
#include "image/image.h"
#include "render/renderer.h"
#include "render/view_camera.h"
#include "scene/gltf_loader.h"
#include "verify/horn.h"
#include "verify/pixel_orientation.h"

namespace quatview {
namespace {

LoadedScene loadModel(const std::string& model, const LoadOptions& load) {
  return loadModelWithWarnings(model.empty() ? defaultModelPath() : model, load);
}

Image readImage(const std::string& path, std::uint64_t maxBytes) {
  try {
    return readPng(path, maxBytes);
  } catch (const ImageError& e) {
    throw InputError(path, "", e.what());
  }
}

FloatImage readFloatImage(const std::string& path, std::uint64_t maxBytes) {
  try {
    return isPfmPath(path) ? readPfm(path, maxBytes) : readPngFloat(path, maxBytes);
  } catch (const ImageError& e) {
    throw InputError(path, "", e.what());
  }
}

// A quaternion as JSON: [w, x, y, z], as the text form prints it.
nlohmann::ordered_json wxyz(const glm::quat& q) { return {q.w, q.x, q.y, q.z}; }

}  // namespace

int runVerify(const VerifyOptions& options) {
  const LoadedScene loaded = loadModel(options.model, options.load);
  const Scene& scene = loaded.scene;
  ViewSettings view = options.view;
  if (!options.camera.empty())
    view.camera = resolveSelector(options.model.empty() ? defaultModelPath() : options.model, "--camera",
                                  options.camera, namesOf(scene.cameras), "camera");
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

LoadedScene loadModelWithWarnings(const std::string& path, const LoadOptions& options) {
  const StepTimer timer;
  LoadedScene loaded = loadGltf(path, options);
  for (const std::string& w : loaded.warnings) printWarning(path, w);
  const Scene& s = loaded.scene;
  timer.done("loaded " + shownInput(path) + ": " + std::to_string(s.nodes.size()) + " nodes, " +
             std::to_string(s.meshes.size()) + " meshes, " + std::to_string(s.drawnVertexCount()) + " vertices, " +
             std::to_string(s.drawnTriangleCount()) + " triangles, " + std::to_string(s.materials.size()) +
             " materials, " + std::to_string(s.textures.size()) + " textures, " + std::to_string(s.animations.size()) +
             " animations");
  return loaded;
}

void writeImageOrThrow(const std::string& path, const Image& image) {
  try {
    if (path == kStandardStream)
      writeStandardOutput(encodePng(image));  // SystemError when the write fails
    else
      writePng(path, image);
  } catch (const ImageError& e) {
    throw SystemError(path + ": cannot write: " + e.what());  // exit 3
  }
}

int runRender(const RenderOptions& options) {
  if (options.output == kStandardStream && ::isatty(STDOUT_FILENO))
    throw InputError("", "-o",
                     "- writes the PNG to standard output, which is a terminal; redirect it (> out.png) or pipe it");
  RenderSession session(RenderSession::Jobs::One);
  session.renderJob(options);
  for (const RenderSession::Failure& failure : session.collect(true)) std::rethrow_exception(failure.error);
  return kExitOk;
}

int runCompare(const CompareCommandOptions& options) {
  const Image actual = readImage(options.actual, options.maxImageBytes);
  const Image reference = readImage(options.reference, options.maxImageBytes);
  if (actual.width != reference.width || actual.height != reference.height)
    throw InputError(options.actual, "",
                     "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) +
                         " differs from the reference's " + std::to_string(reference.width) + "x" +
                         std::to_string(reference.height) + " (" + options.reference + ")");
  const CompareResult result = compareImages(actual, reference, options.compare);
  if (!options.diff.empty()) writeImageOrThrow(options.diff, makeDiffImage(actual, reference, options.compare));
  if (options.json) {
    nlohmann::ordered_json j;
    j["differingPixels"] = result.differingPixels;
    j["totalPixels"] = result.totalPixels;
    j["differingFraction"] = result.differingFraction;
    j["tolerance"] = options.compare.channelTolerance;
    j["maxFraction"] = options.compare.maxDifferingFraction;
    j["maxChannelDifference"] = result.maxChannelDifference;
    j["rmse"] = result.rmse;
    j["psnr"] = std::isinf(result.psnr) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(result.psnr);
    j["result"] = result.matches ? "match" : "differ";
    if (!options.diff.empty()) j["diffImage"] = options.diff;
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << formatCompareResult(result, options.compare);
    if (!options.diff.empty()) std::cout << "diff image: " << options.diff << "\n";
  }
  return result.matches ? kExitOk : kExitDiffer;
}

}  // namespace quatview
