#include "app/options.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "app/viewer.h"
#include "core/error.h"
#include "core/rotation.h"

namespace quatview {
namespace {

struct OptionSpec {
  const char* name;   // "--size"
  const char* value;  // "WxH", or nullptr for a switch
  const char* help;
};

struct CommandSpec {
  const char* name;
  const char* usage;
  const char* summary;
  std::vector<OptionSpec> options;
};

const std::vector<CommandSpec>& commandSpecs() {
  static const std::vector<CommandSpec> specs = {
      {"view",
       "quatview [view] [MODEL] [options]",
       "Open MODEL (default: the bundled model) in a window; drag to rotate (quatview view --help for the controls).",
       {{"--size", "WxH", "window size in screen coordinates (default 1280x720)"},
        {"--orientation", "W,X,Y,Z", "start orientation as a quaternion, scalar first"},
        {"--axis-angle", "X,Y,Z,DEG", "start orientation as a turn of DEG degrees about the axis X,Y,Z"},
        {"--projection", "perspective|ortho", "camera projection (default perspective)"},
        {"--background", "R,G,B", "background colour, sRGB 0-1"},
        {"--shading", "MODE", "lit (default), unlit, normals, silhouette or coordinates"},
        {"--no-hud", nullptr, "hide the orientation/statistics panel"},
        {"--record", "EVENTS.json", "write every input event, with its frame number, on exit"},
        {"--replay", "EVENTS.json", "play recorded events back frame by frame instead of live input"},
        {"--screenshot", "OUT.png", "save the last frame of the replay (or the first frame) without the HUD, and exit"},
        {"--benchmark", nullptr, "with --replay: print mean and 99th percentile frame time, and exit"},
        {"--keyframes", "KEYS.json", "load a keyframe track at start (Space plays it); Ctrl+S writes it back"}}},
      {"render",
       "quatview render [MODEL] -o OUT.png [options]",
       "Render MODEL (default: the bundled model) offscreen with OSMesa to a PNG. No display needed.",
       {{"-o", "OUT.png", "output PNG (required); same input and flags give the same bytes"},
        {"--size", "WxH", "image size in pixels (default 512x512)"},
        {"--orientation", "W,X,Y,Z", "model orientation as a quaternion, scalar first (normalised with a warning)"},
        {"--axis-angle", "X,Y,Z,DEG", "model orientation as a turn of DEG degrees about the axis X,Y,Z"},
        {"--projection", "perspective|ortho",
         "camera projection (default perspective, 45 degree vertical field of view)"},
        {"--background", "R,G,B", "background colour, sRGB 0-1 (default 0.16,0.17,0.19)"},
        {"--shading", "MODE", "lit (default), unlit, normals, silhouette or coordinates (see docs/TESTING.md)"},
        {"--bits", "8|16", "PNG sample depth for coordinates/normals (default 8); -o X.pfm writes floats"},
        {"--depth", "D.pfm", "also write the linear depth in scene units (PFM, +inf where empty)"},
        {"--keyframes", "KEYS.json", "render a sequence sampled from this keyframe track (with --frames)"},
        {"--frames", "N", "frames evenly spaced from the first to the last key time, both included"},
        {"--turntable", "N", "render N frames of a full turn (no repeated last frame), after the orientation flags"},
        {"--axis", "X,Y,Z", "the turntable's axis in view space (default 0,1,0)"}}},
      {"compare",
       "quatview compare ACTUAL.png REFERENCE.png [options]",
       "Compare two PNGs; exit 0 when they match, 1 when they differ, 2 when unreadable or of different sizes.",
       {{"--diff", "DIFF.png", "write an image that shows the differing pixels in magenta"},
        {"--tolerance", "LEVELS", "per-channel difference (0-255) a pixel may have and still match (default 8)"},
        {"--max-fraction", "F", "fraction of pixels (0-1) allowed over the tolerance (default 0.001)"}}},
      {"verify",
       "quatview verify [MODEL] --orientation W,X,Y,Z | --axis-angle X,Y,Z,DEG [options]",
       "Render MODEL's coordinates and depth, recover its orientation from the pixels (Horn's method) and "
       "compare it with the requested one; exit 1 above --max-error-deg.",
       {{"--orientation", "W,X,Y,Z", "the requested orientation (rotation flags compose as for render)"},
        {"--axis-angle", "X,Y,Z,DEG", "the requested orientation as a turn about an axis"},
        {"--projection", "perspective|ortho", "camera projection (default perspective)"},
        {"--size", "WxH", "size of the measuring render (default 512x512)"},
        {"--max-error-deg", "DEG", "largest angle allowed between recovered and requested (default 0.05)"},
        {"--image", "C.png|C.pfm", "measure this coordinates image (e.g. a window screenshot) instead of rendering"},
        {"--depth", "D.pfm", "the linear depth that goes with --image"}}},
      {"info",
       "quatview info [MODEL] [--json]",
       "Print what MODEL holds: scenes, nodes, meshes, primitives, vertices, triangles, materials, textures, "
       "animations and bounds.",
       {{"--json", nullptr, "print JSON instead of text"}}},
  };
  return specs;
}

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
  std::string best;
  std::size_t bestDistance = 4;  // further than this is no suggestion at all
  for (const OptionSpec& o : spec.options) {
    const std::size_t d = editDistance(arg, o.name);
    if (d < bestDistance) bestDistance = d, best = o.name;
  }
  throw InputError(
      "", arg,
      std::string("unknown option for ") + spec.name +
          (best.empty() ? "; see quatview help " + std::string(spec.name) : " (did you mean " + best + "?)"));
}

// "rendr": close to a command name and not a file, so a typo rather than a model.
bool looksLikeMistypedCommand(const std::string& word) {
  if (word.empty() || word[0] == '-' || std::ifstream(word).good()) return false;
  for (const CommandSpec& s : commandSpecs())
    if (editDistance(word, s.name) <= 2) return true;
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
    const auto option =
        std::find_if(spec.options.begin(), spec.options.end(), [&](const OptionSpec& o) { return arg == o.name; });
    if (option == spec.options.end()) unknownOption(arg, spec);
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

int parseDimension(const std::string& flag, const std::string& text, const std::string& item) {
  char* end = nullptr;
  const long v = std::strtol(item.c_str(), &end, 10);
  if (item.empty() || end != item.c_str() + item.size() || v < 1 || v > 16384)
    throw InputError("", flag, "\"" + text + "\" is not WxH with W and H whole numbers from 1 to 16384");
  return static_cast<int>(v);
}

double parseNumberIn(const std::string& flag, const std::string& text, double low, double high) {
  const double v = parseNumbers(flag, text, 1, "a number")[0];
  if (v < low || v > high)
    throw InputError("", flag, text + " is out of range (" + std::to_string(low) + " to " + std::to_string(high) + ")");
  return v;
}

// At most one positional: the model.
std::string modelArgument(const RawArgs& raw, const char* command) {
  if (raw.positional.size() > 1)
    throw InputError("", raw.positional[1], std::string("unexpected argument; ") + command + " takes one MODEL");
  return raw.positional.empty() ? "" : raw.positional[0];
}

// The flags render and view share; true when `flag` was one of them.
bool parseSceneFlag(const std::string& flag, const std::string& value, ViewSettings& view, int& width, int& height,
                    std::vector<std::string>& warnings) {
  if (flag == "--size") {
    const auto x = value.find('x');
    if (x == std::string::npos) throw InputError("", flag, "\"" + value + "\" is not WxH (e.g. 512x512)");
    width = parseDimension(flag, value, value.substr(0, x));
    height = parseDimension(flag, value, value.substr(x + 1));
  } else if (flag == "--orientation") {
    view.orientation = parseOrientation(flag, value, warnings) * view.orientation;
  } else if (flag == "--axis-angle") {
    view.orientation = parseAxisAngle(flag, value) * view.orientation;
  } else if (flag == "--projection") {
    if (value == "perspective")
      view.projection = Projection::Perspective;
    else if (value == "ortho" || value == "orthographic")
      view.projection = Projection::Orthographic;
    else
      throw InputError("", flag, "\"" + value + "\" is not perspective or ortho");
  } else if (flag == "--shading") {
    static const char* const names[] = {"lit", "unlit", "normals", "silhouette", "coordinates"};
    const auto it = std::find(std::begin(names), std::end(names), value);
    if (it == std::end(names))
      throw InputError("", flag, "\"" + value + "\" is not lit, unlit, normals, silhouette or coordinates");
    view.shading = static_cast<Shading>(it - std::begin(names));
  } else if (flag == "--background") {
    const auto c = parseNumbers(flag, value, 3, "R,G,B");
    for (double v : c)
      if (v < 0 || v > 1) throw InputError("", flag, "\"" + value + "\": each channel must be from 0 to 1");
    view.background = glm::vec3(glm::dvec3(c[0], c[1], c[2]));
  } else {
    return false;
  }
  // Products of unit quaternions drift by rounding only; a single flag's value is kept exactly.
  view.orientation = *unitRotation(view.orientation);
  return true;
}

int parseCount(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || v < 1 || v > 1000000)
    throw InputError("", flag, "\"" + text + "\" is not a whole number from 1 to 1000000");
  return static_cast<int>(v);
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

RenderOptions parseRender(const RawArgs& raw, std::vector<std::string>& warnings) {
  RenderOptions o;
  o.model = modelArgument(raw, "render");
  bool rotated = false;
  for (const auto& [flag, value] : raw.options) {
    if (parseSceneFlag(flag, value, o.view, o.width, o.height, warnings)) {
      rotated = rotated || flag == "--orientation" || flag == "--axis-angle";
      continue;
    }
    if (flag == "-o") {
      o.output = value;
    } else if (flag == "--bits") {
      if (value != "8" && value != "16") throw InputError("", flag, "\"" + value + "\" is not 8 or 16");
      o.bits = value == "16" ? 16 : 8;
    } else if (flag == "--depth") {
      o.depth = value;
    } else if (flag == "--keyframes") {
      o.keyframes = value;
    } else if (flag == "--frames") {
      o.frames = parseCount(flag, value);
    } else if (flag == "--turntable") {
      o.turntable = parseCount(flag, value);
    } else if (flag == "--axis") {
      const auto v = parseNumbers(flag, value, 3, "X,Y,Z");
      if (v[0] == 0 && v[1] == 0 && v[2] == 0) throw InputError("", flag, "\"" + value + "\" is a zero axis");
      o.turntableAxis = glm::normalize(glm::vec3(glm::dvec3(v[0], v[1], v[2])));
    }
  }
  if (o.output.empty()) throw InputError("", "-o", "render needs an output file: -o OUT.png");
  if (!o.keyframes.empty() && o.turntable) throw InputError("", "--turntable", "cannot be combined with --keyframes");
  if (!o.keyframes.empty() && rotated)
    throw InputError("", "--keyframes", "the track sets the orientation; drop --orientation/--axis-angle");
  if (!o.keyframes.empty() && !o.frames) throw InputError("", "--keyframes", "needs --frames N");
  if (o.frames && o.keyframes.empty()) throw InputError("", "--frames", "needs --keyframes KEYS.json");
  if (raw.has("--axis") && !o.turntable) throw InputError("", "--axis", "is the --turntable axis; add --turntable N");
  if (o.sequence() && !o.depth.empty()) throw InputError("", "--depth", "is for single renders, not sequences");
  if (o.sequence() && !isFramePattern(o.output))
    throw InputError("", "-o",
                     "\"" + o.output + "\" needs one frame number conversion for a sequence, e.g. frame_%04d.png");
  return o;
}

VerifyOptions parseVerify(const RawArgs& raw, std::vector<std::string>& warnings) {
  VerifyOptions o;
  o.model = modelArgument(raw, "verify");
  for (const auto& [flag, value] : raw.options) {
    if (parseSceneFlag(flag, value, o.view, o.width, o.height, warnings)) continue;
    if (flag == "--max-error-deg")
      o.maxErrorDegrees = parseNumberIn(flag, value, 0, 180);
    else if (flag == "--image")
      o.image = value;
    else if (flag == "--depth")
      o.depth = value;
  }
  if (!raw.has("--orientation") && !raw.has("--axis-angle"))
    throw InputError("", "verify", "needs the requested orientation: --orientation W,X,Y,Z or --axis-angle X,Y,Z,DEG");
  if (o.image.empty() != o.depth.empty()) throw InputError("", "--image", "--image and --depth go together");
  return o;
}

ViewOptions parseView(const RawArgs& raw, std::vector<std::string>& warnings) {
  ViewOptions o;
  o.model = modelArgument(raw, "view");
  for (const auto& [flag, value] : raw.options) {
    if (parseSceneFlag(flag, value, o.view, o.width, o.height, warnings)) continue;
    if (flag == "--no-hud")
      o.hud = false;
    else if (flag == "--record")
      o.record = value;
    else if (flag == "--replay")
      o.replay = value;
    else if (flag == "--screenshot")
      o.screenshot = value;
    else if (flag == "--benchmark")
      o.benchmark = true;
    else if (flag == "--keyframes")
      o.keyframes = value;
  }
  if (o.benchmark && o.replay.empty()) throw InputError("", "--benchmark", "needs --replay EVENTS.json to time");
  return o;
}

CompareCommandOptions parseCompare(const RawArgs& raw) {
  CompareCommandOptions o;
  if (raw.positional.size() != 2)
    throw InputError("", "compare", "needs two images: quatview compare ACTUAL.png REFERENCE.png");
  o.actual = raw.positional[0];
  o.reference = raw.positional[1];
  for (const auto& [flag, value] : raw.options) {
    if (flag == "--diff")
      o.diff = value;
    else if (flag == "--tolerance")
      o.compare.channelTolerance = static_cast<int>(parseNumberIn(flag, value, 0, 255));
    else if (flag == "--max-fraction")
      o.compare.maxDifferingFraction = parseNumberIn(flag, value, 0, 1);
  }
  return o;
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
      if (editDistance(args[0], s.name) <= 2) best = s.name;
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
  if (name == "view") {
    command.kind = CommandKind::View;
    command.viewer = parseView(raw, command.warnings);
  } else if (name == "verify") {
    command.kind = CommandKind::Verify;
    command.verify = parseVerify(raw, command.warnings);
  } else if (name == "render") {
    command.kind = CommandKind::Render;
    command.render = parseRender(raw, command.warnings);
  } else if (name == "compare") {
    command.kind = CommandKind::Compare;
    command.compare = parseCompare(raw);
  } else {
    command.kind = CommandKind::Info;
    command.info.model = modelArgument(raw, "info");
    command.info.json = raw.has("--json");
  }
  return command;
}

std::string helpText(const std::string& topic) {
  std::ostringstream out;
  const auto describe = [&out](const CommandSpec& spec) {
    out << "  " << spec.usage << "\n      " << spec.summary << "\n";
    for (const OptionSpec& o : spec.options) {
      std::string left = std::string(o.name) + (o.value ? std::string(" ") + o.value : "");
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
  out << "Rotation flags may be repeated: each one turns the model further, after the previous ones,\n"
         "about the camera's axes (x right, y up, z towards the viewer).\n\n"
         "Exit codes: 0 success; 1 compare found a difference; 2 bad usage or bad input;\n"
         "3 the system failed (no OpenGL context, cannot write a file).\n";
  return out.str();
}

}  // namespace quatview
