#include "app/commands.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <future>
#include <iostream>
#include <limits>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/keyframe_file.h"
#include "app/selector.h"
#include "app/sequence.h"
#include "core/error.h"
#include "core/rotation.h"
#include "host/offscreen_host.h"
#include "image/image.h"
#include "image/png_write_queue.h"
#include "render/environment.h"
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

// The size asked for against what the context can draw (known only once it exists): exit 2, naming the
// maximum, rather than an incomplete framebuffer.
void requireSupportedSize(const OffscreenHost& host, const Renderer& renderer, int width, int height) {
  const RenderLimits& limits = renderer.limits();
  // A host reports 0 for a limit it does not know or set (EGL); the framebuffer limits always bind.
  const int maxWidth = host.maxWidth() > 0 ? std::min(host.maxWidth(), limits.maxWidth) : limits.maxWidth;
  const int maxHeight = host.maxHeight() > 0 ? std::min(host.maxHeight(), limits.maxHeight) : limits.maxHeight;
  if (width > maxWidth || height > maxHeight)
    throw InputError("", "--size",
                     std::to_string(width) + "x" + std::to_string(height) +
                         " is larger than this OpenGL implementation draws (at most " + std::to_string(maxWidth) + "x" +
                         std::to_string(maxHeight) + ")");
}

// The option parser checked the extensions (any case); the format follows them.
bool isPfm(const std::string& path) {
  if (path.size() < 4) return false;
  std::string extension = path.substr(path.size() - 4);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension == ".pfm";
}

// Float images go to PFM or 16-bit PNG; a failure to write is the system's (exit 3).
template <typename Write>
void writeOrThrow(const std::string& path, Write write) {
  try {
    write();
  } catch (const ImageError& e) {
    throw SystemError(path + ": cannot write: " + e.what());
  }
}

// The coordinates as an image file: PFM (RGB floats, NaN where empty), 16-bit or 8-bit PNG (RGBA).
void writeCoordinates(const std::string& path, const FloatImage& coordinates, int bits) {
  if (isPfm(path)) {
    FloatImage rgb(coordinates.width, coordinates.height, 3);
    for (std::size_t i = 0; i < static_cast<std::size_t>(coordinates.width) * coordinates.height; ++i)
      for (int c = 0; c < 3; ++c)
        rgb.data[i * 3 + c] =
            coordinates.data[i * 4 + 3] > 0 ? coordinates.data[i * 4 + c] : std::numeric_limits<float>::quiet_NaN();
    writeOrThrow(path, [&] { writePfm(path, rgb); });
  } else if (bits == 16) {
    writeOrThrow(path, [&] { writePng16(path, coordinates); });
  } else {
    Image image(coordinates.width, coordinates.height);
    for (std::size_t i = 0; i < coordinates.data.size(); ++i)
      image.rgba[i] = static_cast<std::uint8_t>(std::lround(std::clamp(coordinates.data[i], 0.0f, 1.0f) * 255.0f));
    writeImageOrThrow(path, image);
  }
}

// One image: the lit picture (or another shading mode), or the measuring pass for coordinates.
void writeSingleRender(const RenderOptions& options, Renderer& renderer) {
  const bool measuring = options.view.shading == Shading::Coordinates;
  if (measuring || !options.depth.empty()) {
    const MeasuredFrame frame = renderer.renderMeasured(options.view, options.width, options.height);
    if (measuring) writeCoordinates(options.output, frame.coordinates, options.bits);
    if (!options.depth.empty()) writeOrThrow(options.depth, [&] { writePfm(options.depth, frame.depth); });
    if (measuring) return;
  }
  renderer.render(options.view, options.width, options.height);
  writeImageOrThrow(options.output, renderer.readPixels());
}

FloatImage readFloatImage(const std::string& path, std::uint64_t maxBytes) {
  try {
    return isPfm(path) ? readPfm(path, maxBytes) : readPngFloat(path, maxBytes);
  } catch (const ImageError& e) {
    throw InputError(path, "", e.what());
  }
}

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
    const auto host = createOffscreenHost(options.backend);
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

std::string defaultModelPath() { return QUATVIEW_DEFAULT_MODEL; }

