// Command-line parsing: defaults, composition order of rotation flags, and errors naming the flag.
#include <gtest/gtest.h>
#include <cstdlib>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "cli/option_table.h"
#include "cli/options.h"
#include "core/error.h"
#include "core/rotation.h"
#include "host/offscreen_host.h"
#include "render/view_settings.h"

using namespace quatview;

namespace {
// The model of a command given none; the parser never opens it.
const std::string kBundledModel = "bundled.gltf";

CommandLine parse(const std::vector<std::string>& args) { return parseCommandLine(args, kBundledModel); }

std::string errorOf(const std::vector<std::string>& args) {
  try {
    parse(args);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(RenderOptions, Defaults) {
  const CommandLine c = parse({"render", "-o", "out.png"});
  ASSERT_TRUE(std::holds_alternative<RenderOptions>(c.command));
  EXPECT_EQ(c.as<RenderOptions>().model, kBundledModel);  // resolved by the parser, once
  EXPECT_EQ(c.as<RenderOptions>().width, 512);
  EXPECT_EQ(c.as<RenderOptions>().height, 512);
  EXPECT_EQ(c.as<RenderOptions>().view.projection, Projection::Perspective);
  EXPECT_TRUE(sameRotation(c.as<RenderOptions>().view.orientation, glm::quat(1, 0, 0, 0), 0));
}

TEST(RenderOptions, AxisAngleIsHalfAngleForm) {
  const CommandLine c = parse({"render", "m.gltf", "-o", "o.png", "--axis-angle", "0,0,2,90", "--size", "640x360"});
  EXPECT_EQ(c.as<RenderOptions>().model, "m.gltf");
  EXPECT_EQ(c.as<RenderOptions>().width, 640);
  EXPECT_EQ(c.as<RenderOptions>().height, 360);
  const float h = std::sqrt(0.5f);
  EXPECT_TRUE(sameRotation(c.as<RenderOptions>().view.orientation, glm::quat(h, 0, 0, h), 1e-6f));
}

TEST(RenderOptions, RotationFlagsComposeInOrderAfterEachOther) {
  // 90 about Y, then 90 about X (both in view space): q = qx * qy. +Z goes to +X, then stays +X.
  const CommandLine c = parse({"render", "-o", "o.png", "--axis-angle", "0,1,0,90", "--axis-angle", "1,0,0,90"});
  const glm::quat expected =
      rotationFromAxisAngle({1, 0, 0}, glm::radians(90.0f)) * rotationFromAxisAngle({0, 1, 0}, glm::radians(90.0f));
  EXPECT_TRUE(sameRotation(c.as<RenderOptions>().view.orientation, expected, 1e-6f));
  const glm::vec3 z = c.as<RenderOptions>().view.orientation * glm::vec3(0, 0, 1);
  EXPECT_NEAR(z.x, 1, 1e-6);
  const glm::vec3 y = c.as<RenderOptions>().view.orientation * glm::vec3(0, 1, 0);
  EXPECT_NEAR(y.z, 1, 1e-6);  // +Y is untouched by the first turn, then tipped to +Z by the second
}

TEST(RenderOptions, OverlaysAreSwitchesAndTheGridFollowsUp) {
  const CommandLine plain = parse({"render", "-o", "o.png"});
  EXPECT_FALSE(plain.as<RenderOptions>().view.grid);
  EXPECT_FALSE(plain.as<RenderOptions>().view.wireframe);
  EXPECT_EQ(plain.as<RenderOptions>().view.up, glm::vec3(0, 1, 0));
  const CommandLine c =
      parse({"render", "-o", "o.png", "--grid", "--wireframe", "--axis-angle", "0,1,0,30", "--up", "+Z"});
  EXPECT_TRUE(c.as<RenderOptions>().view.grid);
  EXPECT_TRUE(c.as<RenderOptions>().view.wireframe);
  // The scene axis the orientation puts on the screen's up (before the rotation flags): +Z.
  const glm::vec3 up = c.as<RenderOptions>().view.up;
  EXPECT_NEAR(up.z, 1, 1e-6);
  const glm::quat upTurn = rotationFromAxisAngle({1, 0, 0}, glm::radians(-90.0f));
  const glm::vec3 onScreen = upTurn * up;
  EXPECT_NEAR(onScreen.y, 1, 1e-6);
  // Two --up flags compose like the turns they are: the orientation still puts `up` on the screen's up.
  const CommandLine twice = parse({"render", "-o", "o.png", "--up", "+Z", "--up", "-X"});
  const glm::vec3 y = twice.as<RenderOptions>().view.orientation * twice.as<RenderOptions>().view.up;
  EXPECT_NEAR(y.y, 1, 1e-6);
  const CommandLine view = parse({"view", "--wireframe", "--up", "-Y"});
  EXPECT_TRUE(view.as<ViewOptions>().view.wireframe);
  EXPECT_NEAR(view.as<ViewOptions>().view.up.y, -1, 1e-6);
  EXPECT_THROW(parse({"verify", "--axis-angle", "0,1,0,1", "--grid"}), InputError);  // measuring only
}

TEST(RenderOptions, OrientationIsScalarFirstAndNormalisedWithWarning) {
  const CommandLine c = parse({"render", "-o", "o.png", "--orientation", "0,0,3,0"});
  EXPECT_TRUE(sameRotation(c.as<RenderOptions>().view.orientation, glm::quat(0, 0, 1, 0), 1e-6f));
  ASSERT_EQ(c.warnings.size(), 1u);
  EXPECT_EQ(c.warnings[0], "--orientation 0,0,3,0 has norm 3.000000; normalised to 0,0,1,0");
  EXPECT_TRUE(parse({"render", "-o", "o.png", "--orientation", "1,0,0,0"}).warnings.empty());
}

TEST(RenderOptions, ErrorsNameTheFlag) {
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--orientation", "0,0,0,0"}),
            "--orientation: \"0,0,0,0\" is a zero quaternion, which is no rotation");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--orientation", "1,0,0"}),
            "--orientation: \"1,0,0\" is not W,X,Y,Z (4 numbers)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--orientation", "1,0,0,inf"}),
            "--orientation: \"1,0,0,inf\" is not W,X,Y,Z (\"inf\" is not a finite number)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--size", "512"}), "--size: \"512\" is not WxH (e.g. 512x512)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--size", "20000x10"}),
            "--size: \"20000x10\" is not WxH with W and H whole numbers from 1 to 16384");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--projection", "fisheye"}),
            "--projection: \"fisheye\" is not one of perspective, ortho, orthographic");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--background", "1,2,0"}),
            "--background: \"1,2,0\": each channel must be from 0 to 1");
  EXPECT_EQ(errorOf({"render", "-o"}), "-o: needs a value: OUT.png");
  EXPECT_EQ(errorOf({"render", "a.gltf", "b.gltf", "-o", "o.png"}),
            "b.gltf: unexpected argument; render takes one MODEL");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--projecton", "ortho"}),
            "--projecton: unknown option for render (did you mean --projection?)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--zzzzzzzz"}),
            "--zzzzzzzz: unknown option for render; see quatview help render");
}

