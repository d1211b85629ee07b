#include "cli/options.h"

#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>

#include "cli/option_table.h"
#include "core/error.h"
#include "core/files.h"
#include "core/rotation.h"
#include "verify/horn.h"
#include "viewer/viewer.h"

namespace quatview {

namespace {

const CommandSpec* findCommand(const std::string& name) {
  for (const CommandSpec& spec : commandSpecs())
    if (name == spec.name) return &spec;
  return nullptr;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// "unknown option --orientaton (did you mean --orientation?)"
[[noreturn]] void unknownOption(const std::string& arg, const CommandSpec& spec) {
  // A beginning of flags ("--tone") names them all; else the nearest by spelling, if near at all.
  std::string best;
  for (const OptionSpec& o : spec.options)
    for (const char* name : {o.name, o.alias})
      if (name && arg.size() >= 3 && std::string(name).rfind(arg, 0) == 0)
        best += (best.empty() ? "" : " or ") + std::string(name);
  std::size_t bestDistance = 4;  // further than this is no suggestion at all
  std::string nearest;
  for (const OptionSpec& o : spec.options)
    for (const char* name : {o.name, o.alias})
      if (name && editDistance(arg, name) < bestDistance) bestDistance = editDistance(arg, name), nearest = name;
  if (best.empty()) best = nearest;
  throw InputError(
      "", arg,
      std::string("unknown option for ") + spec.name +
          (best.empty() ? "; see quatview help " + std::string(spec.name) : " (did you mean " + best + "?)"));
}

// "rendr": close to a command name and not a file, so a typo rather than a model.
bool looksLikeMistypedCommand(const std::string& word) {
  struct stat status {};
  // stat, never open: a FIFO named here must not block (and is a model the view command refuses).
  if (word.empty() || word[0] == '-' || ::stat(word.c_str(), &status) == 0) return false;
  for (const CommandSpec& s : commandSpecs())
    if (editDistance(word, s.name) <= 2 || (word.size() >= 2 && std::string(s.name).rfind(word, 0) == 0)) return true;
  return false;
}

// argv -> positionals and (flag, value) pairs in the order given.
struct RawArgs {
  std::vector<std::string> positional;
  std::vector<std::pair<std::string, std::string>> options;
  bool has(const std::string& flag) const {
    return std::any_of(options.begin(), options.end(), [&](const auto& o) { return o.first == flag; });
  }
};

RawArgs split(const CommandSpec& spec, const std::vector<std::string>& args, std::size_t first) {
  RawArgs raw;
  for (std::size_t i = first; i < args.size(); ++i) {
    std::string arg = args[i];
    if (arg.size() < 2 || arg[0] != '-') {
      raw.positional.push_back(arg);
      continue;
    }
    std::string value;
    bool inlineValue = false;
    if (const auto eq = arg.find('='); eq != std::string::npos && arg.rfind("--", 0) == 0) {
      value = arg.substr(eq + 1);
      arg = arg.substr(0, eq);
      inlineValue = true;
    }
    const auto option = std::find_if(spec.options.begin(), spec.options.end(),
                                     [&](const OptionSpec& o) { return arg == o.name || (o.alias && arg == o.alias); });
    if (option == spec.options.end()) unknownOption(arg, spec);
    arg = option->name;  // the parse functions see one spelling
    if (option->value && !inlineValue) {
      if (i + 1 >= args.size()) throw InputError("", arg, std::string("needs a value: ") + option->value);
      value = args[++i];
    } else if (!option->value && inlineValue) {
      throw InputError("", arg, "takes no value");
    }
    raw.options.emplace_back(arg, value);
  }
  return raw;
}

// Comma-separated finite numbers, exactly `count` of them.
std::vector<double> parseNumbers(const std::string& flag, const std::string& text, std::size_t count,
                                 const char* form) {
  std::vector<double> values;
  std::stringstream stream(text);
  for (std::string item; std::getline(stream, item, ',');) {
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw InputError("", flag, "\"" + text + "\" is not " + form + " (\"" + item + "\" is not a finite number)");
    values.push_back(v);
  }
  if (values.size() != count || (!text.empty() && text.back() == ','))
    throw InputError("", flag, "\"" + text + "\" is not " + form + " (" + std::to_string(count) + " numbers)");
  return values;
}

std::string lowerExtension(const std::string& path);

// A double as a person would write it: the shortest text that reads back as the same value (0.05, 255).
std::string numberText(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// A whole number in decimal digits only (no sign, no spaces), from low to high; the message quotes the text
// as given, so 2147483648 is never shown as -2147483648.
std::uint64_t parseWhole(const std::string& flag, const std::string& text, std::uint64_t low, std::uint64_t high,
                         const std::string& what = "") {
  std::uint64_t value = 0;
  const bool digits =
      !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  const auto result = std::from_chars(text.data(), text.data() + text.size(), value);
  if (!digits || result.ptr != text.data() + text.size() || result.ec != std::errc() || value < low || value > high)
    throw InputError("", flag,
                     "\"" + text + "\" is not " + (what.empty() ? "" : what + " ") + "a whole number from " +
                         std::to_string(low) + " to " + std::to_string(high));
  return value;
}

int parseDimension(const std::string& flag, const std::string& text, const std::string& item) {
  const bool digits =
      !item.empty() && std::all_of(item.begin(), item.end(), [](char c) { return c >= '0' && c <= '9'; });
  const std::size_t first = item.find_first_not_of('0');
  const std::string significant = first == std::string::npos ? "0" : item.substr(first);
  if (!digits || significant.size() > 5 || std::stoi(significant) < 1 || std::stoi(significant) > kMaxImageDimension)
    throw InputError(
        "", flag,
        "\"" + text + "\" is not WxH with W and H whole numbers from 1 to " + std::to_string(kMaxImageDimension));
  return std::stoi(significant);
}

double parseNumberIn(const std::string& flag, const std::string& text, double low, double high) {
  const double v = parseNumbers(flag, text, 1, "a number")[0];
  if (v < low || v > high)
    throw InputError("", flag, text + " is out of range (" + numberText(low) + " to " + numberText(high) + ")");
  return v;
}

// A frame over the memory budget is refused before any GL work (llvmpipe would fail or crash allocating it).
void requireFrameBudget(int width, int height, std::uint64_t bytes, std::uint64_t budget) {
  if (bytes > budget)
    throw InputError("", "--size",
                     std::to_string(width) + "x" + std::to_string(height) + " needs " + std::to_string(bytes) +
                         " bytes of frame memory, more than the limit of " + std::to_string(budget) +
                         " (--max-frame-bytes)");
}

std::uint64_t parseByteBudget(const std::string& flag, const std::string& value) {
  return parseWhole(flag, value, 1, std::numeric_limits<std::int64_t>::max());
}

// At most one positional: the model.
std::string modelArgument(const RawArgs& raw, const char* command) {
  if (raw.positional.size() > 1)
    throw InputError("", raw.positional[1], std::string("unexpected argument; ") + command + " takes one MODEL");
  return raw.positional.empty() ? "" : raw.positional[0];
}

// The rotation that turns a model's up axis ("+Z") onto +Y, the screen's up, by the shortest turn (a
// half turn about the view axis for -Y), keeping a Z-up model's -Y front facing the camera.
glm::quat upAxisRotation(const std::string& flag, const std::string& value) {
  const float quarter = static_cast<float>(M_PI / 2);
  if (value == "+Y" || value == "Y") return glm::quat(1, 0, 0, 0);
  if (value == "-Y") return glm::angleAxis(2 * quarter, glm::vec3(0, 0, 1));
  if (value == "+Z" || value == "Z") return glm::angleAxis(-quarter, glm::vec3(1, 0, 0));
  if (value == "-Z") return glm::angleAxis(quarter, glm::vec3(1, 0, 0));
  if (value == "+X" || value == "X") return glm::angleAxis(quarter, glm::vec3(0, 0, 1));
  if (value == "-X") return glm::angleAxis(-quarter, glm::vec3(0, 0, 1));
  throw InputError("", flag, "\"" + value + "\" is not one of +X, -X, +Y, -Y, +Z, -Z");
}

// The names of an enum's values on the command line, in one table each (not by position).
template <typename Enum>
struct Named {
  const char* name;
  Enum value;
};
constexpr Named<Shading> kShadingNames[] = {
    {"lit", Shading::Lit},
    {"unlit", Shading::Unlit},
    {"normals", Shading::Normals},
    {"silhouette", Shading::Silhouette},
    {"coordinates", Shading::Coordinates},
    {"base-color", Shading::BaseColor},
    {"metallic", Shading::Metallic},
    {"roughness", Shading::Roughness},
    {"occlusion", Shading::Occlusion},
    {"emissive", Shading::Emissive},
    {"shading-normal", Shading::ShadingNormal},
    {"texcoord0", Shading::Texcoord0},
    {"texcoord1", Shading::Texcoord1},
    {"alpha", Shading::Alpha},
};
constexpr Named<ToneMap> kToneMapNames[] = {
    {"pbr-neutral", ToneMap::PbrNeutral},
    {"aces", ToneMap::Aces},
    {"none", ToneMap::None},
};

template <typename Enum, std::size_t N>
Enum parseName(const std::string& flag, const std::string& value, const Named<Enum> (&names)[N]) {
  std::string list;
  for (const Named<Enum>& n : names) {
    if (value == n.name) return n.value;
    list += std::string(list.empty() ? "" : ", ") + n.name;
  }
  throw InputError("", flag, "\"" + value + "\" is not one of " + list);
}

Backend parseBackend(const std::string& flag, const std::string& text) {
  for (Backend backend : {Backend::Auto, Backend::Osmesa, Backend::Egl})
    if (text == backendName(backend)) return backend;
  throw InputError("", flag, "\"" + text + "\" is not osmesa, egl or auto");
}

int parseCount(const std::string& flag, const std::string& text) {
  return static_cast<int>(parseWhole(flag, text, 1, 1000000));
}

// A printf pattern with exactly one integer conversion (%d, %4d, %04d) and otherwise only %%.
bool isFramePattern(const std::string& pattern) {
  int conversions = 0;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') continue;
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
    if (j >= pattern.size() || pattern[j] != 'd' || j - i > 4) return false;
    ++conversions;
    i = j;
  }
  return conversions == 1;
}

bool isRotationFlag(const std::string& flag) { return flag == "--orientation" || flag == "--axis-angle"; }

// ---- What each flag does: the handlers the option table binds to its rows ----

}  // namespace

// Where one command's flags land: the Command, and the parts of it the flags several commands share.
struct OptionTarget {
  Command& command;
  ViewSettings* view = nullptr;
  int* width = nullptr;
  int* height = nullptr;
  LoadOptions* load = nullptr;
  MotionOptions* motion = nullptr;
  LightOptions* light = nullptr;
  Backend* backend = nullptr;
  std::uint64_t* maxFrameBytes = nullptr;
  std::uint64_t* maxImageBytes = nullptr;
  bool* json = nullptr;
  bool rotated = false;  // a rotation flag was given
};

namespace {

// A shared part the command's parser did not bind is a bug of the table, not the user's.
template <typename T>
T& part(T* bound, const std::string& flag) {
  if (!bound) throw std::logic_error("the option table binds " + flag + " to a part its command does not have");
  return *bound;
}

using Target = OptionTarget;
using Text = const std::string&;

void setResourceDir(Target& t, Text flag, Text value) {
  struct stat status {};
  if (value.empty() || ::stat(value.c_str(), &status) != 0)
    throw InputError("", flag, "\"" + value + "\" does not exist (it must be a directory)");
  if (!S_ISDIR(status.st_mode)) throw InputError("", flag, "\"" + value + "\" is not a directory");
  part(t.load, flag).resourceDirs.push_back(value);
}
void setStrict(Target& t, Text flag, Text) { part(t.load, flag).strict = true; }
void setScene(Target& t, Text flag, Text value) {
  if (value.empty()) throw InputError("", flag, "needs a scene index or name");
  part(t.load, flag).scene = value;
}
void setLimit(Target& t, Text flag, Text value) {
  const auto eq = value.find('=');
  const std::string name = value.substr(0, eq);
  std::string names;
  const LoadLimit* limit = nullptr;
  for (const LoadLimit& l : loadLimitTable()) {
    names += std::string(names.empty() ? "" : ", ") + l.name;
    if (name == l.name) limit = &l;
  }
  if (eq == std::string::npos)
    throw InputError("", flag, "\"" + value + "\" is not NAME=N (NAME one of " + names + ")");
  if (!limit) throw InputError("", flag, "\"" + name + "\" is no limit; the limits are " + names);
  part(t.load, flag).limits.*(limit->field) =
      parseWhole(flag, value.substr(eq + 1), 0, std::numeric_limits<std::int64_t>::max(), name + "=N with N");
}
void setQuiet(Target& t, Text flag, Text) {
  if (t.command.verbosity == Verbosity::Verbose) throw InputError("", flag, "contradicts --verbose");
  t.command.verbosity = Verbosity::Quiet;
}
void setVerbose(Target& t, Text flag, Text) {
  if (t.command.verbosity == Verbosity::Quiet) throw InputError("", flag, "contradicts --quiet");
  t.command.verbosity = Verbosity::Verbose;
}
void setJson(Target& t, Text flag, Text) { part(t.json, flag) = true; }
void setBackend(Target& t, Text flag, Text value) { part(t.backend, flag) = parseBackend(flag, value); }
void setMaxFrameBytes(Target& t, Text flag, Text value) { part(t.maxFrameBytes, flag) = parseByteBudget(flag, value); }
void setMaxImageBytes(Target& t, Text flag, Text value) { part(t.maxImageBytes, flag) = parseByteBudget(flag, value); }

// The view: size, rotations (each composed after the previous), projection, look.
void setSize(Target& t, Text flag, Text value) {
  const auto x = value.find('x');
  if (x == std::string::npos) throw InputError("", flag, "\"" + value + "\" is not WxH (e.g. 512x512)");
  part(t.width, flag) = parseDimension(flag, value, value.substr(0, x));
  part(t.height, flag) = parseDimension(flag, value, value.substr(x + 1));
}
// Products of unit quaternions drift by rounding only; a single flag's value is kept exactly.
void turn(Target& t, Text flag, const glm::quat& before, const glm::quat& after) {
  ViewSettings& view = part(t.view, flag);
  view.orientation = *unitRotation(before * view.orientation * after);
}
void setOrientation(Target& t, Text flag, Text value) {
  turn(t, flag, parseOrientation(flag, value, t.command.warnings), glm::quat(1, 0, 0, 0));
  t.rotated = true;
}
void setAxisAngle(Target& t, Text flag, Text value) {
  turn(t, flag, parseAxisAngle(flag, value), glm::quat(1, 0, 0, 0));
  t.rotated = true;
}
// Right-multiplied: the up axis is turned first, wherever the flag stands among the rotations.
void setUp(Target& t, Text flag, Text value) {
  const glm::quat up = upAxisRotation(flag, value);
  turn(t, flag, glm::quat(1, 0, 0, 0), up);
  ViewSettings& view = part(t.view, flag);
  view.up = glm::conjugate(up) * view.up;  // the scene axis the turns so far put on the screen's up
}
void setFov(Target& t, Text flag, Text value) {
  part(t.view, flag).fovY = static_cast<float>(parseNumberIn(flag, value, 1, 179) * M_PI / 180.0);
}
void setZoom(Target& t, Text flag, Text value) {
  part(t.view, flag).zoom = static_cast<float>(parseNumberIn(flag, value, 0.01, 100));
}
void setProjection(Target& t, Text flag, Text value) {
  if (value == "perspective")
    part(t.view, flag).projection = Projection::Perspective;
  else if (value == "ortho" || value == "orthographic")
    part(t.view, flag).projection = Projection::Orthographic;
  else
    throw InputError("", flag, "\"" + value + "\" is not perspective or ortho");
}
void setShading(Target& t, Text flag, Text value) {
  part(t.view, flag).shading = parseName(flag, value, kShadingNames);
}
void setToneMap(Target& t, Text flag, Text value) {
  part(t.view, flag).toneMap = parseName(flag, value, kToneMapNames);
}
void setExposure(Target& t, Text flag, Text value) {
  part(t.view, flag).exposure = static_cast<float>(parseNumberIn(flag, value, -20, 20));
}
void setEnergyCompensation(Target& t, Text flag, Text value) {
  if (value != "on" && value != "off") throw InputError("", flag, "\"" + value + "\" is not on or off");
  part(t.view, flag).energyCompensation = value == "on";
}
void setPointSize(Target& t, Text flag, Text value) {
  part(t.view, flag).pointSize = static_cast<float>(parseNumberIn(flag, value, 1, 64));
}
void setGrid(Target& t, Text flag, Text) { part(t.view, flag).grid = true; }
void setWireframe(Target& t, Text flag, Text) { part(t.view, flag).wireframe = true; }
void setBackground(Target& t, Text flag, Text value) {
  ViewSettings& view = part(t.view, flag);
  if (value == "environment") {
    view.backgroundKind = BackgroundKind::Environment;
  } else if (value == "none") {
    view.backgroundKind = BackgroundKind::None;
  } else {
    view.backgroundKind = BackgroundKind::Color;
    const auto c = parseNumbers(flag, value, 3, "R,G,B");
    for (double v : c)
      if (v < 0 || v > 1) throw InputError("", flag, "\"" + value + "\": each channel must be from 0 to 1");
    view.background = glm::vec3(glm::dvec3(c[0], c[1], c[2]));
  }
}
void setEnvironment(Target& t, Text flag, Text value) {
  if (value.empty()) throw InputError("", flag, "needs FILE.hdr or none");
  part(t.light, flag).environment = value;
}

// The file's motion and cameras.
void setAnimation(Target& t, Text flag, Text value) {
  if (value.empty()) throw InputError("", flag, "needs an animation index or name");
  part(t.motion, flag).animation = value;
}
void setTime(Target& t, Text flag, Text value) {
  part(t.motion, flag).time = parseNumberIn(flag, value, 0, 1e9);
  t.motion->timeGiven = true;
}
void setFps(Target& t, Text flag, Text value) { part(t.motion, flag).fps = parseNumberIn(flag, value, 0.001, 10000); }
void setCamera(Target& t, Text flag, Text value) {
  if (value.empty()) throw InputError("", flag, "needs a camera index or name");
  part(t.motion, flag).camera = value;
}

// render's own.
void setOutput(Target& t, Text, Text value) { t.command.render.output = value; }
void setBits(Target& t, Text flag, Text value) {
  if (value != "8" && value != "16") throw InputError("", flag, "\"" + value + "\" is not 8 or 16");
  t.command.render.bits = value == "16" ? 16 : 8;
}
void setRenderDepth(Target& t, Text, Text value) { t.command.render.depth = value; }
void setRenderKeyframes(Target& t, Text, Text value) { t.command.render.keyframes = value; }
void setRenderFrames(Target& t, Text flag, Text value) { t.command.render.frames = parseCount(flag, value); }
void setTurntable(Target& t, Text flag, Text value) { t.command.render.turntable = parseCount(flag, value); }
void setAxis(Target& t, Text flag, Text value) {
  const auto v = parseNumbers(flag, value, 3, "X,Y,Z");
  if (v[0] == 0 && v[1] == 0 && v[2] == 0) throw InputError("", flag, "\"" + value + "\" is a zero axis");
  t.command.render.turntableAxis = glm::normalize(glm::vec3(glm::dvec3(v[0], v[1], v[2])));
}
void setBatch(Target& t, Text flag, Text value) {
  if (!t.command.render.batch.empty()) throw InputError("", flag, "is given more than once");
  if (value.empty()) throw InputError("", flag, "needs a file of jobs, or - for standard input");
  t.command.render.batch = value;
}

// view's own.
void setNoHud(Target& t, Text, Text) { t.command.viewer.hud = false; }
void setHudScale(Target& t, Text flag, Text value) {
  t.command.viewer.hudScale = static_cast<float>(parseNumberIn(flag, value, 0.5, 4));
}
void setHudLayout(Target& t, Text, Text) { t.command.viewer.hudLayout = true; }
void setWatch(Target& t, Text, Text) { t.command.viewer.watch = true; }
void setRecord(Target& t, Text, Text value) { t.command.viewer.record = value; }
void setReplay(Target& t, Text, Text value) { t.command.viewer.replay = value; }
void setScreenshot(Target& t, Text, Text value) { t.command.viewer.screenshot = value; }
void setBenchmark(Target& t, Text, Text) { t.command.viewer.benchmark = true; }
void setViewKeyframes(Target& t, Text, Text value) { t.command.viewer.keyframes = value; }

// compare's own.
void setDiff(Target& t, Text, Text value) { t.command.compare.diff = value; }
void setTolerance(Target& t, Text flag, Text value) {
  t.command.compare.compare.channelTolerance = static_cast<int>(parseWhole(flag, value, 0, 255));
}
void setMaxFraction(Target& t, Text flag, Text value) {
  t.command.compare.compare.maxDifferingFraction = parseNumberIn(flag, value, 0, 1);
}

// verify's own.
void setMaxError(Target& t, Text flag, Text value) {
  t.command.verify.maxErrorDegrees = parseNumberIn(flag, value, 0, 180);
}
void setVerifyCamera(Target& t, Text, Text value) { t.command.verify.camera = value; }
void setImage(Target& t, Text, Text value) { t.command.verify.image = value; }
void setVerifyDepth(Target& t, Text, Text value) { t.command.verify.depth = value; }

// animate's and thumbnail's own.
void setAnimateAnimation(Target& t, Text flag, Text value) {
  if (value.empty()) throw InputError("", flag, "needs an animation index or name");
  t.command.animate.animation = value;
}
void setAnimateFrames(Target& t, Text flag, Text value) { t.command.animate.frames = parseCount(flag, value); }
void setTimes(Target& t, Text flag, Text value) {
  std::vector<double>& times = t.command.animate.times;
  std::size_t start = 0;
  while (start <= value.size()) {
    const std::size_t comma = std::min(value.find(',', start), value.size());
    times.push_back(parseNumberIn(flag, value.substr(start, comma - start), -1e9, 1e9));
    if (times.size() > 1000000) throw InputError("", flag, "has more than 1000000 times");
    start = comma + 1;
  }
}
void setTimeLimit(Target& t, Text flag, Text value) {
  t.command.thumbnail.timeLimitSeconds = parseNumberIn(flag, value, 0.001, 3600);
}

}  // namespace

// The camera's framing, for view, render and verify.
#define FRAMING_OPTIONS                                                                                  \
  {"--fov", "DEG", "vertical field of view of the perspective camera (default 45)", setFov},             \
      {"--zoom", "F", "magnification over the fitted view (default 1; 2 is twice as close)", setZoom}, { \
    "--up", "+Y|-Y|+X|-X|+Z|-Z",                                                                         \
        "the model's up axis, turned to the screen's up before any rotation flag "                       \
        "(default +Y, as glTF; +Z for Z-up models)",                                                     \
        setUp                                                                                            \
  }

// The loader's flags, for every command that loads a model.
#define LOAD_OPTIONS                                                                                                 \
  {"--resource-dir", "DIR", "a folder besides the model's own that its URIs may name (repeatable)", setResourceDir}, \
      {"--strict", nullptr, "refuse a model with warnings too", setStrict},                                          \
      {"--scene", "N|NAME", "the glTF scene to draw (default: the file's)", setScene}, {                             \
    "--limit", "NAME=N", "raise or lower one of the loader's budgets (repeatable; docs/CLI.md)", setLimit            \
  }

// What goes to stderr, for every command (app/messages.h).
#define OUTPUT_OPTIONS                                                                                       \
  {"--quiet", nullptr, "no warnings or progress on stderr (the one line of an error still is)", setQuiet}, { \
    "--verbose", nullptr,                                                                                    \
        "also say on stderr what was loaded, the OpenGL backend, what was written and how long each step "   \
        "took",                                                                                              \
        setVerbose                                                                                           \
  }

// The picture's light and look, for render and view.
#define LOOK_OPTIONS                                                                                                \
  {"--shading", "MODE",                                                                                             \
   "lit (default), unlit, normals, silhouette, coordinates (docs/TESTING.md), or a PBR input: base-color, "         \
   "metallic, roughness, occlusion, emissive, shading-normal, texcoord0, texcoord1, alpha",                         \
   setShading},                                                                                                     \
      {"--background", "R,G,B|environment|none",                                                                    \
       "background colour, sRGB 0-1, the blurred environment, or none: RGBA with alpha = coverage", setBackground}, \
      {"--environment", "FILE.hdr|none",                                                                            \
       "image-based light: an equirectangular Radiance HDR (default: the bundled studio); none for no image light", \
       setEnvironment},                                                                                             \
      {"--exposure", "EV", "exposure in stops before tone mapping (default 0)", setExposure},                       \
      {"--tonemap", "pbr-neutral|aces|none", "tone mapper (default pbr-neutral, as the Khronos Sample Viewer)",     \
       setToneMap},                                                                                                 \
      {"--point-size", "PX", "size of POINTS primitives in pixels (default 1)", setPointSize},                      \
      {"--grid", nullptr, "draw a ground grid under the model, across its up axis (--up)", setGrid},                \
      {"--wireframe", nullptr, "draw every triangle's edges over the shaded model", setWireframe},                  \
      {"--energy-compensation", "on|off",                                                                           \
       "image light with the Sample Viewer's multiple-scattering compensation (default on), or off: the split "     \
       "sum of glTF Appendix B's BRDF alone",                                                                       \
       setEnergyCompensation},                                                                                      \
  {                                                                                                                 \
    "--camera", "N|NAME", "look through the file's camera N (or the one named NAME)", setCamera                     \
  }

const std::vector<CommandSpec>& commandSpecs() {
  static const std::vector<CommandSpec> specs = {
      {"view",
       "quatview [view] [MODEL] [options]",
       "Open MODEL (default: the bundled model) in a window; drag to rotate (quatview view --help for the controls).",
       {{"--size", "WxH", "window size in screen coordinates (default 1280x720)", setSize},
        {"--orientation", "W,X,Y,Z", "start orientation as a quaternion, scalar first", setOrientation},
        {"--axis-angle", "X,Y,Z,DEG", "start orientation as a turn of DEG degrees about the axis X,Y,Z", setAxisAngle},
        {"--projection", "perspective|ortho", "camera projection (default perspective)", setProjection},
        FRAMING_OPTIONS,
        LOOK_OPTIONS,
        {"--animation", "N|NAME", "the file's animation to play on open (default: the first)", setAnimation},
        {"--no-hud", nullptr, "hide the orientation/statistics panel and the axes gizmo", setNoHud},
        {"--hud-scale", "F",
         "scale the HUD's text and spacing by F, 0.5-4 (default: the monitor's content scale, as the desktop "
         "sets it)",
         setHudScale},
        {"--hud-layout", nullptr,
         "print where the HUD put its panels and the gizmo (`hud-layout: display WxH; NAME X Y W H open|collapsed; "
         "...`) whenever that changes",
         setHudLayout},
        {"--watch", nullptr,
         "reload the model when its file changes on disk (polled 4 times a second), keeping the orientation; a "
         "file that fails to load (still being written) shows its error and the model before stays",
         setWatch},
        {"--record", "EVENTS.json", "write every input event, with its frame number, on exit", setRecord},
        {"--replay", "EVENTS.json", "play recorded events back frame by frame instead of live input", setReplay},
        {"--screenshot", "OUT.png", "save the last frame of the replay (or the first frame) without the HUD, and exit",
         setScreenshot},
        {"--benchmark", nullptr, "with --replay: print mean and 99th percentile frame time, and exit", setBenchmark},
        {"--keyframes", "KEYS.json", "load a keyframe track at start (Space plays it); Ctrl+S writes it back",
         setViewKeyframes},
        LOAD_OPTIONS,
        OUTPUT_OPTIONS}},
      {"render",
       "quatview render [MODEL] -o OUT.png [options]",
       "Render MODEL (default: the bundled model) offscreen (OSMesa or EGL) to a PNG. No display needed.",
       {{"-o", "OUT.png", "output PNG (required; - for standard output); same input and flags give the same bytes",
         setOutput, "--output"},
        {"--size", "WxH", "image size in pixels (default 512x512)", setSize},
        {"--orientation", "W,X,Y,Z", "model orientation as a quaternion, scalar first (normalised with a warning)",
         setOrientation},
        {"--axis-angle", "X,Y,Z,DEG", "model orientation as a turn of DEG degrees about the axis X,Y,Z", setAxisAngle},
        {"--projection", "perspective|ortho",
         "camera projection (default perspective, 45 degree vertical field of view)", setProjection},
        FRAMING_OPTIONS,
        LOOK_OPTIONS,
        {"--animation", "N|NAME", "pose the model by the file's animation N (or the one named NAME)", setAnimation},
        {"--time", "T", "with --animation: the time in seconds (default the animation's start)", setTime},
        {"--fps", "F", "with --animation: a sequence of frames 1/F s apart over the animation", setFps},
        {"--bits", "8|16",
         "PNG sample depth for --shading coordinates or normals (default 8; 16 for single renders); -o X.pfm "
         "writes floats",
         setBits},
        {"--depth", "D.pfm", "also write the linear depth in scene units (PFM, +inf where empty)", setRenderDepth},
        {"--keyframes", "KEYS.json", "render a sequence sampled from this keyframe track (with --frames)",
         setRenderKeyframes},
        {"--frames", "N", "frames evenly spaced over the keyframe track and/or the animation, both ends included",
         setRenderFrames},
        {"--turntable", "N", "render N frames of a full turn (no repeated last frame), after the orientation flags",
         setTurntable},
        {"--axis", "X,Y,Z", "the turntable's axis in view space (default 0,1,0)", setAxis},
        {"--max-frame-bytes", "N", "memory budget of one frame in bytes (default 1073741824; docs/CLI.md)",
         setMaxFrameBytes},
        {"--batch", "JOBS.jsonl|-",
         "render every job of a JSON Lines file (- for standard input) in one process; the other flags are "
         "every job's defaults (docs/CLI.md)",
         setBatch},
        {"--backend", "osmesa|egl|auto",
         "OpenGL backend (default auto: a GPU through EGL if there is one, else OSMesa)", setBackend},
        LOAD_OPTIONS,
        OUTPUT_OPTIONS}},
      {"compare",
       "quatview compare ACTUAL.png REFERENCE.png [options]",
       "Compare two PNGs; exit 0 when they match, 1 when they differ, 2 when unreadable or of different sizes.",
       {{"--diff", "DIFF.png", "write an image that shows the differing pixels in magenta", setDiff},
        {"--tolerance", "LEVELS", "per-channel difference (0-255) a pixel may have and still match (default 8)",
         setTolerance},
        {"--max-fraction", "F", "fraction of pixels (0-1) allowed over the tolerance (default 0.001)", setMaxFraction},
        {"--max-image-bytes", "N", "largest decoded size of each image in bytes (default 268435456)", setMaxImageBytes},
        {"--json", nullptr, "print one JSON object instead of text (docs/CLI.md)", setJson},
        OUTPUT_OPTIONS}},
      {"verify",
       "quatview verify [MODEL] --orientation W,X,Y,Z | --axis-angle X,Y,Z,DEG [options]",
       "Render MODEL's coordinates and depth, recover its orientation from the pixels (Horn's method) and "
       "compare it with the requested one; exit 1 above --max-error-deg.",
       {{"--orientation", "W,X,Y,Z", "the requested orientation (rotation flags compose as for render)",
         setOrientation},
        {"--axis-angle", "X,Y,Z,DEG", "the requested orientation as a turn about an axis", setAxisAngle},
        {"--projection", "perspective|ortho", "camera projection (default perspective)", setProjection},
        FRAMING_OPTIONS,
        {"--size", "WxH", "size of the measuring render (default 512x512)", setSize},
        {"--camera", "N|NAME", "measure through the file's camera (turns about the sphere centre in its axes)",
         setVerifyCamera},
        {"--max-error-deg", "DEG", "largest angle allowed between recovered and requested (default 0.05)", setMaxError},
        {"--image", "C.png|C.pfm", "measure this coordinates image (e.g. a window screenshot) instead of rendering",
         setImage},
        {"--depth", "D.pfm", "the linear depth that goes with --image", setVerifyDepth},
        {"--max-image-bytes", "N", "largest decoded size of --image and --depth in bytes (default 268435456)",
         setMaxImageBytes},
        {"--max-frame-bytes", "N", "memory budget of the measuring frame in bytes (default 1073741824)",
         setMaxFrameBytes},
        {"--backend", "osmesa|egl|auto",
         "OpenGL backend (default auto: a GPU through EGL if there is one, else OSMesa)", setBackend},
        {"--json", nullptr, "print one JSON object instead of text (docs/CLI.md)", setJson},
        LOAD_OPTIONS,
        OUTPUT_OPTIONS}},
      {"info",
       "quatview info [MODEL] [--json] [options]",
       "Print what MODEL holds: scenes, nodes, meshes, primitives, vertices, triangles, materials, textures, "
       "animations and bounds.",
       {{"--json", nullptr, "print JSON instead of text", setJson}, LOAD_OPTIONS, OUTPUT_OPTIONS}},
      {"animate",
       "quatview animate MODEL (--times T1,T2,... | --frames K) [--animation N|NAME] [--json] [options]",
       "Print, at each time, every node the file's animation moves: local translation, rotation (W,X,Y,Z), "
       "scale, morph weights and world matrix (docs/CLI.md).",
       {{"--animation", "N|NAME", "the animation (default: the first)", setAnimateAnimation},
        {"--times", "T1,T2,...", "sample at these times in seconds", setTimes},
        {"--frames", "K", "sample at K times evenly spaced over the animation, both ends included", setAnimateFrames},
        {"--json", nullptr, "print JSON instead of text", setJson},
        LOAD_OPTIONS,
        OUTPUT_OPTIONS}},
      {"thumbnail",
       "quatview thumbnail MODEL OUT.png SIZE [options]",
       "Write a SIZE x SIZE PNG of MODEL with a transparent background, for file managers (the freedesktop "
       "thumbnailer convention); exit 3 without an output when it takes longer than the time limit.",
       {{"--time-limit", "SECONDS", "give up after this long (default 20)", setTimeLimit},
        LOAD_OPTIONS,
        OUTPUT_OPTIONS}},
      {"validate",
       "quatview validate MODEL [--json] [options]",
       "Check MODEL against glTF 2.0 and quatview's limits; print every error and warning with its place; "
       "exit 1 when it has errors (or warnings, with --strict).",
       {{"--json", nullptr, "print the report as JSON", setJson}, LOAD_OPTIONS, OUTPUT_OPTIONS}},
  };
  return specs;
}
#undef FRAMING_OPTIONS
#undef LOAD_OPTIONS
#undef LOOK_OPTIONS
#undef OUTPUT_OPTIONS

const char* const kRotationFlagsText =
    "Rotation flags may be repeated: each one turns the model further, after the previous ones,\n"
    "about the camera's axes (x right, y up, z towards the viewer).\n";
const char* const kExitCodesText =
    "Exit codes: 0 success; 1 compare found a difference; 2 bad usage or bad input;\n"
    "3 the system failed (no OpenGL context, cannot write a file).\n";

namespace {

// Every flag given, in order, through the handler its row binds (split() made each flag the row's name).
void applyOptions(const CommandSpec& spec, const std::vector<std::pair<std::string, std::string>>& options,
                  OptionTarget& target) {
  for (const auto& [flag, value] : options) {
    const auto row = std::find_if(spec.options.begin(), spec.options.end(),
                                  [&given = flag](const OptionSpec& o) { return given == o.name; });
    if (row == spec.options.end()) unknownOption(flag, spec);
    row->apply(target, flag, value);
  }
}

// render's flags into command.render (also the defaults of a batch, checked before the first job); true when
// a rotation flag was among them.
bool parseRenderFlags(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  RenderOptions& o = command.render;
  o.model = modelArgument(raw, "render");
  OptionTarget t{command, &o.view, &o.width, &o.height, &o.load, &o.motion, &o.light, &o.backend, &o.maxFrameBytes};
  applyOptions(spec, raw.options, t);
  return t.rotated;
}

// --bits 16 where the values are floats and the PNG is the float pass: coordinates and normals, single renders.
void requireBits(const RenderOptions& o) {
  if (o.bits != 16) return;
  if (o.sequence()) throw InputError("", "--bits", "16 is for single renders; a sequence writes 8-bit PNG frames");
  const Shading shading = o.view.shading;
  if (shading == Shading::Coordinates && lowerExtension(o.output) == ".pfm")
    throw InputError("", "--bits", "is the depth of a PNG's samples; -o " + o.output + " writes 32-bit floats");
  if (shading == Shading::Coordinates || shading == Shading::Normals) return;
  std::string name;
  for (const Named<Shading>& n : kShadingNames)
    if (n.value == shading) name = n.name;
  throw InputError("", "--bits",
                   "16 is for --shading coordinates or normals, whose values are floats; --shading " + name +
                       (shading == Shading::Silhouette ? " is 0 or 1 per pixel, exact in 8 bits"
                                                       : " is drawn as 8-bit sRGB colour"));
}

void parseRender(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  const bool rotated = parseRenderFlags(spec, raw, command);
  const RenderOptions& o = command.render;
  if (o.output.empty()) throw InputError("", "-o", "render needs an output file: -o OUT.png");
  if (!o.keyframes.empty() && o.turntable) throw InputError("", "--turntable", "cannot be combined with --keyframes");
  if (!o.keyframes.empty() && rotated)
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
  if (raw.has("--axis") && !o.turntable) throw InputError("", "--axis", "is the --turntable axis; add --turntable N");
  if (o.sequence() && !o.depth.empty()) throw InputError("", "--depth", "is for single renders, not sequences");
  const bool measuring = o.view.shading == Shading::Coordinates;
  requireFrameBudget(o.width, o.height,
                     frameBytes(o.width, o.height, !measuring, measuring || !o.depth.empty(), kWantedSamples),
                     o.maxFrameBytes);
  const bool toStdout = o.output == kStandardStream;
  if (o.sequence() && !toStdout && !isFramePattern(o.output))
    throw InputError("", "-o",
                     "\"" + o.output + "\" needs one frame number conversion for a sequence, e.g. frame_%04d.png");
  // With --fps the count is known once the animation is loaded (RenderSession checks it then).
  if (toStdout && o.sequence() && o.motion.fps <= 0 && sequenceFrameCount(o) > 1)
    throw InputError("", "-o",
                     "- (standard output) takes one image, and this sequence has " +
                         std::to_string(sequenceFrameCount(o)) + " frames; give a pattern such as frame_%04d.png");
  if (o.depth == kStandardStream)
    throw InputError("", "--depth", "standard output takes -o's PNG only; give --depth a file, D.pfm");
  requireBits(o);
}

// `render --batch JOBS`: the other flags are checked now, one by one, and kept as every job's defaults.
void parseBatchCommand(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  BatchDefaults& defaults = command.batchDefaults;
  RawArgs process;  // the flags that are the process's, not the jobs'
  for (const auto& [flag, value] : raw.options) {
    if (flag == "-o") throw InputError("", flag, "is each job's own \"output\" in a batch");
    if (flag == "--batch" || flag == "--quiet" || flag == "--verbose")
      process.options.emplace_back(flag, value);
    else
      defaults.options.emplace_back(flag, value);
  }
  Command checked;  // the defaults, checked as a render's flags
  RawArgs jobFlags = raw;
  jobFlags.options = defaults.options;
  parseRenderFlags(spec, jobFlags, checked);
  defaults.model = checked.render.model;
  if (defaults.model == kStandardStream)
    throw InputError("", "MODEL", "a batch reads its models from files; - (standard input) can be read only once");
  for (const std::string& w : checked.warnings) command.warnings.push_back(w);
  OptionTarget t{command};
  applyOptions(spec, process.options, t);
}

void parseVerify(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  VerifyOptions& o = command.verify;
  o.model = modelArgument(raw, "verify");
  OptionTarget t{command, &o.view,    &o.width,         &o.height,        &o.load, nullptr,
                 nullptr, &o.backend, &o.maxFrameBytes, &o.maxImageBytes, &o.json};
  applyOptions(spec, raw.options, t);
  if (!raw.has("--orientation") && !raw.has("--axis-angle"))
    throw InputError("", "verify", "needs the requested orientation: --orientation W,X,Y,Z or --axis-angle X,Y,Z,DEG");
  if (o.image.empty() != o.depth.empty()) throw InputError("", "--image", "--image and --depth go together");
  if (o.image.empty()) {  // the measuring frame and a point pair per pixel
    const std::uint64_t pairs =
        static_cast<std::uint64_t>(o.width) * static_cast<std::uint64_t>(o.height) * sizeof(PointPair);
    requireFrameBudget(o.width, o.height, frameBytes(o.width, o.height, false, true) + pairs, o.maxFrameBytes);
  }
}

void parseView(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  ViewOptions& o = command.viewer;
  o.model = modelArgument(raw, "view");
  if (o.model == kStandardStream)
    throw InputError("", "MODEL",
                     "- (standard input): the window reads its model from a file; pipe a model to render, info, "
                     "validate, verify or animate");
  OptionTarget t{command, &o.view, &o.width, &o.height, &o.load, &o.motion, &o.light};
  applyOptions(spec, raw.options, t);
  if (o.benchmark && o.replay.empty()) throw InputError("", "--benchmark", "needs --replay EVENTS.json to time");
  if (o.view.backgroundKind == BackgroundKind::None) {
    command.warnings.emplace_back("--background none: a window has no transparency; it shows the background colour");
    o.view.backgroundKind = BackgroundKind::Color;
  }
}

void parseCompare(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  CompareCommandOptions& o = command.compare;
  if (raw.positional.size() != 2)
    throw InputError("", "compare", "needs two images: quatview compare ACTUAL.png REFERENCE.png");
  o.actual = raw.positional[0];
  o.reference = raw.positional[1];
  OptionTarget t{command};
  t.maxImageBytes = &o.maxImageBytes;
  t.json = &o.json;
  applyOptions(spec, raw.options, t);
}

void parseInfo(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  InfoOptions& o = command.info;
  o.model = modelArgument(raw, "info");
  OptionTarget t{command};
  t.load = &o.load;
  t.json = &o.json;
  applyOptions(spec, raw.options, t);
}

void parseAnimate(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  AnimateOptions& o = command.animate;
  o.model = modelArgument(raw, "animate");
  if (o.model.empty()) throw InputError("", "animate", "needs a model: quatview animate MODEL --frames K");
  OptionTarget t{command};
  t.load = &o.load;
  t.json = &o.json;
  applyOptions(spec, raw.options, t);
  if (o.times.empty() == (o.frames == 0))
    throw InputError("", "animate", "needs one of --times T1,T2,... or --frames K");
}

void parseValidate(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  ValidateOptions& o = command.validate;
  o.model = modelArgument(raw, "validate");
  if (o.model.empty()) throw InputError("", "validate", "needs a model: quatview validate MODEL");
  OptionTarget t{command};
  t.load = &o.load;
  t.json = &o.json;
  applyOptions(spec, raw.options, t);
}

void parseThumbnail(const CommandSpec& spec, const RawArgs& raw, Command& command) {
  if (raw.positional.size() != 3)
    throw InputError("", "thumbnail", "needs MODEL OUT.png SIZE: quatview thumbnail MODEL OUT.png SIZE");
  RenderOptions& r = command.thumbnail.render;
  r.model = raw.positional[0];
  r.output = raw.positional[1];
  // Thumbnails are 128 to 1024 pixels (freedesktop); 4096 bounds the frame memory well under its budget.
  r.width = r.height = static_cast<int>(parseWhole("SIZE", raw.positional[2], 1, 4096, "a size in pixels:"));
  r.view.backgroundKind = BackgroundKind::None;
  OptionTarget t{command};
  t.load = &r.load;
  applyOptions(spec, raw.options, t);
}

// ---- The files of a command, checked together after parsing and before any work ----

std::string lowerExtension(const std::string& path) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string extension = path.substr(dot);
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return extension;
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
    formats += separator + format;
    list += separator + allowed[i];
  }
  throw InputError("", flag,
                   std::string("quatview ") + verb + " " + formats + " here: \"" + path + "\" " +
                       (extension.empty() ? "has no extension" : "has the extension " + extension) + " (give it " +
                       list + why + ")");
}

// A file the command names, with the flag (or positional) that names it.
struct NamedFile {
  std::string what;  // "-o", "MODEL", ...
  std::string path;
};

// The device and inode of an existing file, or the absolute path (existing part resolved) of one to be made.
struct FileIdentity {
  bool exists = false;
  dev_t device = 0;
  ino_t inode = 0;
  std::string resolved;
};

std::string resolvedFolder(const std::string& folder) {
  char buffer[PATH_MAX];
  return ::realpath(folder.c_str(), buffer) ? std::string(buffer) : folder;
}

FileIdentity identify(const std::string& path, std::map<std::string, std::string>& folders) {
  FileIdentity id;
  struct stat status {};
  if (::stat(path.c_str(), &status) == 0) {
    id.exists = true;
    id.device = status.st_dev;
    id.inode = status.st_ino;
  }
  char buffer[PATH_MAX];
  if (::realpath(path.c_str(), buffer)) {
    id.resolved = buffer;
    return id;
  }
  const auto slash = path.find_last_of('/');
  const std::string folder = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  auto cached = folders.find(folder);
  if (cached == folders.end()) cached = folders.emplace(folder, resolvedFolder(folder)).first;
  id.resolved = cached->second + "/" + (slash == std::string::npos ? path : path.substr(slash + 1));
  return id;
}

bool same(const FileIdentity& a, const FileIdentity& b) {
  if (a.exists && b.exists) return a.device == b.device && a.inode == b.inode;
  return a.resolved == b.resolved;
}

// Outputs must be writable (a regular file or a new name in an existing folder) and name no input of the
// command nor each other. `frames` > 0: outputs[0] is a sequence pattern with that many frames.
void checkFiles(const std::vector<NamedFile>& inputs, const std::vector<NamedFile>& outputs, int frames = 0) {
  std::map<std::string, std::string> folders;
  std::vector<std::pair<const NamedFile*, FileIdentity>> known;
  for (const NamedFile& input : inputs)  // "-": standard input, no file
    if (!input.path.empty() && input.path != kStandardStream) known.emplace_back(&input, identify(input.path, folders));
  const auto conflict = [](const NamedFile& output, const std::string& path, const NamedFile& other) {
    const std::string shown = path == output.path ? "\"" + path + "\"" : "frame \"" + path + "\"";
    return InputError(
        "", output.what,
        shown + " is the same file as " + other.what + " \"" + other.path + "\"; refusing to overwrite it");
  };
  const auto check = [&](const NamedFile& output, const std::string& path) {
    try {
      requireOutputPath(path);
    } catch (const InputError& e) {
      throw InputError(e.path(), output.what, e.reason());
    }
    FileIdentity id = identify(path, folders);  // not const: returned by move
    for (const auto& [other, otherId] : known)
      if (same(id, otherId)) throw conflict(output, path, *other);
    return id;
  };
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedFile& output = outputs[i];
    if (output.path.empty() || output.path == kStandardStream) continue;  // "-": standard output (render -o only)
    if (i == 0 && frames > 0) {
      for (int k = 0; k < frames; ++k) check(output, framePath(output.path, k));
      continue;
    }
    known.emplace_back(&output, check(output, output.path));
  }
}

