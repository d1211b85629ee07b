// The viewer's input handling without a window: events in, view settings out. Live and replayed
// input both go through ViewerController::handle, so these are also the rules of a replay.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/rotation.h"
#include "viewer/recording.h"
#include "viewer/viewer.h"

using namespace quatview;

namespace {

InputEvent cursor(double x, double y) {
  InputEvent e;
  e.type = InputType::CursorMove;
  e.x = x;
  e.y = y;
  return e;
}
InputEvent button(MouseButton b, ButtonAction action, double x, double y, int mods = 0) {
  InputEvent e;
  e.type = InputType::MouseButton;
  e.button = b;
  e.action = action;
  e.x = x;
  e.y = y;
  e.mods = mods;
  return e;
}
InputEvent key(Key k, ButtonAction action) {
  InputEvent e;
  e.type = InputType::Key;
  e.key = k;
  e.action = action;
  return e;
}
InputEvent scroll(double y) {
  InputEvent e;
  e.type = InputType::Scroll;
  e.y = y;
  return e;
}

void drag(ViewerController& v, glm::vec2 from, glm::vec2 to, int steps = 8) {
  v.handle(button(MouseButton::Left, ButtonAction::Press, from.x, from.y));
  for (int i = 1; i <= steps; ++i) {
    const glm::vec2 p = from + (to - from) * (static_cast<float>(i) / static_cast<float>(steps));
    v.handle(cursor(p.x, p.y));
  }
  v.handle(button(MouseButton::Left, ButtonAction::Release, to.x, to.y));
}

}  // namespace

TEST(Viewer, DragIsTheArcballFromTheStart) {
  ViewerController v(ViewSettings{}, 800, 600);
  drag(v, {400, 300}, {520, 250});
  const glm::quat expected = arcballDragResult(glm::quat(1, 0, 0, 0), 800, 600, {400, 300}, {520, 250});
  EXPECT_LT(angleBetween(v.view().orientation, expected), 1e-6f);
  // Dragging right turned the front (+Z) towards +X.
  EXPECT_GT((v.view().orientation * glm::vec3(0, 0, 1)).x, 0.3f);
}

TEST(Viewer, SecondDragStartsFromTheFirstsResult) {
  ViewerController v(ViewSettings{}, 800, 600);
  drag(v, {400, 300}, {500, 300});
  const glm::quat first = v.view().orientation;
  drag(v, {400, 300}, {400, 200});
  const glm::quat expected = arcballDragResult(first, 800, 600, {400, 300}, {400, 200});
  EXPECT_LT(angleBetween(v.view().orientation, expected), 1e-6f);
}

TEST(Viewer, HeldAxisKeyConstrainsTheDrag) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.handle(key(Key::X, ButtonAction::Press));
  drag(v, {400, 300}, {520, 220});
  v.handle(key(Key::X, ButtonAction::Release));
  const AxisAngle aa = toAxisAngle(v.view().orientation);
  EXPECT_NEAR(std::abs(aa.axis.x), 1.0f, 1e-5f);
  const glm::quat expected =
      arcballDragResult(glm::quat(1, 0, 0, 0), 800, 600, {400, 300}, {520, 220}, ArcballConstraint::X);
  EXPECT_LT(angleBetween(v.view().orientation, expected), 1e-6f);
}

TEST(Viewer, ShiftSnapsToTheNearestAxis) {
  ViewerController w(ViewSettings{}, 800, 600);
  w.handle(button(MouseButton::Left, ButtonAction::Press, 400, 100, kModShift));
  w.handle(cursor(430, 60));
  EXPECT_NE(w.constraintAxis(), glm::vec3(0.0f));
  w.handle(button(MouseButton::Left, ButtonAction::Release, 430, 60));
  const AxisAngle aa = toAxisAngle(w.view().orientation);
  const float largest = std::max({std::abs(aa.axis.x), std::abs(aa.axis.y), std::abs(aa.axis.z)});
  EXPECT_NEAR(largest, 1.0f, 1e-5f);
}

TEST(Viewer, ResetZoomPanProjectionAndRequests) {
  ViewSettings start;
  start.orientation = rotationFromAxisAngle({0, 1, 0}, 0.5f);
  ViewerController v(start, 800, 600);
  drag(v, {400, 300}, {600, 300});
  for (int i = 0; i < 100; ++i) v.handle(scroll(1));
  EXPECT_FLOAT_EQ(v.view().zoom, kMaxZoom);
  for (int i = 0; i < 200; ++i) v.handle(scroll(-1));
  EXPECT_FLOAT_EQ(v.view().zoom, kMinZoom);
  v.handle(button(MouseButton::Right, ButtonAction::Press, 400, 300));
  v.handle(cursor(500, 300));
  v.handle(button(MouseButton::Right, ButtonAction::Release, 500, 300));
  EXPECT_LT(v.view().pan.x, 0.0f);  // the camera moved left, so the model follows the cursor right
  EXPECT_TRUE(v.handle(key(Key::O, ButtonAction::Press)));
  EXPECT_EQ(v.view().projection, Projection::Orthographic);
  EXPECT_TRUE(v.handle(key(Key::F, ButtonAction::Press)));
  EXPECT_FLOAT_EQ(v.view().zoom, 1.0f);
  EXPECT_EQ(v.view().pan, glm::vec2(0.0f));
  EXPECT_TRUE(v.handle(key(Key::R, ButtonAction::Press)));
  EXPECT_LT(angleBetween(v.view().orientation, start.orientation), 1e-7f);
  EXPECT_EQ(v.view().projection, Projection::Perspective);
  v.handle(key(Key::S, ButtonAction::Press));
  EXPECT_TRUE(v.takeScreenshotRequest());
  EXPECT_FALSE(v.takeScreenshotRequest());
  v.handle(key(Key::Q, ButtonAction::Press));
  EXPECT_TRUE(v.takeQuitRequest());
}

TEST(Viewer, HudKeepsTheMouseAndTheKeyboard) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.handle(button(MouseButton::Left, ButtonAction::Press, 400, 300), /*hudWantsMouse=*/true);
  v.handle(cursor(600, 300));
  EXPECT_EQ(v.pointer(), Pointer::Idle);
  EXPECT_LT(angleBetween(v.view().orientation, glm::quat(1, 0, 0, 0)), 1e-7f);
  v.handle(key(Key::Q, ButtonAction::Press), false, /*hudWantsKeyboard=*/true);  // typing a q into a field
  EXPECT_FALSE(v.takeQuitRequest());
}

TEST(Viewer, ResizeChangesTheBallNotTheOrientation) {
  ViewerController v(ViewSettings{}, 800, 600);
  drag(v, {400, 300}, {450, 320});
  const glm::quat before = v.view().orientation;
  InputEvent resize;
  resize.type = InputType::Resize;
  resize.width = 300;
  resize.height = 900;
  EXPECT_TRUE(v.handle(resize));
  EXPECT_LT(angleBetween(v.view().orientation, before), 1e-7f);
  drag(v, {150, 450}, {250, 450});  // the ball is now centred at (150, 450) with radius 150
  const glm::quat expected = arcballDragResult(before, 300, 900, {150, 450}, {250, 450});
  EXPECT_LT(angleBetween(v.view().orientation, expected), 1e-6f);
}