LoadedScene loadModelWithWarnings(const std::string& path, const LoadOptions& options) {
  LoadedScene loaded = loadGltf(path, options);
  for (const std::string& w : loaded.warnings) printWarning(path, w);
  return loaded;
}

void writeImageOrThrow(const std::string& path, const Image& image) {
  writeOrThrow(path, [&] { writePng(path, image); });
}

void printWarning(const std::string& path, const std::string& text) {
  std::cerr << messageLine("quatview: warning: ", (path.empty() ? "" : path + ": ") + text) << "\n";
}

int runRender(const RenderOptions& options) {
  // Bad input is reported before any GL work: the track first, the model while the context is made.
  std::optional<KeyframeTrack> track;
  if (!options.keyframes.empty()) {
    std::vector<std::string> warnings;
    track = readKeyframes(options.keyframes, warnings);
    for (const std::string& w : warnings) printWarning(options.keyframes, w);
  }

  // Load the model and the environment on the second core while this one makes the context and
  // compiles the shaders.
  auto loading = std::async(std::launch::async, loadModel, options.model, options.load);
  auto lighting = std::async(std::launch::async, [&options] { return loadEnvironment(options.light.environment); });
  std::unique_ptr<OffscreenHost> host;
  std::unique_ptr<Renderer> renderer;
  try {
    host = createOffscreenHost(options.backend);
    renderer = std::make_unique<Renderer>(host->loader());
  } catch (const SystemError&) {
    loading.get();  // a bad file is reported before a missing GL
    lighting.get();
    throw;
  }
  const LoadedScene loaded = loading.get();
  const Scene& scene = loaded.scene;
  renderer->setEnvironment(lighting.get());
  const std::string modelPath = options.model.empty() ? defaultModelPath() : options.model;
  ViewSettings view = options.view;
  if (!options.motion.camera.empty())
    view.camera = resolveSelector(modelPath, "--camera", options.motion.camera, namesOf(scene.cameras), "camera");
  const int animation =
      options.motion.animation.empty()
          ? -1
          : resolveSelector(modelPath, "--animation", options.motion.animation, namesOf(scene.animations), "animation");
  requireSupportedSize(*host, *renderer, options.width, options.height);
  renderer->setScene(scene);
  if (animation >= 0) renderer->setFraming(animationFraming(scene, animation));

  const Animation* played = animation >= 0 ? &scene.animations[static_cast<std::size_t>(animation)] : nullptr;
  if (!options.sequence()) {
    if (played)
      renderer->setPose(poseAt(scene, animation, options.motion.timeGiven ? options.motion.time : played->start));
    RenderOptions single = options;
    single.view = view;
    writeSingleRender(single, *renderer);
    return kExitOk;
  }
  const int count = sequenceFrameCount(options, played ? played->duration() : 0.0);
  const std::vector<glm::quat> orientations = sequenceOrientations(options, track ? &*track : nullptr, count);
  const std::vector<double> times = played ? sequenceTimes(options, *played, count) : std::vector<double>{};
  // One context, one load: frame k+1 renders while frame k is encoded on the other core.
  const bool progress = isatty(STDERR_FILENO);
  PngWriteQueue queue;
  try {
    for (int k = 0; k < count; ++k) {
      const auto i = static_cast<std::size_t>(k);
      view.orientation = orientations[i];
      if (played) renderer->setPose(poseAt(scene, animation, times[i]));
      renderer->render(view, options.width, options.height);
      const std::string path = framePath(options.output, k);
      queue.push(path, renderer->readPixels());
      std::cout << path << " " << formatWxyz(orientations[i]);
      if (played) std::cout << " t=" << times[i];
      std::cout << "\n";
      if (progress) std::cerr << "\rquatview: frame " << (k + 1) << "/" << count << std::flush;
    }
    queue.finish();
  } catch (const ImageError& e) {
    if (progress) std::cerr << "\n";
    throw SystemError(std::string(e.what()));  // "PATH: reason"
  }
  if (progress) std::cerr << "\n";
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
  std::cout << formatCompareResult(result, options.compare);
  if (!options.diff.empty()) {
    writeImageOrThrow(options.diff, makeDiffImage(actual, reference, options.compare));
    std::cout << "diff image: " << options.diff << "\n";
  }
  return result.matches ? kExitOk : kExitDiffer;
}

}  // namespace quatview
