// The window's GL-free helpers: the model folder (Page Down/Up), the file watch (--watch) and the HUD's
// layout geometry (the framed disc, the strips beside it, the gizmo's axes).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "viewer/file_watch.h"
#include "viewer/hud_layout.h"
#include "viewer/hud_status.h"
#include "viewer/model_folder.h"

using namespace quatview;
namespace fs = std::filesystem;

namespace {

fs::path freshFolder(const std::string& name) {
  fs::path folder = fs::path(QUATVIEW_TEST_OUTPUT_DIR) / "viewer_files_test" / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

void write(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(ModelFolder, StepsThroughModelsInByteOrderAndWraps) {
  const fs::path folder = freshFolder("order");
  for (const char* name : {"b.glb", "a.gltf", "C.GLB", "notes.txt"}) write(folder / name, "x");
  fs::create_directory(folder / "d.gltf");  // a folder named like a model is no model
  const auto next = [&](const char* from, int step) {
    const std::optional<std::string> path = neighbourModel((folder / from).string(), step);
    return path ? fs::path(*path).filename().string() : std::string("none");
  };
  EXPECT_EQ(next("a.gltf", 1), "b.glb");
  EXPECT_EQ(next("a.gltf", -1), "C.GLB");  // byte order: upper case first
  EXPECT_EQ(next("b.glb", 1), "C.GLB");    // wraps around
  EXPECT_EQ(next("C.GLB", -1), "b.glb");
  // A file no longer there (deleted, or a failed one renamed away): its neighbours by name.
  EXPECT_EQ(next("aa.gltf", 1), "b.glb");
  EXPECT_EQ(next("aa.gltf", -1), "a.gltf");
}

TEST(ModelFolder, NoneWhenTheModelIsAlone) {
  const fs::path folder = freshFolder("alone");
  write(folder / "only.glb", "x");
  write(folder / "readme.md", "x");
  EXPECT_FALSE(neighbourModel((folder / "only.glb").string(), 1));
  EXPECT_FALSE(neighbourModel((folder / "missing" / "x.glb").string(), 1));  // no such folder
}

TEST(FileWatch, ChangesAreSeenOnceAndAMissingFileIsAChange) {
  const fs::path path = freshFolder("watch") / "model.gltf";
  write(path, "one");
  FileWatch watch(path.string());
  const auto afterInterval = [&] {
    std::this_thread::sleep_for(FileWatch::kWatchInterval + std::chrono::milliseconds(20));
    return watch.changed();
  };
  EXPECT_FALSE(afterInterval());
  write(path, "three");           // another size
  EXPECT_FALSE(watch.changed());  // within the interval: not looked at yet
  EXPECT_TRUE(afterInterval());
  EXPECT_FALSE(afterInterval());  // seen once
  const fs::path replacement = path.string() + ".new";
  write(replacement, "three");  // the same size, renamed over it: another inode
  fs::rename(replacement, path);
  EXPECT_TRUE(afterInterval());
  fs::remove(path);
  EXPECT_TRUE(afterInterval());
  EXPECT_FALSE(afterInterval());
}

TEST(HudLayout, FramedDiscAndStrips) {
  // 800x600: the disc is centred, radius 300; a title bar in the corner is off it, a wide panel is not.
  EXPECT_FALSE(coversFramedDisc({10, 10, 90, 19}, 800, 600));
  EXPECT_TRUE(coversFramedDisc({10, 10, 330, 19}, 800, 600));
  EXPECT_TRUE(coversFramedDisc({390, 290, 20, 20}, 800, 600));  // at the centre
  EXPECT_TRUE(insideDisplay({0, 0, 800, 600}, 800, 600));
  EXPECT_FALSE(insideDisplay({700, 10, 101, 19}, 800, 600));
  // The strip beside the disc: (1280 - 720) / 2 - 2 * 10 = 260 px; at 800x600 only 80, too narrow.
  EXPECT_EQ(stripPanelWidth(1280, 720, 10, 260), 260);
  EXPECT_EQ(stripPanelWidth(800, 600, 10, 260), 0);
  EXPECT_EQ(stripPanelWidth(512, 512, 10, 1), 0);
}

TEST(HudLayout, GizmoAxesTurnWithTheOrientation) {
  const GizmoPlace place = gizmoPlace(600, 600, 1);
  EXPECT_LE(place.centreX + place.extent, 600);
  // 90 degrees about +Y: x goes into the screen (drawn first), z points right, y stays up.
  const glm::quat turn = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 1, 0));
  const std::vector<GizmoAxis> axes = gizmoAxes(turn, place);
  ASSERT_EQ(axes.size(), 3u);
  EXPECT_EQ(axes[0].axis, 0);
  EXPECT_NEAR(axes[0].depth, -1, 1e-6);
  for (const GizmoAxis& a : axes) {
    if (a.axis == 2) {
      EXPECT_NEAR(a.endX, place.centreX + place.length, 1e-4);
      EXPECT_NEAR(a.endY, place.centreY, 1e-4);
    }
    if (a.axis == 1) {
      EXPECT_NEAR(a.endY, place.centreY - place.length, 1e-4);  // up is -y on the screen
    }
  }
}

TEST(HudLayout, HelpTakesTheRightAndTheSceneIsShownWholeBesideIt) {
  // 46 font sizes of 13 px, at most half the window less the margin.
  EXPECT_EQ(helpPanelWidth(1600, 13, 10), 598);
  EXPECT_EQ(helpPanelWidth(800, 13, 10), 390);
  // The picture: scaled by the width left of the help and the two margins, centred vertically, never
  // under the help.
  for (const auto& [w, h] : {std::pair<float, float>(1600, 1000), {800, 600}, {400, 300}}) {
    const float help = helpPanelWidth(w, 13, 10);
    const HudRect at = pictureBesideHelp(w, h, help, 10);
    EXPECT_LE(at.x + at.width, w - help - 10) << w;
    EXPECT_NEAR(at.width / at.height, w / h, 0.01) << w;  // undistorted
    EXPECT_NEAR(at.y + at.height / 2, h / 2, 1) << w;
    EXPECT_GT(at.width, w / 2 - 30) << w;
  }
}

TEST(HudStatus, NamesTheModesNotAtTheirDefaultWithTheirKeys) {
  ViewSettings view;
  EXPECT_TRUE(switchedModes(modeStates(view, RotationMode::Arcball, true)).empty());
  view.shading = Shading::Metallic;
  view.toneMap = ToneMap::Aces;
  view.environmentLight = false;
  const std::vector<std::string> lines = switchedModes(modeStates(view, RotationMode::Orbit, true));
  const std::vector<std::string> expected = {"shading: metallic (M)", "tone map: aces (T)", "image light: off (E)",
                                             "drag: orbit (A)"};
  EXPECT_EQ(lines, expected);
  // Without an image light there is none to be off.
  EXPECT_EQ(switchedModes(modeStates(view, RotationMode::Arcball, false)).size(), 2u);
}

TEST(HudStatus, ANoticeSaysWhatChangedAndWhenItIsBackAtTheDefault) {
  ViewSettings view;
  const std::vector<ModeState> before = modeStates(view, RotationMode::Arcball, true);
  EXPECT_FALSE(modeNotice(before, before));
  view.shading = Shading::Metallic;
  const std::vector<ModeState> metallic = modeStates(view, RotationMode::Arcball, true);
  EXPECT_EQ(modeNotice(before, metallic).value_or(""), "shading: metallic");
  EXPECT_EQ(modeNotice(metallic, before).value_or(""), "shading: lit (default)");
  view.exposure = 1.5f;
  view.wireframe = true;
  EXPECT_EQ(modeNotice(metallic, modeStates(view, RotationMode::Arcball, true)).value_or(""),
            "exposure: +1.5 EV, wireframe: on");
}
