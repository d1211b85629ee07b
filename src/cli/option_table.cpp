// The option table: every command's flags, each bound to a typed field of its options struct.
#include "cli/option_table.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/rotation.h"
#include "core/view_presets.h"
#include "host/offscreen_host.h"
#include "render/view_settings.h"

namespace quatview {
namespace {

// ---- Binding: a row's Apply made from a member pointer and a value parser ----

// `field` of Part set to parse(flag, value).
template <typename Part, typename T, typename Parse>
Apply<Part> set(T Part::*field, Parse parse) {
  return [field, parse](Part& part, ParseState&, Text flag, Text value) { part.*field = parse(flag, value); };
}
template <typename Part>
Apply<Part> setTrue(bool Part::*field) {
  return [field](Part& part, ParseState&, Text, Text) { part.*field = true; };
}
// An Apply on the part `member` of Command.
template <typename Command, typename Part>
Apply<Command> on(Part Command::*member, Apply<Part> apply) {
  return [member, apply](Command& command, ParseState& state, Text flag, Text value) {
    apply(command.*member, state, flag, value);
  };
}
// The rows of a shared part (the loader's options, ...) as rows of the command that holds it as `member`.
template <typename Command, typename Part>
OptionRows<Command> lift(Part Command::*member, const OptionRows<Part>& rows) {
  OptionRows<Command> lifted;
  for (const OptionRow<Part>& row : rows) lifted.push_back({row.spec, on(member, row.apply)});
  return lifted;
}
template <typename Part>
OptionRows<Part> joined(std::initializer_list<OptionRows<Part>> parts) {
  OptionRows<Part> all;
  for (const OptionRows<Part>& rows : parts) all.insert(all.end(), rows.begin(), rows.end());
  return all;
}
template <typename Part>
OptionRows<Part> inGroup(const char* group, OptionRows<Part> rows) {
  for (OptionRow<Part>& row : rows) row.spec.group = group;
  return rows;
}

// ---- Value parsers as the rows use them: (flag, text) -> the field's type ----

std::string path(Text, Text value) { return value; }
const auto count = [](Text flag, Text value) { return parseCount(flag, value); };
const auto byteBudget = [](Text flag, Text value) { return parseByteBudget(flag, value); };
template <typename T>
auto numberIn(double low, double high) {
  return [low, high](Text flag, Text value) { return static_cast<T>(parseNumberIn(flag, value, low, high)); };
}
template <typename Enum, std::size_t N>
auto named(const EnumInfo<Enum> (&table)[N]) {
  return [&table](Text flag, Text value) { return parseEnum(flag, value, table); };
}
auto nonEmpty(const char* what) {
  return [what](Text flag, Text value) { return parseNonEmpty(flag, value, what); };
}
const auto selector = [](const char* what) { return nonEmpty(what); };
const auto environmentSource = [](Text flag, Text value) {
  if (value == "none") return EnvironmentSource::none();
  return EnvironmentSource::hdrFile(parseNonEmpty(flag, value, "FILE.hdr or none"));
};

// ---- Value kinds, for the completions ----

template <typename Enum, std::size_t N>
ValueKind wordsOf(const EnumInfo<Enum> (&table)[N]) {
  ValueKind kind;
  for (const EnumInfo<Enum>& row : table) kind.words.emplace_back(row.name);
  return kind;
}
ValueKind words(std::vector<std::string> list) { return {std::move(list), false, {}, false}; }
ValueKind file(std::vector<std::string> extensions = {}) { return {{}, true, std::move(extensions), false}; }
ValueKind folder() { return {{}, false, {}, true}; }
const ValueKind kFree{};  // numbers, names: nothing to complete
const ValueKind kSwitch{};
ValueKind models() { return file({".gltf", ".glb"}); }

OptionSpec option(const char* name, const char* value, const char* help, ValueKind kind, Repeat repeat = Repeat::Once) {
  return {name, value, help, std::move(kind), repeat};
}
OptionSpec flag(const char* name, const char* help) { return {name, nullptr, help, kSwitch}; }

// ---- The view: size, rotations (each composed after the previous), projection, look ----

template <typename Command>
Apply<Command> size() {
  return [](Command& c, ParseState&, Text flag, Text value) { parseSize(flag, value, c.width, c.height); };
}
// Products of unit quaternions drift by rounding only; a single flag's value is kept exactly.
void turn(ViewSettings& view, const glm::quat& before, const glm::quat& after) {
  view.orientation = *unitRotation(before * view.orientation * after);
}
const Apply<ViewSettings> kOrientation = [](ViewSettings& view, ParseState& state, Text flag, Text value) {
  turn(view, parseOrientation(flag, value, state.warnings), glm::quat(1, 0, 0, 0));
};
const Apply<ViewSettings> kAxisAngle = [](ViewSettings& view, ParseState&, Text flag, Text value) {
  turn(view, parseAxisAngle(flag, value), glm::quat(1, 0, 0, 0));
};
// Right-multiplied: the up axis is turned first, wherever the flag stands among the rotations.
const Apply<ViewSettings> kUp = [](ViewSettings& view, ParseState&, Text flag, Text value) {
  const glm::quat up = upAxisRotation(parseEnum(flag, value, kUpAxisInfo));
  turn(view, glm::quat(1, 0, 0, 0), up);
  view.up = glm::conjugate(up) * view.up;  // the scene axis the turns so far put on the screen's up
  view.upTurn = *unitRotation(view.upTurn * up);
};
// A view preset's turn of a +Y-up model, composed in order as --axis-angle is (so alone it is the
// preset, and the --up turn still comes first): the window's preset keys land on the same orientation.
const Apply<ViewSettings> kViewPreset = [](ViewSettings& view, ParseState&, Text flag, Text value) {
  turn(view, viewPresetTurn(parseEnum(flag, value, kViewPresetInfo)), glm::quat(1, 0, 0, 0));
};
const Apply<ViewSettings> kBackground = [](ViewSettings& view, ParseState&, Text flag, Text value) {
  if (const auto kind = enumValue(kBackgroundInfo, value)) {
    view.backgroundKind = *kind;
    return;
  }
  view.backgroundKind = BackgroundKind::Color;
  const auto c = parseNumbers(flag, value, 3, "R,G,B");
  for (double v : c)
    if (v < 0 || v > 1) throw InputError("", flag, "\"" + value + "\": each channel must be from 0 to 1");
  view.background = glm::vec3(glm::dvec3(c[0], c[1], c[2]));
};
const auto kOnOff = [](Text flag, Text value) {
  if (value != "on" && value != "off") throw InputError("", flag, "\"" + value + "\" is not on or off");
  return value == "on";
};

// "front|back|...": --view's values, from the preset table.
const char* viewPresetValues() {
  static const std::string values = enumNames(kViewPresetInfo, "|");
  return values.c_str();
}

template <typename Command>
OptionRows<Command> rotationRows(const char* orientationHelp, const char* axisAngleHelp) {
  return {{option("--orientation", "W,X,Y,Z", orientationHelp, kFree, Repeat::Many), on(&Command::view, kOrientation)},
          {option("--axis-angle", "X,Y,Z,DEG", axisAngleHelp, kFree, Repeat::Many), on(&Command::view, kAxisAngle)},
          {option("--view", viewPresetValues(),
                  "a view preset (the window's keys 1, 3, 7, 9 and Ctrl+): a turn composed in order with the rotation "
                  "flags, after --up",
                  wordsOf(kViewPresetInfo), Repeat::Many),
           on(&Command::view, kViewPreset)}};
}
template <typename Command>
OptionRow<Command> projectionRow(const char* help) {
  return {option("--projection", "perspective|ortho", help, wordsOf(kProjectionInfo)),
          on(&Command::view, set(&ViewSettings::projection, named(kProjectionInfo)))};
}

// The camera's framing, for view, render and verify.
const OptionRows<ViewSettings>& framingRows() {
  static const OptionRows<ViewSettings> rows = inGroup<ViewSettings>(
      "Framing (view, render, verify)",
      {{option("--fov", "DEG", "vertical field of view of the perspective camera (default 45)", kFree),
        [](ViewSettings& view, ParseState&, Text flag, Text value) {
          view.fovY = static_cast<float>(parseNumberIn(flag, value, 1, 179) * M_PI / 180.0);
        }},
       {option("--zoom", "F", "magnification over the fitted view (default 1; 2 is twice as close)", kFree),
        set(&ViewSettings::zoom, numberIn<float>(0.01, 100))},
       {option("--up", "+Y|-Y|+X|-X|+Z|-Z",
               "the model's up axis, turned to the screen's up before any rotation flag "
               "(default +Y, as glTF; +Z for Z-up models)",
               wordsOf(kUpAxisInfo), Repeat::Many),  // each --up turns further, as the rotation flags
        kUp}});
  return rows;
}

// The outline's choices of nodes: what is drawn (view, render, verify) and the part framed (view, render;
// verify measures against the whole model's framing).
OptionRows<NodeChoices> nodeRows(bool framing) {
  OptionRows<NodeChoices> rows{
      {option("--hide", "N|NAME",
              "do not draw node N (or the one named NAME) and its subtree; the framing stays the whole model's "
              "(repeatable)",
              kFree, Repeat::Many),
       [](NodeChoices& nodes, ParseState&, Text flag, Text value) {
         nodes.hide.push_back(parseNonEmpty(flag, value, "a node index or name"));
       }},
      {option("--isolate", "N|NAME", "draw only node N's (or NAME's) subtree; the framing stays the whole model's",
              kFree),
       set(&NodeChoices::isolate, selector("a node index or name"))}};
  if (framing)
    rows.push_back({option("--frame-node", "N|NAME",
                           "view and render: fit the view to node N's (or NAME's) subtree, hidden parts included, as "
                           "the outline's frame does",
                           kFree),
                    set(&NodeChoices::frame, selector("a node index or name"))});
  return inGroup<NodeChoices>("Parts (view, render, verify)", rows);
}

// The help of compare --metric: its names and meanings from the one table.
const char* metricHelp() {
  static const std::string help = [] {
    std::string text = "how the images are compared (default pixel): ";
    for (const auto& row : kMetricInfo)
      text += std::string(row.name) + " " + row.help + (&row == std::end(kMetricInfo) - 1 ? "" : "; ");
    return text;
  }();
  return help.c_str();
}

// The help of compare --threshold, its defaults from image/metrics.h.
const char* thresholdHelp() {
  static const std::string help = [] {
    char text[256];
    std::snprintf(text, sizeof text,
                  "the metric's pass mark: pixel the largest differing fraction (as --max-fraction), ssim the least "
                  "mean SSIM (default %g), flip the largest mean error (default %g)",
                  kDefaultSsimThreshold, kDefaultFlipThreshold);
    return std::string(text);
  }();
  return help.c_str();
}

// The help of --shading: its names from the one table.
const char* shadingHelp() {
  static const std::string help =
      "lit (default), unlit, normals, silhouette, coordinates (docs/TESTING.md), or a PBR "
      "input: " +
      [] {
        std::string inputs;
        for (const auto& row : kShadingInfo)
          if (row.value > Shading::Coordinates) inputs += (inputs.empty() ? "" : ", ") + std::string(row.name);
        return inputs;
      }();
  return help.c_str();
}

// The picture's light and look, for render and view.
template <typename Command>
OptionRows<Command> lookRows() {
  return inGroup<Command>(
      "Look (view, render)",
      {{option("--shading", "MODE", shadingHelp(), wordsOf(kShadingInfo)),
        on(&Command::view, set(&ViewSettings::shading, named(kShadingInfo)))},
       {option("--background", "R,G,B|environment|none",
               "background colour, sRGB 0-1, the blurred environment, or none: RGBA with alpha = coverage",
               wordsOf(kBackgroundInfo)),
        on(&Command::view, kBackground)},
       {option("--environment", "FILE.hdr|none",
               "image-based light: an equirectangular Radiance HDR (default: the bundled studio); none for no image "
               "light",
               [] {
                 ValueKind kind = file({".hdr"});
                 kind.words = {"none"};
                 return kind;
               }()),
        on(&Command::light, set(&LightOptions::environment, environmentSource))},
       {option("--exposure", "EV", "exposure in stops before tone mapping (default 0)", kFree),
        on(&Command::view, set(&ViewSettings::exposure, numberIn<float>(-20, 20)))},
       {option("--tonemap", "pbr-neutral|aces|none", "tone mapper (default pbr-neutral, as the Khronos Sample Viewer)",
               wordsOf(kToneMapInfo)),
        on(&Command::view, set(&ViewSettings::toneMap, named(kToneMapInfo)))},
       {option("--point-size", "PX", "size of POINTS primitives in pixels (default 1)", kFree),
        on(&Command::view, set(&ViewSettings::pointSize, numberIn<float>(1, 64)))},
       {flag("--grid", "draw a ground grid under the model, across its up axis (--up)"),
        on(&Command::view, setTrue(&ViewSettings::grid))},
       {flag("--shadow", "draw a soft contact shadow of the model on the ground under it (the grid's plane)"),
        on(&Command::view, setTrue(&ViewSettings::shadow))},
       {flag("--wireframe", "draw every triangle's edges over the shaded model"),
        on(&Command::view, setTrue(&ViewSettings::wireframe))},
       {option("--energy-compensation", "on|off",
               "image light with the Sample Viewer's multiple-scattering compensation (default on), or off: the split "
               "sum of glTF Appendix B's BRDF alone",
               words({"on", "off"})),
        on(&Command::view, set(&ViewSettings::energyCompensation, kOnOff))},
       {option("--camera", "N|NAME", "look through the file's camera N (or the one named NAME)", kFree),
        on(&Command::motion, set(&MotionOptions::camera, selector("a camera index or name")))},
       {option("--variant", "N|NAME", "draw the file's material variant N or NAME (KHR_materials_variants)", kFree),
        on(&Command::motion, set(&MotionOptions::variant, selector("a variant index or name")))}});
}

// ---- Shared groups ----

// The loader's flags, for every command that loads a model.
const OptionRows<LoadOptions>& loadRows() {
  static const OptionRows<LoadOptions> rows = inGroup<LoadOptions>(
      "Loading (every command that reads a model)",
      {{option("--resource-dir", "DIR", "a folder besides the model's own that its URIs may name (repeatable)",
               folder(), Repeat::Many),
        [](LoadOptions& load, ParseState&, Text flag, Text value) {
          struct stat status {};
          if (value.empty() || ::stat(value.c_str(), &status) != 0)
            throw InputError("", flag, "\"" + value + "\" does not exist (it must be a directory)");
          if (!S_ISDIR(status.st_mode)) throw InputError("", flag, "\"" + value + "\" is not a directory");
          load.resourceDirs.push_back(value);
        }},
       {flag("--strict", "refuse a model with warnings too"), setTrue(&LoadOptions::strict)},
       {option("--scene", "N|NAME", "the glTF scene to draw (default: the file's)", kFree),
        set(&LoadOptions::scene, selector("a scene index or name"))},
       {option(
            "--limit", "NAME=N", "raise or lower one of the loader's budgets (repeatable; docs/CLI.md)",
            [] {
              ValueKind kind;
              for (const LoadLimit& l : loadLimitTable()) kind.words.push_back(std::string(l.name) + "=");
              return kind;
            }(),
            Repeat::Many),
        [](LoadOptions& load, ParseState&, Text flag, Text value) {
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
          load.limits.*(limit->field) =
              parseWhole(flag, value.substr(eq + 1), 0, std::numeric_limits<std::int64_t>::max(), name + "=N with N");
        }}});
  return rows;
}

// What goes to stderr, for every command (messages.h): the parse state's, not the command's.
template <typename Command>
OptionRows<Command> messageRows() {
  return inGroup<Command>(
      "Messages (every command)",
      {{flag("--quiet", "no warnings or progress on stderr (the one line of an error still is)"),
        [](Command&, ParseState& state, Text flag, Text) {
          if (state.verbosity == Verbosity::Verbose) throw InputError("", flag, "contradicts --verbose");
          state.verbosity = Verbosity::Quiet;
        }},
       {flag("--verbose",
             "also say on stderr what was loaded, the OpenGL backend, what was written and how long each step took"),
        [](Command&, ParseState& state, Text flag, Text) {
          if (state.verbosity == Verbosity::Quiet) throw InputError("", flag, "contradicts --quiet");
          state.verbosity = Verbosity::Verbose;
        }}});
}

template <typename Command>
OptionRows<Command> loadAndMessageRows() {
  return joined<Command>({lift(&Command::load, loadRows()), messageRows<Command>()});
}

template <typename Command>
OptionRow<Command> jsonRow(const char* help) {
  return {flag("--json", help), setTrue(&Command::json)};
}
template <typename Command>
OptionRow<Command> backendRow() {
  return {
      option("--backend", "osmesa|egl|auto",
             "OpenGL backend (default auto: a GPU through EGL if there is one, else OSMesa)", wordsOf(kBackendInfo)),
      set(&Command::backend, named(kBackendInfo))};
}
template <typename Command>
OptionRow<Command> maxImageBytesRow(const char* help) {
  return {option("--max-image-bytes", "N", help, kFree), set(&Command::maxImageBytes, byteBudget)};
}
template <typename Command>
OptionRow<Command> maxFrameBytesRow(const char* help) {
  return {option("--max-frame-bytes", "N", help, kFree), set(&Command::maxFrameBytes, byteBudget)};
}

const Apply<MotionOptions> kAnimation = set(&MotionOptions::animation, selector("an animation index or name"));

}  // namespace

template <>
const CommandTable<ViewOptions>& commandTable<ViewOptions>() {
  using C = ViewOptions;
  static const CommandTable<C> table{
      "view", "quatview [view] [MODEL] [options]",
      "Open MODEL (default: the bundled model) in a window; drag to rotate (quatview help view for the controls).",
      models(),
      joined<C>({
          {{option("--size", "WxH", "window size in screen coordinates (default 1280x720)", kFree), size<C>()}},
          rotationRows<C>("start orientation as a quaternion, scalar first",
                          "start orientation as a turn of DEG degrees about the axis X,Y,Z"),
          {projectionRow<C>("camera projection (default perspective)")},
          {{option("--rotation", "arcball|orbit",
                   "what a left drag does: Shoemake's arcball (default), or orbit about the up axis (--up) with the "
                   "up kept up (A switches)",
                   wordsOf(kRotationModeInfo)),
            set(&C::rotation, named(kRotationModeInfo))}},
          lift(&C::view, framingRows()),
          lookRows<C>(),
          lift(&C::nodes, nodeRows(true)),
          {{option("--animation", "N|NAME", "the file's animation to play on open (default: the first)", kFree),
            on(&C::motion, kAnimation)},
           {flag("--no-hud", "hide the orientation/statistics panel and the axes gizmo"),
            [](C& c, ParseState&, Text, Text) { c.hud = false; }},
           {option("--hud-scale", "F",
                   "scale the HUD's text and spacing by F, 0.5-4 (default: the monitor's content scale, as the "
                   "desktop sets it)",
                   kFree),
            set(&C::hudScale, numberIn<float>(0.5, 4))},
           {flag("--hud-layout",
                 "print where the HUD put its panels and the gizmo (`hud-layout: display WxH; NAME X Y W H "
                 "open|collapsed; ...`) and what it says (`hud-text: frame T ms (R fps) | modes: ... | notice: ...`) "
                 "whenever that changes"),
            setTrue(&C::hudLayout)},
           {flag("--watch",
                 "reload the model when its file changes on disk (polled 4 times a second), keeping the orientation; "
                 "a file that fails to load (still being written) shows its error and the model before stays"),
            setTrue(&C::watch)},
           {option("--record", "EVENTS.json", "write every input event, with its frame number, on exit",
                   file({".json"})),
            set(&C::record, path)},
           {option("--replay", "EVENTS.json", "play recorded events back frame by frame instead of live input",
                   file({".json"})),
            set(&C::replay, path)},
           {option("--screenshot", "OUT.png",
                   "save the last frame of the replay (or the first frame) without the HUD, and exit", file({".png"})),
            set(&C::screenshot, path)},
           {flag("--benchmark", "with --replay: print mean and 99th percentile frame time, and exit"),
            setTrue(&C::benchmark)},
           {option("--keyframes", "KEYS.json", "load a keyframe track at start (Space plays it); Ctrl+S writes it back",
                   file({".json"})),
            set(&C::keyframes, path)}},
          loadAndMessageRows<C>(),
      })};
  return table;
}

template <>
const CommandTable<RenderOptions>& commandTable<RenderOptions>() {
  using C = RenderOptions;
  static const CommandTable<C> table{
      "render", "quatview render [MODEL] -o OUT.png [options]",
      "Render MODEL (default: the bundled model) offscreen (OSMesa or EGL) to a PNG. No display needed.", models(),
      joined<C>({
          {{[] {
              OptionSpec spec =
                  option("-o", "OUT.png",
                         "output PNG (required; - for standard output; a sequence's frames as one animated .webp); "
                         "same input and flags give the same bytes",
                         file({".png", ".pfm", ".webp"}));
              spec.alias = "--output";
              return spec;
            }(),
            set(&C::output, path)},
           {option("--size", "WxH", "image size in pixels (default 512x512)", kFree), size<C>()}},
          rotationRows<C>("model orientation as a quaternion, scalar first (normalised with a warning)",
                          "model orientation as a turn of DEG degrees about the axis X,Y,Z"),
          {projectionRow<C>("camera projection (default perspective, 45 degree vertical field of view)")},
          lift(&C::view, framingRows()),
          lookRows<C>(),
          lift(&C::nodes, nodeRows(true)),
          {{option("--animation", "N|NAME", "pose the model by the file's animation N (or the one named NAME)", kFree),
            on(&C::motion, kAnimation)},
           {option("--time", "T", "with --animation: the time in seconds (default the animation's start)", kFree),
            on(&C::motion, Apply<MotionOptions>([](MotionOptions& motion, ParseState&, Text flag, Text value) {
              motion.time = parseNumberIn(flag, value, 0, 1e9);
              motion.timeGiven = true;
            }))},
           {option("--fps", "F", "with --animation: a sequence of frames 1/F s apart over the animation", kFree),
            on(&C::motion, set(&MotionOptions::fps, numberIn<double>(0.001, 10000)))},
           {option("--bits", "8|16",
                   "PNG sample depth for --shading coordinates or normals (default 8; 16 for single renders); -o X.pfm "
                   "writes floats",
                   words({"8", "16"})),
            set(&C::bits,
                [](Text flag, Text value) {
                  if (value != "8" && value != "16") throw InputError("", flag, "\"" + value + "\" is not 8 or 16");
                  return value == "16" ? 16 : 8;
                })},
           {option("--depth", "D.pfm", "also write the linear depth in scene units (PFM, +inf where empty)",
                   file({".pfm"})),
            set(&C::depth, path)},
           {option(
                "--pick", "X,Y",
                "print what the image's pixel X,Y (from the top-left) shows as one JSON line (repeatable; docs/CLI.md)",
                kFree, Repeat::Many),
            [](C& c, ParseState&, Text flag, Text value) {
              const std::size_t comma = value.find(',');
              if (comma == std::string::npos) throw InputError("", flag, "\"" + value + "\" is not X,Y");
              const auto coordinate = [&](Text text) {
                return static_cast<int>(parseWhole(flag, text, 0, kMaxImageDimension - 1, "a pixel column or row"));
              };
              c.picks.emplace_back(coordinate(value.substr(0, comma)), coordinate(value.substr(comma + 1)));
              if (c.picks.size() > 10000) throw InputError("", flag, "is given more than 10000 times");
            }},
           {flag("--measure",
                 "with --pick: also print the distance between each pair of picks (1 and 2, 3 and 4, ...)"),
            setTrue(&C::measure)},
           {option("--keyframes", "KEYS.json", "render a sequence sampled from this keyframe track (with --frames)",
                   file({".json"})),
            set(&C::keyframes, path)},
           {option("--frames", "N",
                   "frames evenly spaced over the keyframe track and/or the animation, both ends included", kFree),
            set(&C::frames, count)},
           {option("--turntable", "N",
                   "render N frames of a full turn (no repeated last frame), after the orientation flags", kFree),
            set(&C::turntable, count)},
           {option("--axis", "X,Y,Z", "the turntable's axis in view space (default 0,1,0)", kFree),
            set(&C::turntableAxis, [](Text flag, Text value) { return parseDirection(flag, value); })},
           {option("--elevation", "DEG",
                   "raise the camera DEG degrees (-90 to 90) over the turntable: the model turns about its own up axis",
                   kFree),
            set(&C::turntableElevation,
                [](Text flag, Text value) { return static_cast<float>(parseNumberIn(flag, value, -90, 90)); })},
           maxFrameBytesRow<C>("memory budget of one frame in bytes (default 1073741824; docs/CLI.md)"),
           // Never applied to a RenderOptions: the parser makes a render given --batch a BatchCommand.
           {option("--batch", "JOBS.jsonl|-",
                   "render every job of a JSON Lines file (- for standard input) in one process; the other flags are "
                   "every job's defaults (docs/CLI.md)",
                   file({".jsonl"})),
            nullptr},
           backendRow<C>()},
          loadAndMessageRows<C>(),
      })};
  return table;
}

template <>
const CommandTable<CompareCommandOptions>& commandTable<CompareCommandOptions>() {
  using C = CompareCommandOptions;
  static const CommandTable<C> table{
      "compare", "quatview compare ACTUAL.png REFERENCE.png [options]",
      "Compare two PNGs; exit 0 when they match, 1 when they differ, 2 when unreadable or of different sizes.",
      file({".png"}),
      joined<C>(
          {{{option("--diff", "DIFF.png",
                    "write the metric's error map: the differing pixels in magenta (pixel), 1 - SSIM as grey (ssim), "
                    "the FLIP error through magma (flip)",
                    file({".png"})),
             set(&C::diff, path)},
            {option("--metric", "pixel|ssim|flip", metricHelp(), wordsOf(kMetricInfo)),
             on(&C::metric, set(&MetricOptions::metric, named(kMetricInfo)))},
            {option("--threshold", "X", thresholdHelp(), kFree),
             on(&C::metric,
                set(&MetricOptions::threshold,
                    [](Text flag, Text value) { return std::optional<double>(parseNumberIn(flag, value, -1, 1)); }))},
            {option("--tolerance", "LEVELS",
                    "per-channel difference (0-255) a pixel may have and still match (default 8)", kFree),
             on(&C::metric, on(&MetricOptions::pixel, set(&CompareOptions::channelTolerance,
                                                          [](Text flag, Text value) {
                                                            return static_cast<int>(parseWhole(flag, value, 0, 255));
                                                          })))},
            {option("--max-fraction", "F", "fraction of pixels (0-1) allowed over the tolerance (default 0.001)",
                    kFree),
             on(&C::metric,
                on(&MetricOptions::pixel, set(&CompareOptions::maxDifferingFraction, numberIn<double>(0, 1))))},
            {flag("--anti-aliasing",
                  "pixel: a differing pixel on an edge whose difference a neighbour explains does not count "
                  "(pixelmatch's test)"),
             on(&C::metric, setTrue(&MetricOptions::antiAliasing))},
            {flag("--mask-background", "leave out the pixels transparent (alpha 0) in both images"),
             on(&C::metric, setTrue(&MetricOptions::maskBackground))},
            maxImageBytesRow<C>("largest decoded size of each image in bytes (default 268435456)"),
            jsonRow<C>("print one JSON object instead of text (docs/CLI.md)")},
           messageRows<C>()})};
  return table;
}

template <>
const CommandTable<VerifyOptions>& commandTable<VerifyOptions>() {
  using C = VerifyOptions;
  static const CommandTable<C> table{
      "verify", "quatview verify [MODEL] --orientation W,X,Y,Z | --axis-angle X,Y,Z,DEG [options]",
      "Render MODEL's coordinates and depth, recover its orientation from the pixels (Horn's method) and "
      "compare it with the requested one; exit 1 above --max-error-deg.",
      models(),
      joined<C>({
          rotationRows<C>("the requested orientation (rotation flags compose as for render)",
                          "the requested orientation as a turn about an axis"),
          {projectionRow<C>("camera projection (default perspective)")},
          lift(&C::view, framingRows()),
          lift(&C::nodes, nodeRows(false)),
          {{option("--size", "WxH", "size of the measuring render (default 512x512)", kFree), size<C>()},
           {option("--camera", "N|NAME",
                   "measure through the file's camera (turns about the sphere centre in its axes)", kFree),
            set(&C::camera, selector("a camera index or name"))},
           {option("--variant", "N|NAME", "measure the file's material variant N or NAME (its alpha masks)", kFree),
            set(&C::variant, selector("a variant index or name"))},
           {option("--max-error-deg", "DEG", "largest angle allowed between recovered and requested (default 0.05)",
                   kFree),
            set(&C::maxErrorDegrees, numberIn<double>(0, 180))},
           {option("--image", "C.png|C.pfm",
                   "measure this coordinates image (e.g. a window screenshot) instead of rendering",
                   file({".png", ".pfm"})),
            set(&C::image, path)},
           {option("--depth", "D.pfm", "the linear depth that goes with --image", file({".pfm"})),
            set(&C::depth, path)},
           maxImageBytesRow<C>("largest decoded size of --image and --depth in bytes (default 268435456)"),
           maxFrameBytesRow<C>("memory budget of the measuring frame in bytes (default 1073741824)"),
           backendRow<C>(),
           jsonRow<C>("print one JSON object instead of text (docs/CLI.md)")},
          loadAndMessageRows<C>(),
      })};
  return table;
}

template <>
const CommandTable<InfoOptions>& commandTable<InfoOptions>() {
  using C = InfoOptions;
  static const CommandTable<C> table{
      "info", "quatview info [MODEL...] [--json] [options]",
      "Print what each MODEL holds: scenes, nodes, meshes, primitives, vertices, triangles, materials, textures, "
      "animations and bounds.",
      models(),
      joined<C>({{jsonRow<C>("print JSON instead of text: one object per model, a line each (JSON Lines)")},
                 loadAndMessageRows<C>()})};
  return table;
}

template <>
const CommandTable<AnimateOptions>& commandTable<AnimateOptions>() {
  using C = AnimateOptions;
  static const CommandTable<C> table{
      "animate", "quatview animate MODEL (--times T1,T2,... | --frames K) [--animation N|NAME] [--json] [options]",
      "Print, at each time, every node the file's animation moves: local translation, rotation (W,X,Y,Z), "
      "scale, morph weights and world matrix (docs/CLI.md).",
      models(),
      joined<C>(
          {{{option("--animation", "N|NAME", "the animation (default: the first)", kFree),
             set(&C::animation, selector("an animation index or name"))},
            {option("--times", "T1,T2,...", "sample at these times in seconds (repeatable: the lists add up)", kFree,
                    Repeat::Many),
             [](C& c, ParseState&, Text flag, Text value) {
               std::size_t start = 0;
               while (start <= value.size()) {
                 const std::size_t comma = std::min(value.find(',', start), value.size());
                 c.times.push_back(parseNumberIn(flag, value.substr(start, comma - start), -1e9, 1e9));
                 if (c.times.size() > 1000000) throw InputError("", flag, "has more than 1000000 times");
                 start = comma + 1;
               }
             }},
            {option("--frames", "K", "sample at K times evenly spaced over the animation, both ends included", kFree),
             set(&C::frames, count)},
            jsonRow<C>("print JSON instead of text")},
           loadAndMessageRows<C>()})};
  return table;
}

template <>
const CommandTable<ThumbnailOptions>& commandTable<ThumbnailOptions>() {
  using C = ThumbnailOptions;
  static const CommandTable<C> table{
      "thumbnail", "quatview thumbnail MODEL OUT.png SIZE [options]",
      "Write a SIZE x SIZE PNG of MODEL with a transparent background, for file managers (the freedesktop "
      "thumbnailer convention); exit 3 without an output when it takes longer than the time limit.",
      file(),
      joined<C>({{{option("--time-limit", "SECONDS", "give up after this long (default 20)", kFree),
                   set(&C::timeLimitSeconds, numberIn<double>(0.001, 3600))}},
                 lift(&C::render, lift(&RenderOptions::load, loadRows())),
                 messageRows<C>()})};
  return table;
}

template <>
const CommandTable<ValidateOptions>& commandTable<ValidateOptions>() {
  using C = ValidateOptions;
  static const CommandTable<C> table{
      "validate", "quatview validate MODEL... [--json] [options]",
      "Check each MODEL against glTF 2.0 and quatview's limits; print every error and warning with its place; "
      "exit 1 when one has errors (or warnings, with --strict).",
      models(),
      joined<C>({{jsonRow<C>("print the reports as JSON: one object per model, a line each (JSON Lines)")},
                 loadAndMessageRows<C>()})};
  return table;
}

template <>
const CommandTable<TestOptions>& commandTable<TestOptions>() {
  using C = TestOptions;
  static const CommandTable<C> table{
      "test", "quatview test SUITE.json|SUITE.jsonl [options] | quatview test --merge DIR... [options]",
      "Render every case of SUITE and compare each with its baseline PNG (and, where the case asks, the "
      "orientation read back from the pixels); exit 0 when all pass, 1 when any fails, 2 for a bad suite.",
      file({".json", ".jsonl"}),
      joined<C>(
          {{{option("--baselines", "DIR",
                    "the baseline PNGs, one per case named NAME.png (default: SUITE_STEM.baselines "
                    "beside the suite)",
                    folder()),
             set(&C::baselines, nonEmpty("a folder"))},
            {option("--update", "new|failed|all",
                    "write the baselines of the new cases, of the new and failed ones, or of all (atomically; each "
                    "one changed is printed)",
                    wordsOf(kSuiteUpdateInfo)),
             set(&C::update, named(kSuiteUpdateInfo))},
            {option("--report", "DIR",
                    "write DIR/results.json, every case's expected, actual and diff images and the report page "
                    "DIR/index.html",
                    folder()),
             set(&C::report, nonEmpty("a folder"))},
            {option("--junit", "FILE.xml", "write the results as JUnit XML (one testcase per case)", file({".xml"})),
             set(&C::junit, nonEmpty("a file"))},
            {option("--json", "FILE.json", "write the results document (docs/CLI.md) to FILE", file({".json"})),
             set(&C::json, nonEmpty("a file"))},
            {flag("--merge",
                  "join the results of shards (each operand a --report folder or its results.json) into one "
                  "--report, --junit and --json"),
             setTrue(&C::merge)},
            {option("--jobs", "N", "render in N worker processes, each with its own OpenGL context (default 1)", kFree),
             set(&C::jobs, [](Text flag, Text value) { return static_cast<int>(parseWhole(flag, value, 1, 64)); })},
            {option("--shard", "K/N",
                    "run the K-th of N shares of the cases, chosen by a hash of each name (default: GitLab's "
                    "CI_NODE_INDEX/CI_NODE_TOTAL when set, else 1/1)",
                    kFree),
             [](C& c, ParseState&, Text flag, Text value) { parseShard(flag, value, c.shardIndex, c.shardTotal); }},
            maxImageBytesRow<C>("largest decoded size of each baseline in bytes (default 268435456)")},
           messageRows<C>()})};
  return table;
}

namespace {
template <typename Command>
CommandSpec specOf(const CommandTable<Command>& table) {
  CommandSpec spec{table.name, table.usage, table.summary, table.operands, {}};
  for (const OptionRow<Command>& row : table.rows) spec.options.push_back(row.spec);
  return spec;
}
}  // namespace

const std::vector<CommandSpec>& commandSpecs() {
  static const std::vector<CommandSpec> specs = {
      specOf(commandTable<ViewOptions>()),           specOf(commandTable<RenderOptions>()),
      specOf(commandTable<CompareCommandOptions>()), specOf(commandTable<VerifyOptions>()),
      specOf(commandTable<InfoOptions>()),           specOf(commandTable<AnimateOptions>()),
      specOf(commandTable<ThumbnailOptions>()),      specOf(commandTable<ValidateOptions>()),
      specOf(commandTable<TestOptions>()),
  };
  return specs;
}

const CommandSpec* findCommand(const std::string& name) {
  for (const CommandSpec& spec : commandSpecs())
    if (name == spec.name) return &spec;
  return nullptr;
}

std::vector<OptionGroup> optionGroups() {
  std::vector<OptionGroup> groups;
  for (const CommandSpec& spec : commandSpecs())
    for (const OptionSpec& o : spec.options) {
      if (!o.group) continue;
      auto group = std::find_if(groups.begin(), groups.end(),
                                [&](const OptionGroup& g) { return std::string(g.name) == o.group; });
      if (group == groups.end()) group = groups.insert(groups.end(), OptionGroup{o.group, {}});
      if (std::none_of(group->options.begin(), group->options.end(),
                       [&](const OptionSpec* known) { return std::string(known->name) == o.name; }))
        group->options.push_back(&o);
    }
  return groups;
}

}  // namespace quatview