TEST(CompareOptions, TolerancesAndDefaults) {
  const CommandLine c = parse({"compare", "a.png", "b.png"});
  EXPECT_EQ(c.as<CompareCommandOptions>().metric.pixel.channelTolerance, CompareOptions{}.channelTolerance);
  const CommandLine d =
      parse({"compare", "a.png", "b.png", "--tolerance=3", "--max-fraction", "0.5", "--diff", "d.png"});
  EXPECT_EQ(d.as<CompareCommandOptions>().metric.pixel.channelTolerance, 3);
  EXPECT_DOUBLE_EQ(d.as<CompareCommandOptions>().metric.pixel.maxDifferingFraction, 0.5);
  EXPECT_EQ(d.as<CompareCommandOptions>().diff, "d.png");
  EXPECT_EQ(errorOf({"compare", "a.png"}), "compare: needs two images: quatview compare ACTUAL.png REFERENCE.png");
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--tolerance", "300"}),
            "--tolerance: \"300\" is not a whole number from 0 to 255");
  // Levels are whole numbers: 3.5 was silently truncated to 3.
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--tolerance", "3.5"}),
            "--tolerance: \"3.5\" is not a whole number from 0 to 255");
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--tolerance", "-1"}),
            "--tolerance: \"-1\" is not a whole number from 0 to 255");
  // Bounds as a person writes them, not "0.000000 to 1.000000".
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--max-fraction", "2"}),
            "--max-fraction: 2 is out of range (0 to 1)");
  EXPECT_EQ(parse({"compare", "a.png", "b.png", "--max-image-bytes", "1000"}).as<CompareCommandOptions>().maxImageBytes,
            1000u);
  EXPECT_EQ(parse({"compare", "a.png", "b.png"}).as<CompareCommandOptions>().maxImageBytes, kDefaultMaxImageBytes);
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--max-image-bytes", "0x10"}),
            "--max-image-bytes: \"0x10\" is not a whole number from 1 to 9223372036854775807");
}