TEST(Viewer, DropsAreQueuedForTheLoop) {
  ViewerController v(ViewSettings{}, 800, 600);
  InputEvent drop;
  drop.type = InputType::Drop;
  drop.paths = {"a.glb", "b.gltf"};
  EXPECT_FALSE(v.handle(drop));
  EXPECT_EQ(v.takeDroppedPaths(), (std::vector<std::string>{"a.glb", "b.gltf"}));
  EXPECT_TRUE(v.takeDroppedPaths().empty());
}

TEST(Recording, RoundTripsEveryEventType) {
  InputRecording r{640, 480, {}};
  r.events.push_back(cursor(10.5, 20.25));
  r.events.push_back(button(MouseButton::Left, ButtonAction::Press, 10.5, 20.25, kModShift));
  r.events.push_back(key(Key::X, ButtonAction::Press));
  r.events.push_back(scroll(-2));
  InputEvent resize;
  resize.type = InputType::Resize;
  resize.width = 320;
  resize.height = 200;
  resize.frame = 3;
  r.events.push_back(resize);
  InputEvent drop;
  drop.type = InputType::Drop;
  drop.paths = {"/tmp/x y.glb"};
  drop.frame = 4;
  r.events.push_back(drop);
  const std::string path = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/roundtrip.json";
  writeRecording(path, r);
  const InputRecording back = readRecording(path);
  EXPECT_EQ(back.width, 640);
  EXPECT_EQ(back.height, 480);
  ASSERT_EQ(back.events.size(), r.events.size());
  for (std::size_t i = 0; i < r.events.size(); ++i) {
    EXPECT_EQ(back.events[i].type, r.events[i].type);
    EXPECT_EQ(back.events[i].frame, r.events[i].frame);
    EXPECT_EQ(back.events[i].x, r.events[i].x);
    EXPECT_EQ(back.events[i].y, r.events[i].y);
    EXPECT_EQ(back.events[i].button, r.events[i].button);
    EXPECT_EQ(back.events[i].key, r.events[i].key);
    EXPECT_EQ(back.events[i].action, r.events[i].action);
    EXPECT_EQ(back.events[i].mods, r.events[i].mods);
    EXPECT_EQ(back.events[i].width, r.events[i].width);
    EXPECT_EQ(back.events[i].paths, r.events[i].paths);
  }
}

// --record writes the length; a replay's frame numbers are bounded by it.
TEST(Recording, WritesItsLengthAndAFailedWriteKeepsThePreviousFile) {
  InputRecording r{640, 480, {}};
  r.events.push_back(scroll(1));
  r.events.back().frame = 7;
  const std::string path = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/recording_length.json";
  writeRecording(path, r, 9);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"frames\": 9"), std::string::npos) << text;
  EXPECT_EQ(readRecording(path).events.at(0).frame, 7u);
  // The temporary beside a 250-byte name cannot be made (names end at 255): the write fails, even
  // for root, and the previous file stays as it was.
  const std::string target = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/" + std::string(245, 'r') + ".json";
  std::ofstream(target) << "previous";
  EXPECT_THROW(writeRecording(target, r), SystemError);
  std::ifstream back(target);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(back)), std::istreambuf_iterator<char>()), "previous");
  std::remove(target.c_str());
  // A FIFO is refused unopened: reading never blocks.
  const std::string fifo = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/recording_fifo.json";
  std::remove(fifo.c_str());
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  try {
    readRecording(fifo);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.reason(), "cannot open: a FIFO");
  }
  std::remove(fifo.c_str());
}

TEST(Recording, ErrorsNameTheEventAndField) {
  const std::string path = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/bad_recording.json";
  const auto errorOf = [&](const std::string& json) {
    std::ofstream(path) << json;
    try {
      readRecording(path);
    } catch (const InputError& e) {
      return e.where() + ": " + e.reason();
    }
    return std::string("no error");
  };
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"cursor","x":1}]})"), "events[0].y: is missing");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"spin"}]})"),
            "events[0].type: \"spin\" is not cursor, button, key, scroll, resize, drop, tick or control");
  EXPECT_EQ(
      errorOf(
          R"({"window":[10,10],"events":[{"frame":2,"type":"scroll","x":0,"y":1},{"frame":1,"type":"scroll","x":0,"y":1}]})"),
      "events[1].frame: is 1, before the previous event's frame 2 (frames must not decrease)");
  // Frame numbers: integers, not negative, within the recording's length (declared or at most 2^53).
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":-1,"type":"scroll","x":0,"y":1}]})"),
            "events[0].frame: is -1, negative");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":1.5,"type":"scroll","x":0,"y":1}]})"),
            "events[0].frame: must be an integer");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":18446744073709551615,"type":"scroll","x":0,"y":1}]})"),
            "events[0].frame: is 18446744073709551615, more than a recording may have (9007199254740992 frames)");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":1e30,"type":"scroll","x":0,"y":1}]})"),
            "events[0].frame: must be an integer");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"frames":5,"events":[{"frame":5,"type":"scroll","x":0,"y":1},)"
                    R"({"frame":6,"type":"scroll","x":0,"y":1}]})"),
            "events[1].frame: is 6, beyond the recording's length (5 frames)");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"frames":-2,"events":[]})"), "frames: is -2, negative");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"frames":9007199254740993,"events":[]})"),
            "frames: is 9007199254740993, more than a recording may have (9007199254740992)");
  // Valid JSON of the wrong types.
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[7]})"), "events[0]: must be an object (found number)");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":5}]})"),
            "events[0].type: must be a string (found number)");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"drop","paths":"a.glb"}]})"),
            "events[0].paths: must be an array (found string)");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"drop","paths":["a.glb",3]}]})"),
            "events[0].paths[1]: must be a string (found number)");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"key","key":4294967296,"action":1,"mods":0}]})"),
            "events[0].key: is 4294967296, too large");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[],"speed":1})"),
            "speed: unknown field (expected quatview_events, window, frames or events)");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":1e999}]})"),
            "events[0].frame: must be a finite number (number overflow parsing '1e999')");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"key","key":"x","action":1,"mods":0}]})"),
            "events[0].key: must be an integer");
  EXPECT_EQ(errorOf(R"({"window":[0,10],"events":[]})"), "window: size must be 1-16384");
  EXPECT_EQ(errorOf(R"({"events":[]})"), "window: must be [width, height]");
  EXPECT_EQ(errorOf(R"([1,2])"), "events: a recording is an object with an \"events\" array");
}

namespace {
InputEvent tick(double seconds) {
  InputEvent e;
  e.type = InputType::Tick;
  e.seconds = seconds;
  return e;
}
}  // namespace