// `standardOutput`: -o may be "-" (render; a thumbnail's watchdog could cut a stream short).
void checkRenderFiles(const RenderOptions& o, bool standardOutput) {
  const bool coordinates = o.view.shading == Shading::Coordinates;
  // With --fps the frame count is known after loading: the first frame's path stands for all.
  checkFiles(
      {{"MODEL", o.model}, {"--keyframes", o.keyframes}, {"--environment", o.light.none() ? "" : o.light.environment}},
      {{"-o", o.output}, {"--depth", o.depth}}, o.sequence() ? (o.motion.fps > 0 ? 1 : sequenceFrameCount(o)) : 0);
  if (!o.depth.empty()) requireExtension("--depth", o.depth, {".pfm"});
  if (standardOutput && o.output == kStandardStream) return;  // runRender refuses a terminal
  if (o.sequence())
    requireExtension("-o", o.output, {".png"}, "; sequences write PNG frames");
  else
    requireExtension("-o", o.output,
                     coordinates ? std::vector<std::string>{".png", ".pfm"} : std::vector<std::string>{".png"},
                     coordinates ? "" : "; .pfm is for --shading coordinates");
}

void checkFiles(Command& command) {
  switch (command.kind) {
    case CommandKind::Render: checkRenderFiles(command.render, true); break;
    case CommandKind::Thumbnail: checkRenderFiles(command.thumbnail.render, false); break;
    case CommandKind::Compare: {
      const CompareCommandOptions& o = command.compare;
      checkFiles({{"ACTUAL", o.actual}, {"REFERENCE", o.reference}}, {{"--diff", o.diff}});
      if (!o.diff.empty()) requireExtension("--diff", o.diff, {".png"});
      break;
    }
    case CommandKind::Verify: {
      const VerifyOptions& o = command.verify;
      if (!o.image.empty()) requireExtension("--image", o.image, {".png", ".pfm"}, "", "reads");
      if (!o.depth.empty()) requireExtension("--depth", o.depth, {".pfm"}, "", "reads");
      // No outputs; the coordinates and the depth are two different images.
      std::map<std::string, std::string> folders;
      if (!o.image.empty() && !o.depth.empty() && same(identify(o.image, folders), identify(o.depth, folders)))
        throw InputError("", "--depth", "\"" + o.depth + "\" is the same file as --image \"" + o.image + "\"");
      break;
    }
    case CommandKind::View: {
      const ViewOptions& o = command.viewer;
      checkFiles({{"MODEL", o.model}, {"--keyframes", o.keyframes}, {"--replay", o.replay}},
                 {{"--record", o.record}, {"--screenshot", o.screenshot}});
      if (!o.screenshot.empty()) requireExtension("--screenshot", o.screenshot, {".png"});
      break;
    }
    default: break;
  }
}

}  // namespace