TEST(Options, NumbersInMessagesAreQuotedAsWritten) {
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--size", "2147483648x1"}),
            "--size: \"2147483648x1\" is not WxH with W and H whole numbers from 1 to 16384");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--turntable", "4294967297"}),
            "--turntable: \"4294967297\" is not a whole number from 1 to 1000000");
  EXPECT_EQ(errorOf({"verify", "--axis-angle", "0,1,0,3", "--max-error-deg", "200"}),
            "--max-error-deg: 200 is out of range (0 to 180)");
  EXPECT_EQ(parse({"render", "-o", "o.png", "--size", "00016384x0008"}).as<RenderOptions>().width, 16384);
}

TEST(Options, FrameMemoryIsBudgeted) {
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--size", "12000x12000"}),
            "--size: 12000x12000 needs 5760000000 bytes of frame memory, more than the limit of 1073741824 "
            "(--max-frame-bytes)");
  // The documented maximum: 16384 wide at 4x MSAA, 40 bytes a pixel, is 1638 rows.
  EXPECT_EQ(parse({"render", "-o", "o.png", "--size", "16384x1638"}).as<RenderOptions>().height, 1638);
  EXPECT_NE(errorOf({"render", "-o", "o.png", "--size", "16384x1639"}).find("more than the limit"), std::string::npos);
  EXPECT_EQ(parse({"render", "-o", "o.png", "--size", "16384x1639", "--max-frame-bytes", "2000000000"})
                .as<RenderOptions>()
                .height,
            1639);
  EXPECT_NE(errorOf({"verify", "--axis-angle", "0,1,0,3", "--size", "8000x8000"}).find("(--max-frame-bytes)"),
            std::string::npos);
}

TEST(Options, LoaderFlags) {
  for (const char* command : {"render", "view", "verify", "info", "validate"}) {
    std::vector<std::string> args{
        command, "m.gltf",   "--resource-dir", QUATVIEW_TEST_OUTPUT_DIR, "--resource-dir",
        ".",     "--strict", "--limit",        "vertices=20000000",      "--limit=image-bytes=5"};
    if (std::string(command) == "render") args.insert(args.end(), {"-o", "o.png"});
    if (std::string(command) == "verify") args.insert(args.end(), {"--axis-angle", "0,1,0,3"});
    const CommandLine c = parse(args);
    const LoadOptions& load = std::visit(
        [](const auto& options) -> const LoadOptions& {
          if constexpr (std::is_same_v<std::decay_t<decltype(options)>, HelpCommand> ||
                        std::is_same_v<std::decay_t<decltype(options)>, VersionCommand> ||
                        std::is_same_v<std::decay_t<decltype(options)>, BatchCommand> ||
                        std::is_same_v<std::decay_t<decltype(options)>, CompareCommandOptions> ||
                        std::is_same_v<std::decay_t<decltype(options)>, TestOptions>)
            throw std::logic_error("no loader options");
          else if constexpr (std::is_same_v<std::decay_t<decltype(options)>, ThumbnailOptions>)
            return options.render.load;
          else
            return options.load;
        },
        c.command);
    EXPECT_EQ(load.resourceDirs, (std::vector<std::string>{QUATVIEW_TEST_OUTPUT_DIR, "."})) << command;
    EXPECT_TRUE(load.strict) << command;
    EXPECT_EQ(load.limits.vertices, 20000000u) << command;
    EXPECT_EQ(load.limits.imageBytes, 5u) << command;
    EXPECT_EQ(load.limits.triangles, LoadLimits{}.triangles) << command;
  }
  EXPECT_EQ(errorOf({"info", "--limit", "verts=3"}),
            "--limit: \"verts\" is no limit; the limits are file-bytes, json-bytes, extras-bytes, vertices, indices, "
            "triangles, draw-calls, image-bytes");
  EXPECT_EQ(errorOf({"info", "--limit", "vertices"}).rfind("--limit: \"vertices\" is not NAME=N (NAME one of ", 0), 0u);
  EXPECT_EQ(errorOf({"info", "--limit", "vertices=1e6"}),
            "--limit: \"1e6\" is not vertices=N with N a whole number from 0 to 9223372036854775807");
  EXPECT_EQ(errorOf({"info", "--resource-dir", "/no/such/dir"}),
            "--resource-dir: \"/no/such/dir\" does not exist (it must be a directory)");
  EXPECT_EQ(errorOf({"info", "--resource-dir", "/dev/null"}), "--resource-dir: \"/dev/null\" is not a directory");
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--resource-dir", "."}),
            "--resource-dir: unknown option for compare; see quatview help compare");
}

