#pragma once
// Command-line parsing, apart from the work: argv -> one command's options with every value checked.
// Defaults live in one place (the structs below); the help text is generated from the same option table
// (option_table.h). The parser's parts: values.h (one value), option_table.cpp (the flags), checks.h (what
// the flags of one command must agree on, and its files), help.cpp (the help text).
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "cli/messages.h"
#include "core/framing.h"
#include "core/orbit.h"
#include "gltf/load_options.h"
#include "host/offscreen_host.h"
#include "ibl/environment_source.h"
#include "image/compare.h"
#include "image/metrics.h"
#include "render/renderer.h"
#include "render/view_settings.h"

namespace quatview {

// The light a lit picture is made with: `--environment FILE.hdr|none` (default: the bundled studio).
struct LightOptions {
  EnvironmentSource environment;
};

// The file's own motion and views, chosen by index or name (resolved against the loaded scene).
struct MotionOptions {
  std::string animation;  // --animation N|NAME: "" for none (render) / the first (view, animate)
  double time = 0.0;      // --time T, seconds
  bool timeGiven = false;
  double fps = 0.0;     // --fps F: frames at 1/F s over the animation (instead of --frames)
  std::string camera;   // --camera N|NAME: look through the file's camera
  std::string variant;  // --variant N|NAME: draw the file's material variant (KHR_materials_variants)
};

// The outline's choices of nodes, by index or name (resolved against the loaded scene; docs/CLI.md):
// what is drawn (a hidden node hides its subtree, an isolated node's subtree is drawn alone) and the
// part the camera is fitted to.
struct NodeChoices {
  std::vector<std::string> hide;  // --hide N|NAME (repeatable)
  std::string isolate;            // --isolate N|NAME
  std::string frame;              // --frame-node N|NAME: fit the view to that node's subtree
};

// Every model path below is a path: the parser puts the bundled default model where none is given.
struct RenderOptions {
  std::string model;
  std::string output;  // PNG path, required; for a sequence a printf pattern with one integer (frame_%04d.png)
                       // or one animated .webp; "-" standard output (one image)
  int width = 512, height = 512;     // pixels, 1-16384
  ViewSettings view;                 // orientation: the product of every rotation flag, each applied after the previous
  std::string keyframes;             // --keyframes KEYS.json: a sequence sampled from this track
  int frames = 0;                    // --frames N (>= 1) with --keyframes
  int turntable = 0;                 // --turntable N (>= 1): N frames of a full turn about turntableAxis
  glm::vec3 turntableAxis{0, 1, 0};  // view space, --axis X,Y,Z
  float turntableElevation = 0;      // --elevation DEG: the camera raised above the turntable (-90 to 90)
  int bits = 8;                      // --bits 8|16: PNG sample depth for coordinates and normals (single renders)
  std::string depth;                 // --depth D.pfm: also write the linear depth (scene units)
  std::vector<glm::ivec2> picks;     // --pick X,Y: pixels whose surface is printed (viewer/selection.h)
  bool measure = false;              // --measure: the distance of each pair of picks too
  LoadOptions load;                  // --resource-dir, --strict, --limit, --scene
  LightOptions light;
  MotionOptions motion;                                 // --animation with --frames K or --fps F renders the animation
  NodeChoices nodes;                                    // --hide, --isolate, --frame-node
  std::uint64_t maxFrameBytes = kDefaultMaxFrameBytes;  // --max-frame-bytes (render/renderer.h: frameBytes)
  Backend backend = Backend::Auto;                      // --backend osmesa|egl|auto
  // A sequence: a keyframe track, a turntable, or the file's animation over --frames K or --fps F.
  bool sequence() const {
    return !keyframes.empty() || turntable > 0 || (!motion.animation.empty() && (frames > 0 || motion.fps > 0));
  }
};

struct VerifyOptions {
  std::string model;
  int width = 512, height = 512;  // of the measuring render
  ViewSettings view;              // the requested orientation and projection
  double maxErrorDegrees = 0.05;  // exit 1 above this
  std::string image, depth;       // --image C.png|.pfm --depth D.pfm: measure these instead of rendering
  std::uint64_t maxImageBytes = kDefaultMaxImageBytes;  // --max-image-bytes: each of --image, --depth decoded
  std::uint64_t maxFrameBytes = kDefaultMaxFrameBytes;  // --max-frame-bytes: the measuring frame
  std::string camera;                                   // --camera N|NAME: measured through the file's camera
  std::string variant;                                  // --variant N|NAME: the material variant measured
  NodeChoices nodes;                                    // --hide, --isolate, --frame-node: the part measured
  Backend backend = Backend::Auto;                      // --backend osmesa|egl|auto
  LoadOptions load;
  bool json = false;  // --json: one JSON object on stdout instead of the text
};

struct ViewOptions {
  std::string model;
  int width = 1280, height = 720;                 // window size in screen coordinates, 1-16384
  ViewSettings view;                              // the start orientation, projection and background (R returns here)
  RotationMode rotation = RotationMode::Arcball;  // --rotation: what a left drag does
  bool hud = true;                                // --no-hud hides the stats panel and the gizmo
  float hudScale = 0;                             // --hud-scale F; 0: the monitor's content scale
  bool hudLayout = false;                         // --hud-layout: print the HUD's layout when it changes
  bool watch = false;                             // --watch: reload the model when its file changes
  std::string record;                             // --record EVENTS.json: write every input event on exit
  std::string replay;                             // --replay EVENTS.json: play events back instead of live input
  std::string screenshot;                         // --screenshot OUT.png: save the last frame (no HUD) and exit
  bool benchmark = false;                         // with --replay: print frame-time statistics and exit
  std::string keyframes;                          // --keyframes KEYS.json: loaded at start, written by Ctrl+S
  LoadOptions load;                               // also for files dropped on the window
  LightOptions light;
  MotionOptions motion;  // the animation played on open (default the first), the camera
  NodeChoices nodes;     // the outline's state on open: hidden, isolated and framed nodes
};

struct CompareCommandOptions {
  std::string actual, reference;
  std::string diff;      // "" for no diff image: else the metric's error map (metrics.h)
  MetricOptions metric;  // --metric, its threshold and allowances; metric.pixel the tolerance and fraction
  std::uint64_t maxImageBytes = kDefaultMaxImageBytes;  // --max-image-bytes: each image decoded
  bool json = false;                                    // --json: one JSON object on stdout instead of the text
};

// info MODEL...: each model described in turn (with --json one object per line, JSON Lines).
struct InfoOptions {
  std::vector<std::string> models;  // at least one
  bool json = false;
  LoadOptions load;
};

// quatview animate: the file's animation sampled at times, every targeted node's local TRS, weights
// and world matrix (docs/CLI.md gives the JSON form).
struct AnimateOptions {
  std::string model;          // required
  std::string animation;      // N|NAME; "" for the first
  std::vector<double> times;  // --times T1,T2,...
  int frames = 0;             // --frames K: K times evenly spaced over the animation, both ends included
  bool json = false;
  LoadOptions load;
};

// validate MODEL...: each model's report in turn (with --json one object per line, JSON Lines).
struct ValidateOptions {
  std::vector<std::string> models;  // at least one
  bool json = false;                // print the reports as JSON
  LoadOptions load;
};

// thumbnail MODEL OUT.png SIZE: what a file manager calls (packaging/quatview.thumbnailer, the freedesktop
// thumbnailer convention: %i %o %s).
struct ThumbnailOptions {
  RenderOptions render;          // SIZE x SIZE, --background none, the model's default view
  double timeLimitSeconds = 20;  // --time-limit: past it, exit 3 without an output
};

// `render --batch`: what the command line gives besides --batch, every job's defaults.
struct BatchDefaults {
  std::string model;                                         // the bundled model when none is given
  std::vector<std::pair<std::string, std::string>> options;  // (flag, value) in order; "" for a switch
};

// `render --batch JOBS.jsonl|-`: a job per line (commands/batch.h), the other flags their defaults.
struct BatchCommand {
  std::string jobs;  // the file, or "-" for standard input
  BatchDefaults defaults;
};

// Which baselines `quatview test --update` writes.
enum class SuiteUpdate { None, New, Failed, All };
inline constexpr EnumInfo<SuiteUpdate> kSuiteUpdateInfo[] = {
    {"new", SuiteUpdate::New, "the cases without a baseline"},
    {"failed", SuiteUpdate::Failed,
     "the new cases and those whose image failed its baseline (or its baseline is unreadable)"},
    {"all", SuiteUpdate::All, "every case rendered (a baseline of the same bytes is left alone)"},
};

// `quatview test SUITE`: a suite of render cases compared with baselines (docs/CLI.md); with --merge,
// the shards' results joined instead.
struct TestOptions {
  std::string suite;                // SUITE.json or SUITE.jsonl
  std::vector<std::string> merged;  // --merge: the shards' report folders (or results files)
  bool merge = false;
  std::string baselines;  // --baselines DIR; "" for SUITE_STEM.baselines beside the suite
  SuiteUpdate update = SuiteUpdate::None;
  std::string report, junit, json;                      // --report DIR, --junit FILE, --json FILE ("" for none)
  int jobs = 1;                                         // --jobs N worker processes
  int shardIndex = 1, shardTotal = 1;                   // --shard K/N (1-based), or CI_NODE_INDEX/CI_NODE_TOTAL
  std::uint64_t maxImageBytes = kDefaultMaxImageBytes;  // --max-image-bytes: each baseline decoded
};

struct HelpCommand {
  std::string topic;  // "" for the overview, else a command name
};
struct VersionCommand {};

// One command's options: what main() runs (std::visit).
using Command =
    std::variant<HelpCommand, VersionCommand, ViewOptions, RenderOptions, BatchCommand, CompareCommandOptions,
                 InfoOptions, VerifyOptions, ValidateOptions, AnimateOptions, ThumbnailOptions, TestOptions>;

// What the parser returns: the command, and what every command shares.
struct CommandLine {
  Command command;
  Verbosity verbosity = Verbosity::Normal;  // --quiet, --verbose
  std::vector<std::string> warnings;        // e.g. a non-unit quaternion that was normalised
  template <typename Options>
  const Options& as() const {  // std::bad_variant_access for another command
    return std::get<Options>(command);
  }
};

// Parses argv (without the program name), then checks the command's files before any work: every image
// output ends in an extension its mode writes (.png, or .pfm where floats are written), exists as a regular
// file or is a new name in an existing folder, and names no input of the command nor another output
// (PathIdentity: symlinks and ./ resolved; for a sequence every frame path). `defaultModel` is the model
// of a command given none. Throws InputError (where = the flag) on bad usage.
CommandLine parseCommandLine(const std::vector<std::string>& args, const std::string& defaultModel);

// The help text: the overview for "", or one command's options.
std::string helpText(const std::string& topic);

// How many frames a sequence has: --frames N, --turntable N, or with --fps F the frames that fit in the
// animation's `duration` (floor(duration * F) + 1); 0 for a single render.
int sequenceFrameCount(const RenderOptions& options, double duration = 0);

// The pattern (checked by the option parser: one %d-style conversion) with frame number k.
std::string framePath(const std::string& pattern, int k);

}  // namespace quatview
