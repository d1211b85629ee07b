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
#include "app/sequence.h"
#include "core/error.h"
#include "core/rotation.h"
#include "host/offscreen_host.h"
#include "image/image.h"
#include "image/png_write_queue.h"
#include "render/renderer.h"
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
  // OSMesa reports 0 for a limit it does not know; the framebuffer limits always bind.
  const int maxWidth = host.maxWidth() > 0 ? std::min(host.maxWidth(), limits.maxWidth) : limits.maxWidth;
  const int maxHeight = host.maxHeight() > 0 ? std::min(host.maxHeight(), limits.maxHeight) : limits.maxHeight;
  if (width > maxWidth || height > maxHeight)
    throw InputError("", "--size",
                     std::to_string(width) + "x" + std::to_string(height) +
                         " is larger than this OpenGL implementation draws (at most " + std::to_string(maxWidth) + "x" +
                         std::to_string(maxHeight) + ")");
}

std::string vec3Text(const glm::vec3& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%.6g, %.6g, %.6g", v.x, v.y, v.z);
  return text;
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
  PixelCamera camera{loaded.scene.bounds, loaded.scene.boundingSphere, options.view.projection, options.view.zoom,
                     options.view.pan};
  FloatImage coordinates, depth;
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
    const auto host = createOsmesaHost();
    Renderer renderer(host->loader());
    requireSupportedSize(*host, renderer, options.width, options.height);
    renderer.setScene(loaded.scene);
    MeasuredFrame frame = renderer.renderMeasured(options.view, options.width, options.height);
    coordinates = std::move(frame.coordinates);
    depth = std::move(frame.depth);
  }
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
  const std::vector<glm::quat> orientations = sequenceOrientations(options, track ? &*track : nullptr);

  // Load the model on the second core while this one makes the context and compiles the shaders.
  auto loading = std::async(std::launch::async, loadModel, options.model, options.load);
  std::unique_ptr<OffscreenHost> host;
  std::unique_ptr<Renderer> renderer;
  try {
    host = createOsmesaHost();
    renderer = std::make_unique<Renderer>(host->loader());
  } catch (const SystemError&) {
    loading.get();  // a bad file is reported before a missing GL
    throw;
  }
  const LoadedScene loaded = loading.get();
  requireSupportedSize(*host, *renderer, options.width, options.height);
  renderer->setScene(loaded.scene);

  if (!options.sequence()) {
    writeSingleRender(options, *renderer);
    return kExitOk;
  }
  // One context, one load: frame k+1 renders while frame k is encoded on the other core.
  const bool progress = isatty(STDERR_FILENO);
  PngWriteQueue queue;
  ViewSettings view = options.view;
  const int count = static_cast<int>(orientations.size());
  try {
    for (int k = 0; k < count; ++k) {
      view.orientation = orientations[k];
      renderer->render(view, options.width, options.height);
      const std::string path = framePath(options.output, k);
      queue.push(path, renderer->readPixels());
      std::cout << path << " " << formatWxyz(orientations[k]) << "\n";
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

int runInfo(const InfoOptions& options) {
  const std::string path = options.model.empty() ? defaultModelPath() : options.model;
  const LoadedScene loaded = loadModel(options.model, options.load);
  const Scene& s = loaded.scene;
  std::size_t primitives = 0;
  for (const Mesh& m : s.meshes) primitives += m.primitives.size();
  const BoundingSphere& sphere = s.boundingSphere;

  if (options.json) {
    nlohmann::ordered_json j;
    j["file"] = path;
    j["scenes"] = s.stats.sceneCount;
    j["scene"] = {{"index", s.sceneIndex}, {"name", s.name}};
    j["nodes"] = s.nodes.size();
    j["meshes"] = s.meshes.size();
    j["primitives"] = primitives;
    j["skippedPrimitives"] = s.stats.skippedPrimitives;
    j["vertices"] = s.drawnVertexCount();
    j["triangles"] = s.drawnTriangleCount();
    j["materials"] = s.materials.size();
    j["textures"] = s.textures.size();
    j["animations"] = s.stats.animationCount;
    if (!s.bounds.empty()) {
      j["bounds"] = {{"min", {s.bounds.min.x, s.bounds.min.y, s.bounds.min.z}},
                     {"max", {s.bounds.max.x, s.bounds.max.y, s.bounds.max.z}}};
    } else {
      j["bounds"] = nullptr;
    }
    j["boundingSphere"] = {{"center", {sphere.center.x, sphere.center.y, sphere.center.z}}, {"radius", sphere.radius}};
    std::cout << j.dump(2) << "\n";
    return kExitOk;
  }
  std::cout << "file: " << path << "\n"
            << "scenes: " << s.stats.sceneCount
            << " (drawn: " << (s.sceneIndex < 0 ? "none, all root nodes" : std::to_string(s.sceneIndex))
            << (s.name.empty() ? "" : " \"" + s.name + "\"") << ")\n"
            << "nodes: " << s.nodes.size() << " (" << s.drawnNodes.size() << " drawn with a mesh)\n"
            << "meshes: " << s.meshes.size() << "\n"
            << "primitives: " << primitives;
  if (s.stats.skippedPrimitives)
    std::cout << " (" << s.stats.skippedPrimitives << " skipped: points, lines or no POSITION)";
  std::cout << "\n"
            << "vertices: " << s.drawnVertexCount() << " (drawn)\n"
            << "triangles: " << s.drawnTriangleCount() << " (drawn)\n"
            << "materials: " << s.materials.size() << "\n"
            << "textures: " << s.textures.size() << "\n"
            << "animations: " << s.stats.animationCount << "\n";
  if (!s.bounds.empty())
    std::cout << "bounds: min (" << vec3Text(s.bounds.min) << ") max (" << vec3Text(s.bounds.max) << ")\n";
  else
    std::cout << "bounds: empty\n";
  std::cout << "bounding sphere: centre (" << vec3Text(sphere.center) << ") radius " << sphere.radius << "\n";
  return kExitOk;
}

}  // namespace quatview