TEST(Options, ValidateCommand) {
  const CommandLine c = parse({"validate", "m.gltf", "--json"});
  EXPECT_EQ(c.as<ValidateOptions>().models, std::vector<std::string>{"m.gltf"});
  EXPECT_TRUE(c.as<ValidateOptions>().json);
  EXPECT_EQ(errorOf({"validate"}), "validate: needs a model: quatview validate MODEL...");
  // Several models, as a CI's `validate *.glb` gives them.
  EXPECT_EQ(parse({"validate", "a.glb", "b.gltf", "c.glb"}).as<ValidateOptions>().models,
            (std::vector<std::string>{"a.glb", "b.gltf", "c.glb"}));
  EXPECT_EQ(parse({"info", "a.glb", "b.gltf"}).as<InfoOptions>().models, (std::vector<std::string>{"a.glb", "b.gltf"}));
  EXPECT_EQ(parse({"info"}).as<InfoOptions>().models, std::vector<std::string>{kBundledModel});
  EXPECT_NE(helpText("").find("quatview validate MODEL"), std::string::npos);
  EXPECT_NE(helpText("validate").find("--limit NAME=N"), std::string::npos);
}

// A scratch folder of this test's own, with `names` as small regular files.
std::string scratchFolder(const std::vector<std::string>& names) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string folder = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/options_" + info->name();
  ::mkdir(folder.c_str(), 0755);
  for (const std::string& name : names) std::ofstream(folder + "/" + name) << "x";
  return folder;
}

TEST(Options, OutputsNeverNameAnInput) {
  const std::string d = scratchFolder({"m.gltf", "a.png", "b.png", "keys.json", "frame_2.png"});
  ::unlink((d + "/link.png").c_str());
  ASSERT_EQ(::symlink("m.gltf", (d + "/link.png").c_str()), 0);
  EXPECT_EQ(errorOf({"render", d + "/m.gltf", "-o", d + "/link.png"}),
            "-o: \"" + d + "/link.png\" is the same file as MODEL \"" + d + "/m.gltf\"; refusing to overwrite it");
  EXPECT_EQ(
      errorOf({"render", d + "/m.gltf", "-o", d + "/./m.gltf"}).rfind("-o: \"" + d + "/./m.gltf\" is the same", 0), 0u);
  EXPECT_EQ(
      errorOf({"compare", d + "/a.png", d + "/b.png", "--diff", d + "/./b.png"}),
      "--diff: \"" + d + "/./b.png\" is the same file as REFERENCE \"" + d + "/b.png\"; refusing to overwrite it");
  EXPECT_EQ(errorOf({"render", "-o", d + "/x.pfm", "--shading", "coordinates", "--depth", d + "/x.pfm"}),
            "--depth: \"" + d + "/x.pfm\" is the same file as -o \"" + d + "/x.pfm\"; refusing to overwrite it");
  // A sequence: every frame path, existing or not.
  EXPECT_EQ(errorOf({"render", "--turntable", "4", "-o", d + "/frame_%d.png", "--keyframes", d + "/keys.json"}),
            "--turntable: cannot be combined with --keyframes");
  EXPECT_EQ(errorOf({"render", d + "/frame_2.png", "--turntable", "4", "-o", d + "/frame_%d.png"}),
            "-o: frame \"" + d + "/frame_2.png\" is the same file as MODEL \"" + d +
                "/frame_2.png\"; refusing to "
                "overwrite it");
  EXPECT_EQ(errorOf({"render", "--keyframes", d + "/frame_3.png", "--frames", "4", "-o", d + "/frame_%d.png"})
                .rfind("-o: frame \"" + d + "/frame_3.png\" is the same file as --keyframes", 0),
            0u);
  EXPECT_EQ(errorOf({"render", d + "/frame_2.png", "--turntable", "2", "-o", d + "/frame_%d.png"}), "no error");
  EXPECT_EQ(errorOf({"view", d + "/m.gltf", "--screenshot", d + "/m.gltf"}).rfind("--screenshot: \"", 0), 0u);
  EXPECT_EQ(errorOf({"view", "--replay", d + "/keys.json", "--record", d + "/keys.json"}),
            "--record: \"" + d + "/keys.json\" is the same file as --replay \"" + d +
                "/keys.json\"; refusing to "
                "overwrite it");
  EXPECT_EQ(errorOf({"view", "--keyframes", d + "/keys.json", "--record", d + "/./keys.json"}).rfind("--record: ", 0),
            0u);
  EXPECT_EQ(errorOf({"verify", "--axis-angle", "0,1,0,3", "--image", d + "/a.png", "--depth", d + "/a.png"})
                .rfind("--image and --depth", 0),
            std::string::npos);
  EXPECT_EQ(errorOf({"render", d + "/m.gltf", "-o", d + "/new.png"}), "no error");
}