TEST(ViewerKeyframes, KAddsOneSecondApartAndSpacePlaysTheSlerp) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.handle(key(Key::K, ButtonAction::Press));  // identity at t = 0
  v.setOrientation(rotationFromAxisAngle({0, 0, 1}, glm::radians(90.0f)));
  v.handle(key(Key::K, ButtonAction::Press));  // 90 degrees about z at t = 1
  ASSERT_EQ(v.track().size(), 2u);
  EXPECT_DOUBLE_EQ(v.track().keys()[1].time, 1.0);
  v.handle(key(Key::Space, ButtonAction::Press));  // from the end: starts again at the first key
  EXPECT_TRUE(v.playing());
  EXPECT_LT(angleBetween(v.view().orientation, glm::quat(1, 0, 0, 0)), 1e-7f);
  EXPECT_TRUE(v.handle(tick(0.5)));
  // Halfway in time is halfway in angle: 45 degrees about z (the half-angle form, docs/QUATERNIONS.md section 3).
  EXPECT_LT(angleBetween(v.view().orientation, rotationFromAxisAngle({0, 0, 1}, glm::radians(45.0f))), 1e-6f);
  v.handle(tick(0.75));  // past the end: clamped at the last key, and stopped
  EXPECT_FALSE(v.playing());
  EXPECT_LT(angleBetween(v.view().orientation, v.track().keys()[1].orientation), 1e-7f);
}

TEST(ViewerKeyframes, LoopWrapsAndADragPauses) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.handle(key(Key::K, ButtonAction::Press));
  v.setOrientation(rotationFromAxisAngle({0, 1, 0}, glm::radians(60.0f)));
  v.handle(key(Key::K, ButtonAction::Press));
  v.handle(key(Key::L, ButtonAction::Press));
  EXPECT_TRUE(v.track().loops());
  v.handle(key(Key::Space, ButtonAction::Press));
  v.handle(tick(1.25));  // one period and a quarter
  EXPECT_TRUE(v.playing());
  EXPECT_NEAR(v.playTime(), 0.25, 1e-9);
  EXPECT_LT(angleBetween(v.view().orientation, rotationFromAxisAngle({0, 1, 0}, glm::radians(15.0f))), 1e-6f);
  v.handle(button(MouseButton::Left, ButtonAction::Press, 400, 300));
  EXPECT_FALSE(v.playing());
  v.handle(button(MouseButton::Left, ButtonAction::Release, 400, 300));
}

TEST(ViewerKeyframes, BackspaceJumpAndSaveRequest) {
  ViewerController v(ViewSettings{}, 800, 600);
  EXPECT_FALSE(v.handle(key(Key::Backspace, ButtonAction::Press)));  // nothing to remove
  v.handle(key(Key::K, ButtonAction::Press));
  const glm::quat turned = rotationFromAxisAngle({1, 0, 0}, glm::radians(30.0f));
  v.setOrientation(turned);
  v.handle(key(Key::K, ButtonAction::Press));
  v.jumpToKey(0);
  EXPECT_LT(angleBetween(v.view().orientation, glm::quat(1, 0, 0, 0)), 1e-7f);
  v.jumpToKey(1);
  EXPECT_LT(angleBetween(v.view().orientation, turned), 1e-7f);
  EXPECT_TRUE(v.handle(key(Key::Backspace, ButtonAction::Press)));
  EXPECT_EQ(v.track().size(), 1u);
  InputEvent ctrlS = key(Key::S, ButtonAction::Press);
  ctrlS.mods = kModControl;
  v.handle(ctrlS);
  EXPECT_TRUE(v.takeSaveKeyframesRequest());
  EXPECT_FALSE(v.takeScreenshotRequest());  // Ctrl+S saves keys, S alone takes a screenshot
}

// The HUD's typed fields: ImGui reads an overlong number ("1e99999", 50 nines) as infinity. Before, the
// axis field passed it to rotationFromAxisAngle, whose std::invalid_argument ended the viewer (exit 3);
// now every value gives a rotation or a message for the HUD.
TEST(TypedOrientation, BadValuesAreMessagesNotExceptions) {
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const float axisInf[4] = {inf, 0, 0, 30};
  TypedOrientation r = typedAxisAngleOrientation(axisInf);
  EXPECT_FALSE(r.rotation);
  EXPECT_EQ(r.error, "the axis x is not a finite number (too long, or not a number)");
  const float angleNan[4] = {0, 1, 0, nan};
  EXPECT_EQ(typedAxisAngleOrientation(angleNan).error, "the angle is not a finite number (too long, or not a number)");
  const float zeroAxis[4] = {0, 0, 0, 30};
  EXPECT_EQ(typedAxisAngleOrientation(zeroAxis).error, "a zero axis has no direction");
  const float quatInf[4] = {1, 0, -inf, 0};
  EXPECT_EQ(typedQuaternionOrientation(quatInf).error, "y is not a finite number (too long, or not a number)");
  const float zero[4] = {0, 0, 0, 0};
  EXPECT_EQ(typedQuaternionOrientation(zero).error, "a zero quaternion is not a rotation");
  // Huge but finite values are rotations: the axis is scaled, the angle taken modulo 720 degrees.
  const float hugeAxis[4] = {3e38f, 3e38f, 0, 90};
  r = typedAxisAngleOrientation(hugeAxis);
  ASSERT_TRUE(r.rotation) << r.error;
  EXPECT_LT(angleBetween(*r.rotation, rotationFromAxisAngle({1, 1, 0}, glm::radians(90.0f))), 1e-6f);
  const float hugeAngle[4] = {0, 1, 0, 720.0f * 1000.0f + 90.0f};
  r = typedAxisAngleOrientation(hugeAngle);
  ASSERT_TRUE(r.rotation);
  EXPECT_LT(angleBetween(*r.rotation, rotationFromAxisAngle({0, 1, 0}, glm::radians(90.0f))), 1e-5f);
  const float q[4] = {2, 0, 0, 0};
  r = typedQuaternionOrientation(q);
  ASSERT_TRUE(r.rotation);
  EXPECT_EQ(*r.rotation, glm::quat(1, 0, 0, 0));
}

// K 4000 times: each add updates the squad controls in O(1) (it rebuilt them all: quadratic).
TEST(ViewerKeyframes, ManyKPresses) {
  ViewerController v(ViewSettings{}, 640, 480);
  for (int i = 0; i < 4000; ++i) {
    v.handle(key(Key::K, ButtonAction::Press));
    v.handle(key(Key::K, ButtonAction::Release));
  }
  EXPECT_EQ(v.track().size(), 4000u);
  EXPECT_EQ(v.track().endTime(), 3999.0);
}

// ---- The file's animation, cameras, scenes and light ---------------------------------------------