glm::quat parseOrientation(const std::string& flag, const std::string& text, std::vector<std::string>& warnings) {
  const auto v = parseNumbers(flag, text, 4, "W,X,Y,Z");
  const glm::quat q(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]),
                    static_cast<float>(v[3]));
  const auto unit = unitRotation(q);
  if (!unit) throw InputError("", flag, "\"" + text + "\" is a zero quaternion, which is no rotation");
  const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3]);
  if (std::abs(norm - 1.0) > 1e-6)
    warnings.push_back(flag + " " + text + " has norm " + std::to_string(norm) + "; normalised to " +
                       formatWxyz(*unit));
  return *unit;
}

glm::quat parseAxisAngle(const std::string& flag, const std::string& text) {
  const auto v = parseNumbers(flag, text, 4, "X,Y,Z,DEG");
  const glm::vec3 axis(glm::dvec3(v[0], v[1], v[2]));
  if (v[0] == 0 && v[1] == 0 && v[2] == 0) throw InputError("", flag, "\"" + text + "\" has a zero axis");
  return rotationFromAxisAngle(axis, static_cast<float>(v[3] * M_PI / 180.0));
}

Command parseCommandLine(const std::vector<std::string>& args) {
  Command command;
  // No command: the viewer (`quatview`, `quatview model.glb`, `quatview --size 800x600`).
  if (args.empty() || (args[0] != "--help" && args[0] != "-h" && args[0] != "--version" && !findCommand(args[0]) &&
                       args[0] != "help" && !looksLikeMistypedCommand(args[0]))) {
    std::vector<std::string> viewArgs{"view"};
    viewArgs.insert(viewArgs.end(), args.begin(), args.end());
    return parseCommandLine(viewArgs);
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    command.kind = CommandKind::Help;
    if (args.size() > 1) {
      if (!findCommand(args[1])) throw InputError("", args[1], "no such command; see quatview --help");
      command.helpTopic = args[1];
    }
    return command;
  }
  if (args[0] == "--version") {
    command.kind = CommandKind::Version;
    return command;
  }
  const CommandSpec* spec = findCommand(args[0]);
  if (!spec) {
    std::string best;
    for (const CommandSpec& s : commandSpecs())
      if (editDistance(args[0], s.name) <= 2 || (args[0].size() >= 2 && std::string(s.name).rfind(args[0], 0) == 0))
        best = s.name;
    throw InputError("", args[0],
                     "no such command" + (best.empty() ? "; see quatview --help" : " (did you mean " + best + "?)"));
  }
  if (std::find(args.begin() + 1, args.end(), "--help") != args.end()) {
    command.kind = CommandKind::Help;
    command.helpTopic = spec->name;
    return command;
  }
  const RawArgs raw = split(*spec, args, 1);
  const std::string name = spec->name;
  using Parse = void (*)(const CommandSpec&, const RawArgs&, Command&);
  const std::pair<const char*, std::pair<CommandKind, Parse>> parsers[] = {
      {"view", {CommandKind::View, parseView}},
      {"render", {CommandKind::Render, parseRender}},
      {"compare", {CommandKind::Compare, parseCompare}},
      {"verify", {CommandKind::Verify, parseVerify}},
      {"info", {CommandKind::Info, parseInfo}},
      {"animate", {CommandKind::Animate, parseAnimate}},
      {"thumbnail", {CommandKind::Thumbnail, parseThumbnail}},
      {"validate", {CommandKind::Validate, parseValidate}},
  };
  for (const auto& [command_name, parser] : parsers) {
    if (name != command_name) continue;
    command.kind = parser.first;
    if (command.kind == CommandKind::Render && raw.has("--batch")) {
      parseBatchCommand(*spec, raw, command);
      return command;  // each job's files are checked when the job is parsed
    }
    parser.second(*spec, raw, command);
  }
  checkFiles(command);
  return command;
}