TEST(Options, OutputsMustBeRegularFilesInExistingFolders) {
  const std::string d = scratchFolder({});
  ::unlink((d + "/fifo.png").c_str());
  ASSERT_EQ(::mkfifo((d + "/fifo.png").c_str(), 0600), 0);
  EXPECT_EQ(errorOf({"render", "-o", d + "/fifo.png"}),
            d + "/fifo.png: -o: cannot write: it exists and is a FIFO (only regular files are replaced)");
  EXPECT_EQ(errorOf({"render", "-o", "/dev/full"}),
            "/dev/full: -o: cannot write: it exists and is a character device (only regular files are replaced)");
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--diff", d}),
            d + ": --diff: cannot write: it exists and is a directory (only regular files are replaced)");
  EXPECT_EQ(errorOf({"render", "-o", d + "/missing/o.png"}),
            d + "/missing/o.png: -o: cannot write: its folder " + d + "/missing does not exist");
  EXPECT_EQ(errorOf({"render", "--turntable", "2", "-o", d + "/missing_%d/o.png"}),
            d + "/missing_0/o.png: -o: cannot write: its folder " + d + "/missing_0 does not exist");
}

TEST(Options, TheFormatFollowsTheExtension) {
  EXPECT_EQ(errorOf({"render", "-o", "o.jpg"}),
            "-o: quatview writes PNG or WebP here: \"o.jpg\" has the extension .jpg (give it .png or .webp; .pfm is "
            "for --shading coordinates)");
  EXPECT_EQ(errorOf({"render", "-o", "o"}),
            "-o: quatview writes PNG or WebP here: \"o\" has no extension (give it .png or .webp; .pfm is for "
            "--shading coordinates)");
  EXPECT_EQ(errorOf({"render", "-o", "o.webp"}), "no error");
  EXPECT_EQ(errorOf({"render", "--turntable", "3", "-o", "spin.WebP"}), "no error");
  EXPECT_EQ(errorOf({"thumbnail", "m.glb", "t.webp", "128"}),
            "-o: quatview writes PNG here: \"t.webp\" has the extension .webp (give it .png; .pfm is for --shading "
            "coordinates)");
  EXPECT_EQ(errorOf({"render", "-o", "o.pfm", "--shading", "coordinates"}), "no error");
  EXPECT_EQ(errorOf({"render", "-o", "o.PNG"}), "no error");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--depth", "d.png"}),
            "--depth: quatview writes PFM here: \"d.png\" has the extension .png (give it .pfm)");
  EXPECT_EQ(errorOf({"render", "--turntable", "3", "-o", "f_%d.pfm", "--shading", "coordinates"}),
            "-o: quatview writes PNG or WebP here: \"f_%d.pfm\" has the extension .pfm (give it .png or .webp; a "
            "sequence is PNG frames or one animated WebP)");
  EXPECT_EQ(errorOf({"compare", "a.png", "b.png", "--diff", "d.pfm"}),
            "--diff: quatview writes PNG here: \"d.pfm\" has the extension .pfm (give it .png)");
  EXPECT_EQ(errorOf({"view", "--screenshot", "s.jpeg"}),
            "--screenshot: quatview writes PNG here: \"s.jpeg\" has the extension .jpeg (give it .png)");
  EXPECT_EQ(errorOf({"verify", "--axis-angle", "0,1,0,3", "--image", "c.tif", "--depth", "d.pfm"}),
            "--image: quatview reads PNG or PFM here: \"c.tif\" has the extension .tif (give it .png or .pfm)");
  // Standard output has no extension to follow: `-o -` is a PNG (not for a thumbnail, nor for --depth).
  EXPECT_EQ(errorOf({"render", "-o", "-"}), "no error");
  EXPECT_EQ(errorOf({"render", "-o", "-", "--shading", "coordinates", "--bits", "16"}), "no error");
  EXPECT_EQ(errorOf({"thumbnail", "m.glb", "-", "128"}),
            "-o: quatview writes PNG here: \"-\" has no extension (give it .png; .pfm is for --shading coordinates)");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--depth", "-"}),
            "--depth: standard output takes -o's PNG only; give --depth a file, D.pfm");
}