namespace {

// A scene with what the viewer reads of a file: animations (start, end), cameras, scenes.
Scene fileWith(const std::vector<std::pair<float, float>>& ranges, int cameras = 0, int scenes = 1, int scene = 0) {
  Scene s;
  for (const auto& [start, end] : ranges) {
    Animation a;
    a.start = start;
    a.end = end;
    s.animations.push_back(a);
  }
  s.cameras.resize(static_cast<std::size_t>(cameras));
  s.scenes.resize(static_cast<std::size_t>(scenes));
  s.sceneIndex = scene;
  return s;
}

InputEvent press(Key k) { return key(k, ButtonAction::Press); }
InputEvent shiftPress(Key k) {
  InputEvent e = press(k);
  e.mods = kModShift;
  return e;
}

}  // namespace

TEST(ViewerAnimation, TheFirstPlaysOnOpenAndTicksAdvanceItByTheSpeed) {
  ViewerController v(ViewSettings{}, 800, 600);
  EXPECT_FALSE(v.animating());
  v.openModel(fileWith({{1.0f, 4.0f}, {0.0f, 2.0f}}), 0);
  EXPECT_EQ(v.animation().index, 0);
  EXPECT_TRUE(v.animation().playhead.playing);
  EXPECT_TRUE(v.animating());
  EXPECT_EQ(v.animation().playhead.time, 1.0);  // from its own start
  EXPECT_TRUE(v.handle(tick(0.5)));
  EXPECT_EQ(v.animation().playhead.time, 1.5);
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::AnimationSpeed, 2.0)));
  v.handle(tick(0.25));
  EXPECT_EQ(v.animation().playhead.time, 2.0);
  // Looping (the default): 2 + 2 * 1.5 = 5 wraps to 1 + (5 - 1) mod 3 = 2.
  v.handle(tick(1.5));
  EXPECT_EQ(v.animation().playhead.time, 2.0);
  EXPECT_TRUE(v.animation().playhead.playing);
  // Speed stays within its range.
  v.handle(controlEvent(ViewerControl::AnimationSpeed, 100.0));
  EXPECT_EQ(v.animation().playhead.speed, kMaxSpeed);
  v.handle(controlEvent(ViewerControl::AnimationSpeed, 0.0));
  EXPECT_EQ(v.animation().playhead.speed, kMinSpeed);
}

TEST(ViewerAnimation, WithoutLoopItStopsAtTheEndAndPRestartsIt) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.openModel(fileWith({{0.0f, 2.0f}}), 0);
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::AnimationLoop, 0)));
  v.handle(tick(1.5));
  v.handle(tick(1.5));
  EXPECT_EQ(v.animation().playhead.time, 2.0);  // held at the end
  EXPECT_FALSE(v.animation().playhead.playing);
  EXPECT_FALSE(v.animating());  // no more Tick events needed
  EXPECT_FALSE(v.handle(tick(0.5)));
  v.handle(press(Key::P));  // from the end: again from the start
  EXPECT_TRUE(v.animation().playhead.playing);
  EXPECT_EQ(v.animation().playhead.time, 0.0);
  v.handle(tick(0.5));
  v.handle(press(Key::P));  // pause: time stands still
  EXPECT_FALSE(v.animation().playhead.playing);
  EXPECT_FALSE(v.handle(tick(0.5)));
  EXPECT_EQ(v.animation().playhead.time, 0.5);
  v.handle(press(Key::P));  // resume from where it was
  v.handle(tick(0.25));
  EXPECT_EQ(v.animation().playhead.time, 0.75);
}

TEST(ViewerAnimation, ScrubbingAndArrowsSeekAndPause) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.openModel(fileWith({{0.5f, 3.0f}}), 0);
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::AnimationTime, 2.25)));
  EXPECT_FALSE(v.animation().playhead.playing);
  EXPECT_EQ(v.animation().playhead.time, 2.25);
  v.handle(press(Key::Right));
  EXPECT_EQ(v.animation().playhead.time, 2.25 + kTimeStep);
  v.handle(press(Key::Left));
  v.handle(press(Key::Left));
  EXPECT_DOUBLE_EQ(v.animation().playhead.time, 2.25 - kTimeStep);
  v.handle(controlEvent(ViewerControl::AnimationTime, 99.0));  // clamped to the animation
  EXPECT_EQ(v.animation().playhead.time, 3.0);
  v.handle(controlEvent(ViewerControl::AnimationTime, -99.0));
  EXPECT_EQ(v.animation().playhead.time, 0.5);
  v.handle(controlEvent(ViewerControl::AnimationPlaying, 1));
  EXPECT_TRUE(v.animation().playhead.playing);
}

TEST(ViewerAnimation, NCyclesThroughTheAnimationsAndNone) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.openModel(fileWith({{0.0f, 1.0f}, {2.0f, 5.0f}}), 0);
  v.handle(tick(0.5));
  v.handle(press(Key::N));
  EXPECT_EQ(v.animation().index, 1);
  EXPECT_EQ(v.animation().playhead.time, 2.0);  // each from its own start, playing
  EXPECT_TRUE(v.animation().playhead.playing);
  v.handle(press(Key::N));
  EXPECT_EQ(v.animation().index, -1);  // none: the rest pose
  EXPECT_FALSE(v.animating());
  v.handle(press(Key::N));
  EXPECT_EQ(v.animation().index, 0);
  // The HUD's list chooses directly; an index the file does not have is ignored.
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::Animation, 1)));
  EXPECT_EQ(v.animation().index, 1);
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::Animation, 2)));
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::Animation, 0.5)));
  EXPECT_EQ(v.animation().index, 1);
  // A file without animations: N does nothing; a one-key animation (no duration) does not play.
  v.openModel(fileWith({}), 0);
  EXPECT_EQ(v.animation().index, -1);
  EXPECT_FALSE(v.handle(press(Key::N)));
  v.openModel(fileWith({{1.0f, 1.0f}}), 0);
  EXPECT_EQ(v.animation().index, 0);
  EXPECT_FALSE(v.animation().playhead.playing);
  v.handle(press(Key::P));
  EXPECT_FALSE(v.animation().playhead.playing);
}

// Keyframes (Space) and the file's animation (P) are separate; one Tick advances both.
TEST(ViewerAnimation, KeyframesAndTheFilesAnimationShareTheTicks) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.openModel(fileWith({{0.0f, 10.0f}}), 0);
  v.handle(press(Key::K));
  v.setOrientation(rotationFromAxisAngle({0, 1, 0}, glm::radians(90.0f)));
  v.handle(press(Key::K));
  v.handle(press(Key::Space));
  v.handle(tick(0.5));
  EXPECT_EQ(v.playTime(), 0.5);
  EXPECT_EQ(v.animation().playhead.time, 0.5);
  // A drag stops the keyframes, not the file's motion.
  v.handle(button(MouseButton::Left, ButtonAction::Press, 400, 300));
  v.handle(button(MouseButton::Left, ButtonAction::Release, 400, 300));
  EXPECT_FALSE(v.playing());
  EXPECT_TRUE(v.animation().playhead.playing);
}