Command parseBatchJob(const BatchDefaults& defaults, const std::vector<JobOption>& job) {
  const CommandSpec& spec = *findCommand("render");
  const auto specOf = [&spec](const std::string& flag) -> const OptionSpec* {
    for (const OptionSpec& o : spec.options)
      if (flag == o.name) return &o;
    return nullptr;
  };
  std::string model = defaults.model;
  std::vector<std::string> named, jobArgs;
  bool jobRotates = false;
  for (const JobOption& option : job) {
    const std::string pointer = "/" + option.name;
    const bool single = option.kind == JobOption::Kind::Value;
    if (option.name == "model") {
      if (!single) throw InputError("", pointer, "needs a file name");
      model = option.values[0];
      if (model == kStandardStream)
        throw InputError("", pointer, "a batch reads its models from files; - (standard input) can be read only once");
      continue;
    }
    if (option.name == "batch") throw InputError("", pointer, "a job cannot name another batch");
    if (option.name == "quiet" || option.name == "verbose")
      throw InputError("", pointer, "is the whole batch's: give --" + option.name + " with --batch");
    if (option.name == "output" && single && option.values[0] == kStandardStream)
      throw InputError("", pointer, "a batch writes its images to files (its standard output lists them), not to -");
    const std::string flag = option.name == "output" ? "-o" : "--" + option.name;
    const OptionSpec* found = option.name == "o" ? nullptr : specOf(flag);
    if (!found) unknownOption(flag, spec);
    const bool repeatable = isRotationFlag(flag) || flag == "--resource-dir" || flag == "--limit";
    if (!found->value && (option.kind == JobOption::Kind::Value || option.kind == JobOption::Kind::List))
      throw InputError("", pointer, "is a switch: true or false");
    if (found->value && (option.kind == JobOption::Kind::True || option.kind == JobOption::Kind::False))
      throw InputError("", pointer, std::string("needs a value: ") + found->value);
    if (option.kind == JobOption::Kind::List && !repeatable)
      throw InputError("", pointer, "takes one value, not a list (lists are for repeatable options)");
    if (option.kind == JobOption::Kind::True) jobArgs.push_back(flag);
    for (const std::string& value : option.values) {
      jobArgs.push_back(flag);
      jobArgs.push_back(value);
    }
    named.push_back(flag);
    jobRotates = jobRotates || isRotationFlag(flag);
  }
  std::vector<std::string> args{"render"};
  // A model named "-x" would read as a flag.
  if (!model.empty()) args.push_back(model[0] == '-' ? "./" + model : model);
  for (const auto& [flag, value] : defaults.options) {
    if (std::find(named.begin(), named.end(), flag) != named.end() || (jobRotates && isRotationFlag(flag))) continue;
    args.push_back(flag);
    if (specOf(flag)->value) args.push_back(value);
  }
  args.insert(args.end(), jobArgs.begin(), jobArgs.end());
  Command command = parseCommandLine(args);
  // A value such as "--help" is taken as the flag by the first look at the arguments.
  if (command.kind != CommandKind::Render || !command.render.batch.empty())
    throw InputError("", "", "is not a render job (a value reads as --help)");
  return command;
}