TEST(Options, AFifoBeforeTheCommandWordNeverBlocks) {
  const std::string d = scratchFolder({});
  ::unlink((d + "/rendr").c_str());
  ASSERT_EQ(::mkfifo((d + "/rendr").c_str(), 0600), 0);
  // An existing path is a model for the viewer, never a mistyped command; it is stat'ed, not opened.
  const CommandLine c = parse({d + "/rendr"});
  ASSERT_TRUE(std::holds_alternative<ViewOptions>(c.command));
  EXPECT_EQ(c.as<ViewOptions>().model, d + "/rendr");
  EXPECT_EQ(errorOf({"rendr"}), "rendr: no such command (did you mean render?)");
}

// Every row applies to its command: a value it refuses is the user's InputError, and nothing else escapes
// (a row bound to a field its command lacks does not compile).
TEST(OptionTable, EveryRowAppliesToItsCommand) {
  const std::map<std::string, std::vector<std::string>> positionals = {{"compare", {"a.png", "b.png"}},
                                                                       {"thumbnail", {"m.glb", "t.png", "64"}},
                                                                       {"animate", {"m.glb"}},
                                                                       {"validate", {"m.glb"}}};
  int applied = 0;
  for (const CommandSpec& spec : commandSpecs())
    for (const OptionSpec& option : spec.options) {
      std::vector<std::string> args{spec.name};
      if (const auto p = positionals.find(spec.name); p != positionals.end())
        args.insert(args.end(), p->second.begin(), p->second.end());
      args.emplace_back(option.name);
      if (option.value) args.emplace_back("1");
      try {
        parse(args);
      } catch (const InputError&) {
      }
      ++applied;
    }
  EXPECT_GT(applied, 100);
}

TEST(Help, ListsEveryOption) {
  // `help COMMAND` lists every flag of the command, its own and the shared groups'.
  for (const CommandSpec& spec : commandSpecs())
    for (const OptionSpec& o : spec.options)
      EXPECT_NE(helpText(spec.name).find(std::string(o.name) + (o.value ? " " : "")), std::string::npos)
          << spec.name << " " << o.name;
  EXPECT_NE(helpText("").find("Exit codes"), std::string::npos);
  EXPECT_TRUE(std::holds_alternative<HelpCommand>(parse({"render", "--help"}).command));
  EXPECT_EQ(parse({"info", "--json"}).as<InfoOptions>().json, true);
}

// A flag of one value given twice is refused naming both values; a repeatable one (the table's Repeat::Many)
// composes or adds up.
TEST(Options, AFlagOfOneValueIsGivenOnce) {
  EXPECT_EQ(errorOf({"render", "-o", "x.png", "-o", "y.png"}),
            "-o: is given twice (\"x.png\" and \"y.png\"); it takes one value");
  EXPECT_EQ(errorOf({"render", "-o", "x.png", "--output", "y.png"}),
            "-o: is given twice (\"x.png\" and \"y.png\"); it takes one value");
  EXPECT_EQ(errorOf({"render", "-o", "x.png", "--size", "1x1", "--size=2x2"}),
            "--size: is given twice (\"1x1\" and \"2x2\"); it takes one value");
  EXPECT_EQ(errorOf({"render", "--batch", "a.jsonl", "--batch", "b.jsonl"}),
            "--batch: is given twice (\"a.jsonl\" and \"b.jsonl\"); it takes one value");
  EXPECT_EQ(errorOf({"render", "-o", "x.png", "--axis-angle", "0,1,0,9", "--axis-angle", "1,0,0,9", "--limit",
                     "vertices=9", "--limit", "indices=9"}),
            "no error");
  EXPECT_EQ(parse({"animate", "m.glb", "--times", "0,1", "--times", "2"}).as<AnimateOptions>().times,
            (std::vector<double>{0, 1, 2}));
  for (const CommandSpec& spec : commandSpecs())
    for (const OptionSpec& o : spec.options)
      if (o.repeat == Repeat::Many) {
        EXPECT_NE(o.value, nullptr) << spec.name << " " << o.name;
      }
}