TEST(ViewerCameras, CCyclesTheFilesCamerasThenTheFramingOne) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.openModel(fileWith({}, 2), -1, 1);
  EXPECT_EQ(v.view().camera, 1);  // --camera 1
  v.handle(press(Key::C));
  EXPECT_EQ(v.view().camera, -1);
  v.handle(press(Key::C));
  EXPECT_EQ(v.view().camera, 0);
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::Camera, -1)));
  EXPECT_EQ(v.view().camera, -1);
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::Camera, 2)));
  v.openModel(fileWith({}, 0), -1, 1);  // a file without cameras: the framing camera
  EXPECT_EQ(v.view().camera, -1);
  EXPECT_FALSE(v.handle(press(Key::C)));
}

TEST(ViewerVariants, VCyclesTheFilesMaterialVariantsThenTheOwnMaterials) {
  ViewerController v(ViewSettings{}, 800, 600);
  Scene shoe = fileWith({});
  shoe.variants = {{"midnight"}, {"beach"}};
  v.openModel(shoe, -1, -1, 1);  // --variant 1
  EXPECT_EQ(v.variantCount(), 2);
  EXPECT_EQ(v.view().variant, 1);
  EXPECT_TRUE(v.handle(press(Key::V)));
  EXPECT_EQ(v.view().variant, -1);
  v.handle(press(Key::V));
  EXPECT_EQ(v.view().variant, 0);
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::Variant, 1)));
  EXPECT_EQ(v.view().variant, 1);
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::Variant, 2)));
  EXPECT_EQ(v.view().variant, 1);
  v.openModel(fileWith({}), -1, -1, 1);  // a file without variants: its own materials
  EXPECT_EQ(v.view().variant, -1);
  EXPECT_FALSE(v.handle(press(Key::V)));
}

TEST(ViewerScenes, ShiftGRequestsTheNextSceneWhichTheLoopLoads) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.openModel(fileWith({}, 0, 3, 0), -1);
  v.handle(shiftPress(Key::G));
  EXPECT_EQ(v.takeSceneRequest(), 1);
  EXPECT_EQ(v.takeSceneRequest(), std::nullopt);
  v.openModel(fileWith({}, 0, 3, 2), -1);  // the loop loaded scene 2
  v.handle(shiftPress(Key::G));
  EXPECT_EQ(v.takeSceneRequest(), 0);  // wraps
  v.handle(controlEvent(ViewerControl::Scene, 1));
  EXPECT_EQ(v.takeSceneRequest(), 1);
  v.handle(controlEvent(ViewerControl::Scene, 2));  // the one shown: nothing to load
  EXPECT_EQ(v.takeSceneRequest(), std::nullopt);
  v.handle(controlEvent(ViewerControl::Scene, 3));
  EXPECT_EQ(v.takeSceneRequest(), std::nullopt);
  v.openModel(fileWith({}, 0, 1, 0), -1);  // one scene: Shift+G does nothing
  v.handle(shiftPress(Key::G));
  EXPECT_EQ(v.takeSceneRequest(), std::nullopt);
  EXPECT_TRUE(v.handle(press(Key::G)));  // G alone is the grid, never a scene
  EXPECT_EQ(v.takeSceneRequest(), std::nullopt);
}

TEST(ViewerOverlays, GTogglesTheGridAndWTheWireframe) {
  ViewSettings start;
  start.up = glm::vec3(0, 0, 1);  // --up +Z
  ViewerController v(start, 800, 600);
  v.openModel(fileWith({}, 0, 3, 0), -1);
  EXPECT_FALSE(v.view().grid);
  EXPECT_TRUE(v.handle(press(Key::G)));
  EXPECT_TRUE(v.view().grid);
  EXPECT_FALSE(v.view().wireframe);
  EXPECT_TRUE(v.handle(press(Key::W)));
  EXPECT_TRUE(v.view().wireframe);
  v.handle(key(Key::W, ButtonAction::Release));  // a release toggles nothing
  EXPECT_TRUE(v.view().wireframe);
  v.handle(press(Key::G));
  v.handle(press(Key::W));
  EXPECT_FALSE(v.view().grid);
  EXPECT_FALSE(v.view().wireframe);
  EXPECT_EQ(v.view().up, glm::vec3(0, 0, 1));          // the grid stays across the model's up axis
  EXPECT_FALSE(v.handle(press(Key::W), false, true));  // the HUD is typing: the letter is its
  EXPECT_FALSE(v.view().wireframe);
}

TEST(ViewerLight, KeysToggleCycleAndStep) {
  ViewerController v(ViewSettings{}, 800, 600);
  EXPECT_TRUE(v.view().environmentLight);
  v.handle(press(Key::E));
  EXPECT_FALSE(v.view().environmentLight);
  v.handle(press(Key::B));
  EXPECT_EQ(v.view().backgroundKind, BackgroundKind::Environment);
  v.handle(press(Key::B));
  EXPECT_EQ(v.view().backgroundKind, BackgroundKind::Color);
  const ToneMap order[] = {ToneMap::Aces, ToneMap::None, ToneMap::PbrNeutral};
  for (const ToneMap expected : order) {
    v.handle(press(Key::T));
    EXPECT_EQ(v.view().toneMap, expected);
  }
  v.handle(press(Key::RightBracket));
  EXPECT_EQ(v.view().exposure, 0.5f);
  v.handle(press(Key::LeftBracket));
  v.handle(press(Key::LeftBracket));
  EXPECT_EQ(v.view().exposure, -0.5f);
  for (int i = 0; i < 40; ++i) v.handle(press(Key::RightBracket));
  EXPECT_EQ(v.view().exposure, kMaxExposure);
  // M: lit, then every debug view of issue 9 in order, then lit again.
  const Shading cycle[] = {
      Shading::BaseColor,     Shading::Metallic,  Shading::Roughness, Shading::Occlusion, Shading::Emissive,
      Shading::ShadingNormal, Shading::Texcoord0, Shading::Texcoord1, Shading::Alpha,     Shading::Lit};
  for (const Shading expected : cycle) {
    v.handle(press(Key::M));
    EXPECT_EQ(v.view().shading, expected) << shadingLabel(expected);
  }
  // R turns the model back; the light and shading stay as chosen.
  drag(v, {400, 300}, {500, 300});
  v.handle(press(Key::R));
  EXPECT_EQ(v.view().orientation, glm::quat(1, 0, 0, 0));
  EXPECT_EQ(v.view().exposure, kMaxExposure);
  EXPECT_FALSE(v.view().environmentLight);
  // From a mode outside the cycle (--shading normals), M goes to lit.
  ViewSettings normals;
  normals.shading = Shading::Normals;
  ViewerController w(normals, 800, 600);
  w.handle(press(Key::M));
  EXPECT_EQ(w.view().shading, Shading::Lit);
}