std::string helpText(const std::string& topic) {
  std::ostringstream out;
  const auto describe = [&out](const CommandSpec& spec) {
    out << "  " << spec.usage << "\n      " << spec.summary << "\n";
    for (const OptionSpec& o : spec.options) {
      std::string left = std::string(o.name) + (o.alias ? std::string(", ") + o.alias : "") +
                         (o.value ? std::string(" ") + o.value : "");
      out << "      " << left << std::string(left.size() < 34 ? 34 - left.size() : 1, ' ') << o.help << "\n";
    }
  };
  if (!topic.empty()) {
    describe(*findCommand(topic));
    if (topic == "view") out << "\n  Controls:\n" << kViewerControls;
    return out.str();
  }
  out << "quatview: a glTF 2.0 viewer whose rotations are quaternions done right.\n\n"
         "Commands:\n";
  for (const CommandSpec& spec : commandSpecs()) {
    describe(spec);
    out << "\n";
  }
  out << kRotationFlagsText << "\n" << kExitCodesText;
  return out.str();
}

int sequenceFrameCount(const RenderOptions& options, double duration) {
  if (options.turntable > 0) return options.turntable;
  if (options.motion.fps > 0) return static_cast<int>(std::floor(duration * options.motion.fps + 1e-9)) + 1;
  return options.frames;
}

std::string framePath(const std::string& pattern, int k) {
  const int size = std::snprintf(nullptr, 0, pattern.c_str(), k);
  std::vector<char> text(static_cast<std::size_t>(size) + 1);
  std::snprintf(text.data(), text.size(), pattern.c_str(), k);
  return text.data();
}

}  // namespace quatview