// An axis is a direction however it is written: a tiny or a huge one is the unit axis (exit 2 only for
// zero; "internal error" was exit 3).
TEST(RenderOptions, AnAxisOfAnySizeIsADirection) {
  const glm::quat unit =
      parse({"render", "-o", "o.png", "--axis-angle", "1,0,0,90"}).as<RenderOptions>().view.orientation;
  for (const char* axis : {"1e-300,0,0,90", "5e-324,0,0,90", "1e300,0,0,90", "1.7e308,0,0,90", "2,0,0,90"}) {
    const glm::quat q = parse({"render", "-o", "o.png", "--axis-angle", axis}).as<RenderOptions>().view.orientation;
    EXPECT_EQ(q, unit) << axis;  // bit for bit: scaling by a power of two is exact
  }
  const glm::quat slanted =
      parse({"render", "-o", "o.png", "--axis-angle", "1e-300,1e-300,0,90"}).as<RenderOptions>().view.orientation;
  EXPECT_TRUE(sameRotation(slanted, rotationFromAxisAngle({1, 1, 0}, glm::radians(90.0f)), 1e-6f));
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--axis-angle", "0,0,-0,90"}),
            "--axis-angle: \"0,0,-0,90\" has a zero axis");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--axis-angle", "1,0,0,1e300"}),
            "--axis-angle: \"1,0,0,1e300\": the angle is out of range (-1e30 to 1e30)");
  const glm::vec3 axis =
      parse({"render", "-o", "f_%d.png", "--turntable", "2", "--axis", "0,1e-300,0"}).as<RenderOptions>().turntableAxis;
  EXPECT_EQ(axis, glm::vec3(0, 1, 0));
  EXPECT_EQ(errorOf({"render", "-o", "f_%d.png", "--turntable", "2", "--axis", "0,0,0"}),
            "--axis: \"0,0,0\" is a zero axis");
}

// A quaternion is a direction however it is written: a tiny or a huge one is the unit quaternion, with
// the norm warned of (exit 2 only for zero; a non-finite component is no number).
TEST(RenderOptions, AQuaternionOfAnySizeIsADirection) {
  const auto orientationOf = [](const char* wxyz) {
    return parse({"render", "-o", "o.png", "--orientation", wxyz}).as<RenderOptions>().view.orientation;
  };
  for (const char* wxyz :
       {"1e-30,0,0,0", "1e-15,0,0,0", "1e-13,0,0,0", "5e-324,0,0,0", "1e39,0,0,0", "1.7e308,0,0,0", "2,0,0,0"})
    EXPECT_EQ(orientationOf(wxyz), glm::quat(1, 0, 0, 0)) << wxyz;
  EXPECT_TRUE(sameRotation(orientationOf("0,0,-1e-300,0"), glm::quat(0, 0, -1, 0), 0));
  EXPECT_TRUE(sameRotation(orientationOf("1e-30,1e-30,0,0"), glm::quat(1, 1, 0, 0) / std::sqrt(2.0f), 1e-6f));
  EXPECT_TRUE(sameRotation(orientationOf("1e39,0,1e39,0"), glm::quat(1, 0, 1, 0) / std::sqrt(2.0f), 1e-6f));
  const CommandLine tiny = parse({"render", "-o", "o.png", "--orientation", "1e-30,0,0,0"});
  ASSERT_EQ(tiny.warnings.size(), 1u);
  EXPECT_EQ(tiny.warnings[0], "--orientation 1e-30,0,0,0 has norm 1e-30; normalised to 1,0,0,0");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--orientation", "0,-0,0,0"}),
            "--orientation: \"0,-0,0,0\" is a zero quaternion, which is no rotation");
  EXPECT_EQ(errorOf({"render", "-o", "o.png", "--orientation", "nan,0,0,0"}),
            "--orientation: \"nan,0,0,0\" is not W,X,Y,Z (\"nan\" is not a finite number)");
}

// `render --batch` is a command of its own: the jobs file and every job's defaults, the model resolved.
TEST(Options, BatchIsItsOwnCommand) {
  const CommandLine c = parse({"render", "--batch", "jobs.jsonl", "--size", "64x64", "--quiet"});
  const BatchCommand& batch = c.as<BatchCommand>();
  EXPECT_EQ(batch.jobs, "jobs.jsonl");
  EXPECT_EQ(batch.defaults.model, kBundledModel);
  EXPECT_EQ(batch.defaults.options, (std::vector<std::pair<std::string, std::string>>{{"--size", "64x64"}}));
  EXPECT_EQ(c.verbosity, Verbosity::Quiet);
  EXPECT_EQ(errorOf({"render", "--batch", "j.jsonl", "-o", "x.png"}), "-o: is each job's own \"output\" in a batch");
}

// --help is an overview: the commands, and each group of shared flags once; `help COMMAND` has the rest.
TEST(Help, TheOverviewIsShortAndListsASharedFlagOnce) {
  const std::string help = helpText("");
  EXPECT_LT(std::count(help.begin(), help.end(), '\n'), 70);
  for (const char* flag : {"--resource-dir", "--quiet", "--shading", "--fov"}) {
    const std::size_t first = help.find(std::string(flag) + " ");
    ASSERT_NE(first, std::string::npos) << flag;
    EXPECT_EQ(help.find(std::string(flag) + " ", first + 1), std::string::npos) << flag << " is listed twice";
  }
  EXPECT_EQ(help.find("--hud-scale"), std::string::npos);  // view's own: in `help view`
  EXPECT_NE(helpText("view").find("--hud-scale"), std::string::npos);
  EXPECT_NE(helpText("view").find("--resource-dir"), std::string::npos);
  EXPECT_NE(help.find("verify measured more than --max-error-deg"), std::string::npos);
  EXPECT_NE(help.find("validate found an invalid file"), std::string::npos);
}