TEST(ViewerLight, ShiftRResetsEveryDisplayModeToHowTheWindowOpened) {
  ViewSettings opened;
  opened.shading = Shading::Normals;  // --shading normals: the mode it opened with, not the default
  ViewerController v(opened, 800, 600);
  v.openWithRotationMode(RotationMode::Orbit);  // --rotation orbit
  Scene file = fileWith({}, 2);
  file.variants = {{"midnight"}, {"beach"}};
  file.nodes.resize(3);
  v.openModel(file, -1, 1, 0);  // --camera 1 --variant 0
  v.setNodeChoices({1}, -1, -1);
  for (const Key k : {Key::M, Key::T, Key::RightBracket, Key::E, Key::B, Key::O, Key::C, Key::V, Key::G, Key::D, Key::W,
                      Key::H, Key::I, Key::K, Key::A})
    v.handle(press(k));
  drag(v, {400, 300}, {500, 300});
  v.handle(scroll(2));
  v.handle(press(Key::K));
  v.handle(press(Key::Space));
  ASSERT_TRUE(v.animating());
  ASSERT_NE(v.view().shading, opened.shading);
  ASSERT_EQ(v.rotationMode(), RotationMode::Arcball);
  EXPECT_TRUE(v.handle(shiftPress(Key::R)));
  const ViewSettings& now = v.view();
  EXPECT_EQ(now.shading, Shading::Normals);
  EXPECT_EQ(now.toneMap, opened.toneMap);
  EXPECT_EQ(now.exposure, opened.exposure);
  EXPECT_EQ(now.environmentLight, opened.environmentLight);
  EXPECT_EQ(now.backgroundKind, opened.backgroundKind);
  EXPECT_EQ(now.projection, opened.projection);
  EXPECT_EQ(now.camera, 1);
  EXPECT_EQ(now.variant, 0);
  EXPECT_EQ(now.grid, opened.grid);
  EXPECT_EQ(now.shadow, opened.shadow);
  EXPECT_EQ(now.wireframe, opened.wireframe);
  EXPECT_EQ(now.orientation, opened.orientation);
  EXPECT_EQ(now.zoom, 1.0f);
  EXPECT_EQ(v.rotationMode(), RotationMode::Orbit);
  EXPECT_FALSE(v.helpVisible());
  EXPECT_FALSE(v.outlineVisible());
  EXPECT_FALSE(v.animating());  // the keyframes stop and stay
  EXPECT_EQ(v.track().size(), 2u);
  EXPECT_EQ(now.hiddenNodes, std::vector<int>{1});  // the outline's choices stay
  v.handle(press(Key::R));                          // R alone keeps the modes
  v.handle(press(Key::G));
  v.handle(press(Key::R));
  EXPECT_TRUE(v.view().grid);
}

TEST(ViewerLight, ControlsSetValuesAndIgnoreOnesOutOfRange) {
  ViewerController v(ViewSettings{}, 800, 600);
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::ToneMap, static_cast<int>(ToneMap::None))));
  EXPECT_EQ(v.view().toneMap, ToneMap::None);
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::ToneMap, 3)));
  EXPECT_EQ(v.view().toneMap, ToneMap::None);
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::Shading, static_cast<int>(Shading::Roughness))));
  EXPECT_EQ(v.view().shading, Shading::Roughness);
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::Shading, kShadingCount)));
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::Shading, -1)));
  EXPECT_EQ(v.view().shading, Shading::Roughness);
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::Exposure, -1.25)));
  EXPECT_EQ(v.view().exposure, -1.25f);
  v.handle(controlEvent(ViewerControl::Exposure, -1e9));
  EXPECT_EQ(v.view().exposure, -kMaxExposure);
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::Exposure, std::numeric_limits<double>::quiet_NaN())));
  EXPECT_EQ(v.view().exposure, -kMaxExposure);
  v.handle(controlEvent(ViewerControl::EnvironmentLight, 0));
  EXPECT_FALSE(v.view().environmentLight);
  v.handle(controlEvent(ViewerControl::Background, 1));
  EXPECT_EQ(v.view().backgroundKind, BackgroundKind::Environment);
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::Background, 2)));
  InputEvent unknown = controlEvent(ViewerControl::Exposure, 1);
  unknown.control = kViewerControlCount;
  EXPECT_FALSE(v.handle(unknown));
  // The HUD's typed orientation and key list are controls too.
  const glm::quat turned = rotationFromAxisAngle({0, 0, 1}, glm::radians(40.0f));
  EXPECT_TRUE(v.handle(orientationEvent(turned)));
  EXPECT_LT(angleBetween(v.view().orientation, turned), 1e-7f);
  EXPECT_FALSE(v.handle(orientationEvent(glm::quat(0, 0, 0, 0))));
  v.handle(press(Key::K));
  EXPECT_FALSE(v.handle(controlEvent(ViewerControl::JumpToKey, 1)));
  v.setOrientation(glm::quat(1, 0, 0, 0));
  EXPECT_TRUE(v.handle(controlEvent(ViewerControl::JumpToKey, 0)));
  EXPECT_LT(angleBetween(v.view().orientation, turned), 1e-7f);
}

TEST(Recording, ControlEventsRoundTripByName) {
  InputRecording r{320, 240, {}};
  r.events.push_back(controlEvent(ViewerControl::AnimationTime, 1.0 / 3.0));
  r.events.push_back(orientationEvent(rotationFromAxisAngle({1, 2, 3}, 0.7f)));
  r.events.push_back(controlEvent(ViewerControl::Shading, static_cast<int>(Shading::Alpha)));
  const std::string path = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/controls.json";
  writeRecording(path, r);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"control\": \"animation-time\""), std::string::npos) << text;
  const InputRecording back = readRecording(path);
  ASSERT_EQ(back.events.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back.events[i].type, InputType::Control);
    EXPECT_EQ(back.events[i].control, r.events[i].control);
    EXPECT_EQ(back.events[i].values, r.events[i].values);  // bit for bit, 1/3 included
  }
  for (int c = 0; c < kViewerControlCount; ++c)
    EXPECT_EQ(controlNamed(controlName(static_cast<ViewerControl>(c))), static_cast<ViewerControl>(c));
  EXPECT_EQ(controlNamed("spin"), std::nullopt);
}

TEST(Recording, ControlErrorsNameTheField) {
  const std::string path = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/bad_controls.json";
  const auto errorOf = [&](const std::string& json) {
    std::ofstream(path) << json;
    try {
      readRecording(path);
    } catch (const InputError& e) {
      return e.where() + ": " + e.reason();
    }
    return std::string("no error");
  };
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"control","control":"warp","values":[1]}]})"),
            "events[0].control: \"warp\" is not a control of the viewer");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"control","values":[1]}]})"),
            "events[0].control: is missing");
  EXPECT_EQ(errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"control","control":"exposure"}]})"),
            "events[0].values: must be an array of 1 numbers");
  EXPECT_EQ(
      errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"control","control":"orientation","values":[1,0]}]})"),
      "events[0].values: must be an array of 4 numbers");
  EXPECT_EQ(
      errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"control","control":"exposure","values":["1"]}]})"),
      "events[0].values[0]: must be a finite number");
  EXPECT_EQ(
      errorOf(R"({"window":[10,10],"events":[{"frame":0,"type":"control","control":"exposure","values":[1e999]}]})"),
      "events[0].values[0]: must be a finite number (number overflow parsing '1e999')");
}

