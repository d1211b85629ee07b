#include "cli/checks.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "core/error.h"
#include "core/files.h"
#include "image/image_sink.h"
#include "render/renderer.h"
#include "verify/horn.h"

namespace quatview {
namespace {

// A frame over the memory budget is refused before any GL work (llvmpipe would fail or crash allocating it).
void requireFrameBudget(int width, int height, std::uint64_t bytes, std::uint64_t budget) {
  if (bytes > budget)
    throw InputError("", "--size",
                     std::to_string(width) + "x" + std::to_string(height) + " needs " + std::to_string(bytes) +
                         " bytes of frame memory, more than the limit of " + std::to_string(budget) +
                         " (--max-frame-bytes)");
}

// An image file must end in one of `allowed` (".png", ".pfm"): the format follows the extension.
void requireExtension(const std::string& flag, const std::string& path, const std::vector<std::string>& allowed,
                      const std::string& why = "", const char* verb = "writes") {
  const std::string extension = lowerExtension(path);
  if (std::find(allowed.begin(), allowed.end(), extension) != allowed.end()) return;
  std::string formats, list;
  for (std::size_t i = 0; i < allowed.size(); ++i) {
    const char* separator = i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ";
    std::string format = allowed[i].substr(1);
    for (char& c : format) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    formats += separator + (format == "WEBP" ? std::string("WebP") : format);
    list += separator + allowed[i];
  }
  throw InputError("", flag,
                   std::string("quatview ") + verb + " " + formats + " here: \"" + path + "\" " +
                       (extension.empty() ? "has no extension" : "has the extension " + extension) + " (give it " +
                       list + why + ")");
}

// Outputs must be writable (a regular file or a new name in an existing folder) and name no input of the
// command nor each other.
void checkFiles(const std::vector<NamedFile>& inputs, const std::vector<NamedFile>& outputs) {
  std::vector<std::pair<const NamedFile*, PathIdentity>> known;
  for (const NamedFile& input : inputs)
    if (!input.path.empty() && input.path != kStandardStream) known.emplace_back(&input, PathIdentity::of(input.path));
  for (const NamedFile& output : outputs) {
    if (output.path.empty() || output.path == kStandardStream) continue;  // "-": standard output (render -o only)
    try {
      requireOutputPath(output.path);
    } catch (const InputError& e) {
      throw InputError(e.path(), output.what, e.reason());
    }
    PathIdentity id = PathIdentity::of(output.path);
    for (const auto& [other, otherId] : known)
      if (id.sameFileAs(otherId))
        throw InputError("", output.what,
                         (output.frame ? "frame \"" : "\"") + output.path + "\" is the same file as " + other->what +
                             " \"" + other->path + "\"; refusing to overwrite it");
    // The frames of one pattern are distinct names; only a file of its own is compared with the frames.
    if (!output.frame) known.emplace_back(&output, std::move(id));
  }
}

// --bits 16 where the values are floats and the PNG is the float pass: coordinates and normals, single renders.
void requireBits(const RenderOptions& o) {
  if (o.bits != 16) return;
  if (o.sequence()) throw InputError("", "--bits", "16 is for single renders; a sequence writes 8-bit PNG frames");
  const Shading shading = o.view.shading;
  if (shading == Shading::Coordinates && lowerExtension(o.output) == ".pfm")
    throw InputError("", "--bits", "is the depth of a PNG's samples; -o " + o.output + " writes 32-bit floats");
  if (shading == Shading::Coordinates || shading == Shading::Normals) return;
  throw InputError("", "--bits",
                   "16 is for --shading coordinates or normals, whose values are floats; --shading " +
                       std::string(enumName(kShadingInfo, shading)) +
                       (shading == Shading::Silhouette ? " is 0 or 1 per pixel, exact in 8 bits"
                                                       : " is drawn as 8-bit sRGB colour"));
}

// `render`: the render command, whose -o may also be "-" or a .webp (a thumbnail is a PNG file: a
// watchdog could cut a stream short, and the thumbnailer convention is PNG).
void checkRenderFiles(const RenderOptions& o, bool render) {
  const RenderFiles files = renderFiles(o);
  checkFiles(files.inputs, files.outputs);
  if (!o.depth.empty()) requireExtension("--depth", o.depth, {".pfm"});
  if (render && o.output == kStandardStream) return;  // runRender refuses a terminal
  const bool coordinates = o.view.shading == Shading::Coordinates;
  std::vector<std::string> formats{".png"};
  if (coordinates && !o.sequence()) formats.emplace_back(".pfm");
  if (render) formats.emplace_back(".webp");
  requireExtension("-o", o.output, formats,
                   o.sequence()   ? "; a sequence is PNG frames or one animated WebP"
                   : !coordinates ? "; .pfm is for --shading coordinates"
                                  : "");
}

}  // namespace

RenderFiles renderFiles(const RenderOptions& o) {
  RenderFiles files;
  const auto input = [&](const char* what, const std::string& path) {
    if (!path.empty() && path != kStandardStream) files.inputs.push_back({what, path});
  };
  input("MODEL", o.model);
  input("--keyframes", o.keyframes);
  if (o.light.environment.kind == EnvironmentSource::Kind::HdrFile) input("--environment", o.light.environment.path);
  if (o.output != kStandardStream && !o.output.empty()) {
    if (o.sequence() && imageFormat(o.output) != ImageFormat::Webp) {
      const int frames = o.motion.fps > 0 ? 1 : sequenceFrameCount(o);
      for (int k = 0; k < frames; ++k) files.outputs.push_back({"-o", framePath(o.output, k), true});
    } else {
      files.outputs.push_back({"-o", o.output});
    }
  }
  if (!o.depth.empty() && o.depth != kStandardStream) files.outputs.push_back({"--depth", o.depth});
  return files;
}

void checkCommand(RenderOptions& o, ParseState& state) {
  if (o.output.empty()) throw InputError("", "-o", "render needs an output file: -o OUT.png");
  if (!o.keyframes.empty() && o.turntable) throw InputError("", "--turntable", "cannot be combined with --keyframes");
  if (!o.keyframes.empty() && state.rotated())
    throw InputError("", "--keyframes", "the track sets the orientation; drop --orientation/--axis-angle");
  const bool animated = !o.motion.animation.empty();
  if (!o.keyframes.empty() && !o.frames && o.motion.fps <= 0) throw InputError("", "--keyframes", "needs --frames N");
  if (o.frames && o.keyframes.empty() && !animated)
    throw InputError("", "--frames", "needs --keyframes KEYS.json or --animation N");
  if ((o.motion.timeGiven || o.motion.fps > 0) && !animated)
    throw InputError("", o.motion.fps > 0 ? "--fps" : "--time", "needs --animation N|NAME");
  if (o.motion.fps > 0 && (o.frames || o.turntable))
    throw InputError("", "--fps", "sets the frame count from the animation; drop --frames/--turntable");
  if (o.motion.timeGiven && o.sequence())
    throw InputError("", "--time", "is for a single frame; a sequence samples the animation itself");
  if (o.frames && o.turntable) throw InputError("", "--frames", "cannot be combined with --turntable N (N frames)");
  if (state.has("--axis") && !o.turntable) throw InputError("", "--axis", "is the --turntable axis; add --turntable N");
  if (state.has("--elevation") && !o.turntable)
    throw InputError("", "--elevation", "raises the camera over a turntable; add --turntable N");
  if (state.has("--elevation") && state.has("--axis"))
    throw InputError("", "--elevation", "turns the model about the view's vertical; drop --axis");
  if (o.sequence() && !o.depth.empty()) throw InputError("", "--depth", "is for single renders, not sequences");
  const bool measuring = o.view.shading == Shading::Coordinates;
  requireFrameBudget(o.width, o.height,
                     frameBytes(o.width, o.height, !measuring, measuring || !o.depth.empty(), kWantedSamples),
                     o.maxFrameBytes);
  const bool toStdout = o.output == kStandardStream;
  const bool webp = imageFormat(o.output) == ImageFormat::Webp;
  if (webp && o.bits == 16) throw InputError("", "--bits", "16 writes a 16-bit PNG; a WebP has 8 bits a channel");
  if (o.sequence() && !toStdout && !webp && !isFramePattern(o.output))
    throw InputError(
        "", "-o",
        "\"" + o.output + "\" needs one frame number conversion for a sequence, e.g. frame_%04d.png, or one .webp");
  // With --fps the count is known once the animation is loaded (RenderSession checks it then).
  if (toStdout && o.sequence() && o.motion.fps <= 0 && sequenceFrameCount(o) > 1)
    throw InputError("", "-o", oneImageOnStandardOutput(sequenceFrameCount(o)));
  if (o.depth == kStandardStream)
    throw InputError("", "--depth", "standard output takes -o's PNG only; give --depth a file, D.pfm");
  if (!o.picks.empty() && toStdout)
    throw InputError("", "--pick", "prints JSON lines on standard output; give -o a file");
  if (!o.picks.empty() && o.sequence()) throw InputError("", "--pick", "is for single renders, not sequences");
  for (const glm::ivec2& p : o.picks)
    if (p.x >= o.width || p.y >= o.height)
      throw InputError("", "--pick",
                       std::to_string(p.x) + "," + std::to_string(p.y) + " is outside the " + std::to_string(o.width) +
                           "x" + std::to_string(o.height) + " image");
  if (o.measure && o.picks.size() < 2) throw InputError("", "--measure", "needs two --pick pixels (or more, in pairs)");
  requireBits(o);
  checkRenderFiles(o, true);
}

void checkCommand(ThumbnailOptions& o, ParseState&) { checkRenderFiles(o.render, false); }

void checkCommand(VerifyOptions& o, ParseState& state) {
  if (!state.rotated())
    throw InputError("", "verify", "needs the requested orientation: --orientation W,X,Y,Z or --axis-angle X,Y,Z,DEG");
  if (o.image.empty() != o.depth.empty()) throw InputError("", "--image", "--image and --depth go together");
  if (o.image.empty()) {  // the measuring frame and a point pair per pixel
    const std::uint64_t pairs =
        static_cast<std::uint64_t>(o.width) * static_cast<std::uint64_t>(o.height) * sizeof(PointPair);
    requireFrameBudget(o.width, o.height, frameBytes(o.width, o.height, false, true) + pairs, o.maxFrameBytes);
    return;
  }
  requireExtension("--image", o.image, {".png", ".pfm"}, "", "reads");
  requireExtension("--depth", o.depth, {".pfm"}, "", "reads");
  // No outputs; the coordinates and the depth are two different images.
  if (sameFile(o.image, o.depth))
    throw InputError("", "--depth", "\"" + o.depth + "\" is the same file as --image \"" + o.image + "\"");
}

void checkCommand(ViewOptions& o, ParseState& state) {
  if (o.benchmark && o.replay.empty()) throw InputError("", "--benchmark", "needs --replay EVENTS.json to time");
  if (o.view.backgroundKind == BackgroundKind::None) {
    state.warnings.emplace_back("--background none: a window has no transparency; it shows the background colour");
    o.view.backgroundKind = BackgroundKind::Color;
  }
  checkFiles({{"MODEL", o.model}, {"--keyframes", o.keyframes}, {"--replay", o.replay}},
             {{"--record", o.record}, {"--screenshot", o.screenshot}});
  if (!o.screenshot.empty()) requireExtension("--screenshot", o.screenshot, {".png"});
}

void checkCommand(CompareCommandOptions& o, ParseState&) {
  checkFiles({{"ACTUAL", o.actual}, {"REFERENCE", o.reference}}, {{"--diff", o.diff}});
  if (!o.diff.empty()) requireExtension("--diff", o.diff, {".png"});
  if (o.metric.threshold && o.metric.metric != Metric::Ssim && *o.metric.threshold < 0)
    throw InputError("", "--threshold",
                     "must be 0-1 for --metric " + std::string(enumName(kMetricInfo, o.metric.metric)));
  if (o.metric.antiAliasing && o.metric.metric != Metric::Pixel)
    throw InputError("", "--anti-aliasing", "is for --metric pixel");
}

void checkCommand(AnimateOptions& o, ParseState&) {
  if (o.times.empty() == (o.frames == 0))
    throw InputError("", "animate", "needs one of --times T1,T2,... or --frames K");
}

void checkCommand(TestOptions& o, ParseState& state) {
  if (o.merge) {
    for (const char* flag : {"--baselines", "--update", "--jobs", "--shard"})
      if (state.has(flag)) throw InputError("", flag, "runs cases; --merge joins results written before");
    if (o.report.empty() && o.junit.empty() && o.json.empty())
      throw InputError("", "--merge", "needs somewhere to write: --report DIR, --junit FILE or --json FILE");
  } else if (!state.has("--shard")) {
    // GitLab's parallel jobs: CI_NODE_INDEX counts from 1, as --shard does.
    const char* index = std::getenv("CI_NODE_INDEX");
    const char* total = std::getenv("CI_NODE_TOTAL");
    if (index && total && *index && *total) {
      try {
        parseShard("CI_NODE_INDEX/CI_NODE_TOTAL", std::string(index) + "/" + total, o.shardIndex, o.shardTotal);
      } catch (const InputError& e) {
        throw InputError("", "CI_NODE_INDEX/CI_NODE_TOTAL", e.reason() + " (the default of --shard)");
      }
    }
  }
  if (!o.junit.empty()) requireExtension("--junit", o.junit, {".xml"});
  if (!o.json.empty()) requireExtension("--json", o.json, {".json"});
  std::vector<NamedFile> inputs{{"SUITE", o.suite}};
  for (const std::string& merged : o.merged) inputs.push_back({"--merge", merged});
  checkFiles(inputs, {{"--junit", o.junit}, {"--json", o.json}});
}

void checkCommand(InfoOptions&, ParseState&) {}
void checkCommand(ValidateOptions&, ParseState&) {}

}  // namespace quatview