// A flag's value never runs into its help: two spaces at least after it, or the help on a line of its own.
TEST(Help, AValueNeverRunsIntoItsHelp) {
  for (const CommandSpec& spec : commandSpecs()) {
    const std::string help = helpText(spec.name);
    for (const OptionSpec& o : spec.options) {
      const std::string left = "\n      " + std::string(o.name) + (o.alias ? std::string(", ") + o.alias : "") +
                               (o.value ? std::string(" ") + o.value : "");
      const std::size_t at = help.find(left);
      ASSERT_NE(at, std::string::npos) << spec.name << " " << o.name;
      const std::string after = help.substr(at + left.size(), 2);
      EXPECT_TRUE(after == "  " || after[0] == '\n') << spec.name << " " << o.name << ": \"" << after << "\"";
    }
  }
}

// The names of an enum are one table (EnumInfo), used by the parser: each name parses to its value.
TEST(OptionTable, EnumNamesAreTheTables) {
  for (const auto& row : kShadingInfo)
    EXPECT_EQ(parse({"render", "-o", "o.png", "--shading", row.name}).as<RenderOptions>().view.shading, row.value)
        << row.name;
  for (const auto& row : kToneMapInfo)
    EXPECT_EQ(parse({"render", "-o", "o.png", "--tonemap", row.name}).as<RenderOptions>().view.toneMap, row.value);
  for (const auto& row : kBackendInfo)
    EXPECT_EQ(parse({"render", "-o", "o.png", "--backend", row.name}).as<RenderOptions>().backend, row.value);
  EXPECT_STREQ(enumName(kShadingInfo, Shading::BaseColor), "base-color");
}

TEST(Options, TestShardsAndUpdate) {
  ::unsetenv("CI_NODE_INDEX");  // a GitLab runner's own parallel job would set the default shard
  ::unsetenv("CI_NODE_TOTAL");
  const TestOptions t =
      parse({"test", "suite.json", "--shard", "2/3", "--update", "failed", "--jobs", "4"}).as<TestOptions>();
  EXPECT_EQ(t.suite, "suite.json");
  EXPECT_EQ(t.shardIndex, 2);
  EXPECT_EQ(t.shardTotal, 3);
  EXPECT_EQ(t.update, SuiteUpdate::Failed);
  EXPECT_EQ(t.jobs, 4);
  const TestOptions one = parse({"test", "suite.json"}).as<TestOptions>();
  EXPECT_EQ(one.shardTotal, 1);
  EXPECT_EQ(one.jobs, 1);
  EXPECT_EQ(errorOf({"test", "s.json", "--shard", "0/3"}),
            "--shard: \"0/3\" needs 1 <= K <= N <= 1000000 (shards count from 1)");
  EXPECT_EQ(errorOf({"test", "s.json", "--shard", "4/3"}),
            "--shard: \"4/3\" needs 1 <= K <= N <= 1000000 (shards count from 1)");
  EXPECT_EQ(errorOf({"test", "s.json", "--shard", "2"}),
            "--shard: \"2\" is not K/N (e.g. 2/3: the second of three shares)");
  EXPECT_EQ(errorOf({"test", "s.json", "--shard", "-1/3"}),
            "--shard: \"-1/3\" is not K/N (e.g. 2/3: the second of three shares)");
  EXPECT_EQ(errorOf({"test", "s.json", "--update", "some"}), "--update: \"some\" is not one of new, failed, all");
  EXPECT_EQ(errorOf({"test"}), "test: needs a suite: quatview test SUITE.json");
  EXPECT_EQ(errorOf({"test", "a.json", "b.json"}), "b.json: unexpected argument; test takes one SUITE");
  EXPECT_EQ(errorOf({"test", "a.json", "--junit", "j.txt"}).rfind("--junit: quatview writes XML here", 0), 0u);
  EXPECT_EQ(errorOf({"test", "--merge", "a", "--update", "all"}),
            "--update: runs cases; --merge joins results written before");
  EXPECT_EQ(parse({"test", "--merge", "a", "b", "--junit", "j.xml"}).as<TestOptions>().merged,
            (std::vector<std::string>{"a", "b"}));
}