// Playback replays exactly: irregular frame times written to a recording and read back give the
// same animation time, bit for bit, as the live session had.
TEST(Recording, APlayingAnimationReplaysToTheSameTime) {
  const Scene file = fileWith({{0.0f, 2.5f}, {0.0f, 1.0f}});
  ViewerController live(ViewSettings{}, 640, 480);
  live.openModel(file, 0);
  InputRecording r{640, 480, {}};
  double seconds = 1.0 / 60.0;
  for (std::uint64_t frame = 0; frame < 500; ++frame) {
    seconds = std::fmod(seconds * 1.618033988749895 + 0.003, 0.05);  // irregular, like a real clock
    InputEvent e = tick(seconds);
    if (frame == 200) e = controlEvent(ViewerControl::AnimationSpeed, 1.37);
    if (frame == 300) e = press(Key::N);
    e.frame = frame;
    r.events.push_back(e);
    live.handle(e);
  }
  const std::string path = std::string(QUATVIEW_TEST_OUTPUT_DIR) + "/playback.json";
  writeRecording(path, r);
  ViewerController replayed(ViewSettings{}, 640, 480);
  replayed.openModel(file, 0);
  for (const InputEvent& e : readRecording(path).events) replayed.handle(e);
  EXPECT_EQ(replayed.animation().index, 1);
  EXPECT_EQ(replayed.animation().playhead.time, live.animation().playhead.time);
  EXPECT_EQ(replayed.animation().playhead.speed, 1.37);
  // The check can fail: one tick a microsecond longer is a different time.
  ViewerController off(ViewSettings{}, 640, 480);
  off.openModel(file, 0);
  InputRecording changed = readRecording(path);
  changed.events[450].seconds += 1e-6;
  for (const InputEvent& e : changed.events) off.handle(e);
  EXPECT_NE(off.animation().playhead.time, live.animation().playhead.time);
}

// ---- The key table (viewer/viewer_keys.h) ----

TEST(ViewerKeys, TheBindingNeedingTheMostHeldModifiersWins) {
  EXPECT_EQ(bindingFor(Key::S, 0)->command, KeyCommand::Screenshot);
  EXPECT_EQ(bindingFor(Key::S, kModShift)->command, KeyCommand::ScreenshotWithHud);
  EXPECT_EQ(bindingFor(Key::S, kModShift | kModAlt)->command, KeyCommand::ScreenshotWithHud);  // Alt not needed
  EXPECT_EQ(bindingFor(Key::O, 0)->command, KeyCommand::ToggleProjection);
  EXPECT_EQ(bindingFor(Key::O, kModControl)->command, KeyCommand::OpenFile);
  EXPECT_EQ(bindingFor(Key::S, kModControl)->command, KeyCommand::SaveKeyframes);
  EXPECT_EQ(bindingFor(Key::S, kModControl | kModShift)->command, KeyCommand::SaveKeyframes);
  EXPECT_EQ(bindingFor(Key::G, 0)->command, KeyCommand::Grid);
  EXPECT_EQ(bindingFor(Key::G, kModControl)->command, KeyCommand::Grid);
  EXPECT_EQ(bindingFor(Key::G, kModShift | kModControl)->command, KeyCommand::NextScene);
  EXPECT_EQ(bindingFor(Key::X, 0), nullptr);    // held for a constrained drag, bound to no command
  EXPECT_EQ(bindingFor(Key{290}, 0), nullptr);  // F1: not bound
  EXPECT_EQ(bindingFor(Key::Escape, 0)->command, KeyCommand::ClearSelection);  // quits with nothing selected
  EXPECT_EQ(bindingFor(Key::Q, 0)->command, KeyCommand::Quit);
  EXPECT_EQ(bindingFor(Key::M, 0)->command, KeyCommand::NextShading);
  EXPECT_EQ(bindingFor(Key::M, kModShift)->command, KeyCommand::MeasureMode);
}

TEST(ViewerKeys, EveryBindingIsInTheHelpUnderItsLabel) {
  const std::string help = kViewerControls;
  EXPECT_EQ(help, viewerControlsText());
  for (const KeyBinding& b : kKeyBindings) {
    const std::string label = keyLabel(b);
    EXPECT_NE(help.find(label), std::string::npos) << label;
    EXPECT_NE(help.find(b.help), std::string::npos) << b.help;
  }
  for (const PointerControl& p : kPointerControls) EXPECT_NE(help.find(p.help), std::string::npos) << p.help;
  EXPECT_NE(help.find("Ctrl+S "), std::string::npos);
  EXPECT_NE(help.find("Shift+G "), std::string::npos);
  EXPECT_NE(help.find("Esc "), std::string::npos);
  EXPECT_NE(help.find("Shift+M "), std::string::npos);
  EXPECT_NE(help.find("Page Down "), std::string::npos);
}

// docs/CLI.md's list of the controls is the table's (the packaging.synopsis check does the same for the
// option table): on a difference, the message holds the block to paste between the markers.
TEST(ViewerKeys, TheDocsListIsTheTables) {
  const std::string path = std::string(QUATVIEW_TEST_DATA_DIR) + "/../../docs/CLI.md";
  std::ifstream in(path, std::ios::binary);
  ASSERT_TRUE(in) << path;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(withViewerControls(text), text)
      << path << ": the viewer's controls differ from src/viewer/viewer_keys.h; between <!-- viewer-controls --> and "
      << "<!-- /viewer-controls --> put:\n"
      << viewerControlsMarkdown();
  EXPECT_THROW(withViewerControls("no markers"), std::invalid_argument);
}

// ---- The pointer and the play heads ----

TEST(Viewer, PointerIsOneStateAtATime) {
  ViewerController v(ViewSettings{}, 800, 600);
  EXPECT_EQ(v.pointer(), Pointer::Idle);
  v.handle(button(MouseButton::Left, ButtonAction::Press, 400, 300));
  EXPECT_EQ(v.pointer(), Pointer::Rotating);
  const Handled moved = v.handle(cursor(450, 300));
  EXPECT_TRUE(moved.changed);
  EXPECT_TRUE(moved.movedByPointer);
  v.handle(button(MouseButton::Right, ButtonAction::Press, 450, 300));  // no pan while rotating
  EXPECT_EQ(v.pointer(), Pointer::Rotating);
  const Handled released = v.handle(button(MouseButton::Left, ButtonAction::Release, 450, 300));
  EXPECT_TRUE(released.changed);
  EXPECT_FALSE(released.movedByPointer);
  EXPECT_EQ(v.pointer(), Pointer::Idle);
  v.handle(button(MouseButton::Right, ButtonAction::Press, 400, 300));
  EXPECT_EQ(v.pointer(), Pointer::Panning);
  v.handle(button(MouseButton::Left, ButtonAction::Press, 400, 300));  // no rotation while panning
  EXPECT_EQ(v.pointer(), Pointer::Panning);
  EXPECT_TRUE(v.handle(cursor(420, 300)).movedByPointer);
  v.handle(button(MouseButton::Right, ButtonAction::Release, 420, 300));
  EXPECT_EQ(v.pointer(), Pointer::Idle);
  const Handled idle = v.handle(cursor(500, 300));
  EXPECT_FALSE(idle.changed);
  EXPECT_FALSE(idle.movedByPointer);
  // R ends a drag where it is.
  v.handle(button(MouseButton::Left, ButtonAction::Press, 400, 300));
  v.handle(key(Key::R, ButtonAction::Press));
  EXPECT_EQ(v.pointer(), Pointer::Idle);
  EXPECT_FALSE(v.handle(cursor(600, 300)).changed);
}

TEST(Playhead, AdvancesByItsSpeedWrapsWhenLoopingElseStops) {
  Playhead head;
  head.advance(1.0, 0, 2, true);
  EXPECT_EQ(head.time, 0.0);  // paused: time stands
  head.playing = true;
  head.speed = 2;
  head.advance(0.25, 1, 3, true);
  EXPECT_EQ(head.time, 0.5);
  head.time = 2.5;
  head.advance(0.5, 1, 3, true);  // 3.5 wraps to 1.5
  EXPECT_EQ(head.time, 1.5);
  EXPECT_TRUE(head.playing);
  head.advance(1.0, 1, 3, false);  // 3.5: held at the end
  EXPECT_EQ(head.time, 3.0);
  EXPECT_FALSE(head.playing);
  Playhead still;  // a looping time line without length runs on
  still.playing = true;
  still.time = 1;
  still.advance(0.5, 1, 1, true);
  EXPECT_EQ(still.time, 1.5);
  EXPECT_TRUE(still.playing);
}

namespace {

// A surface picked on `node` at scene point `world`, as Renderer::pick would give it.
Pick hit(int node, glm::vec3 world) {
  SurfacePick s;
  s.node = node;
  s.mesh = 0;
  s.primitive = 0;
  s.world = world;
  return Pick{10, 20, s};
}

}  // namespace

// A press and release within kClickSlop is a click: a pick request at the press, and no turn; a move
// past the slop is a drag from the press, as before, and asks for no pick.
TEST(ViewerPicking, AClickPicksAndTurnsNothingADragTurnsAndPicksNothing) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.handle(button(MouseButton::Left, ButtonAction::Press, 400, 300));
  v.handle(cursor(402, 301));
  EXPECT_EQ(v.view().orientation, glm::quat(1, 0, 0, 0));  // within the slop nothing turns
  v.handle(button(MouseButton::Left, ButtonAction::Release, 402, 301));
  EXPECT_EQ(v.view().orientation, glm::quat(1, 0, 0, 0));
  const std::optional<glm::dvec2> at = v.takeClick();
  ASSERT_TRUE(at.has_value());
  EXPECT_EQ(*at, glm::dvec2(400, 300));
  EXPECT_FALSE(v.takeClick().has_value());        // taken once
  EXPECT_FALSE(v.takePickRequest().has_value());  // the click is not yet a pick: the loop's Pick event is
  EXPECT_TRUE(v.handle(pickEvent(400, 300)));
  EXPECT_EQ(v.takePickRequest(), std::optional<glm::dvec2>(glm::dvec2(400, 300)));
  // Twin: a drag of 10 pixels turns (the arcball from the press) and asks for no pick.
  drag(v, {400, 300}, {410, 300});
  EXPECT_FALSE(v.takeClick().has_value());
  const glm::quat expected = arcballDragResult(glm::quat(1, 0, 0, 0), 800, 600, {400, 300}, {410, 300});
  EXPECT_LT(angleBetween(v.view().orientation, expected), 1e-6f);
}

// Esc clears a selection and keeps the viewer; with nothing selected it quits, as before.
TEST(ViewerPicking, EscClearsTheSelectionThenQuits) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.selection().add(hit(3, {1, 2, 3}));
  EXPECT_EQ(v.selection().selectedNode(), 3);
  EXPECT_TRUE(v.handle(press(Key::Escape)));
  EXPECT_EQ(v.selection().selectedNode(), -1);
  EXPECT_FALSE(v.takeQuitRequest());
  v.handle(press(Key::Escape));
  EXPECT_TRUE(v.takeQuitRequest());
}

// Shift+M: two hits measure, a third starts anew; the background selects nothing and adds no point.
TEST(ViewerPicking, MeasureModeTakesPointsInPairs) {
  ViewerController v(ViewSettings{}, 800, 600);
  v.handle(shiftPress(Key::M));
  ASSERT_TRUE(v.selection().measuring());
  EXPECT_EQ(v.view().shading, Shading::Lit);  // Shift+M is not M
  Selection& s = v.selection();
  EXPECT_FALSE(s.add(hit(0, {0, 0, 0})).has_value());
  EXPECT_FALSE(s.add(Pick{1, 1, std::nullopt}).has_value());  // the background: no point
  EXPECT_EQ(s.selectedNode(), -1);
  const std::optional<Measurement> m = s.add(hit(1, {3, 4, 12}));
  ASSERT_TRUE(m.has_value());
  EXPECT_FLOAT_EQ(m->distance(), 13.0f);
  EXPECT_EQ(m->delta(), glm::vec3(3, 4, 12));
  EXPECT_FALSE(s.add(hit(2, {1, 1, 1})).has_value());  // a third: a new measurement's first point
  EXPECT_EQ(s.points().size(), 1u);
  v.handle(shiftPress(Key::M));
  EXPECT_TRUE(s.points().empty());
}

// The JSON lines docs/CLI.md documents, field for field.
TEST(ViewerPicking, PickAndMeasurementLines) {
  Scene scene;
  scene.nodes.resize(2);
  scene.nodes[1].name = "wheel \"left\"";
  scene.materials.resize(1);
  scene.materials[0].name = "rubber";
  Pick pick = hit(1, {0.5f, -2, 1e-7f});
  pick.surface->material = 0;
  pick.surface->triangle = 7;
  pick.surface->normal = {0, 1, 0};
  pick.surface->depth = 4.25f;
  EXPECT_EQ(pickJson(scene, pick),
            "{\"pick\":{\"x\":10,\"y\":20,\"node\":1,\"nodeName\":\"wheel \\\"left\\\"\",\"mesh\":0,\"primitive\":0,"
            "\"material\":0,\"materialName\":\"rubber\",\"instance\":null,\"triangle\":7,\"world\":[0.5,-2,1e-07],"
            "\"model\":[0,0,0],\"normal\":[0,1,0],\"modelNormal\":[0,0,0],\"depth\":4.25}}");
  EXPECT_EQ(pickJson(scene, Pick{3, 4, std::nullopt}), "{\"pick\":null,\"x\":3,\"y\":4}");
  EXPECT_EQ(measurementJson(Measurement{{0, 0, 0}, {0.1f, 0, 0}}),
            "{\"measure\":{\"from\":[0,0,0],\"to\":[0.1,0,0],\"distance\":0.1,\"delta\":[0.1,0,0]}}");
}
