#pragma once
// Input events as the viewer sees them, whether they come live from the window or from a recording.
// Key, button, action and modifier numbers are GLFW's (stable across GLFW versions, as sokol_app's
// sapp_keycode keeps them), so recordings stay readable and the window host passes GLFW's numbers on
// unchanged (window/window_host.cpp proves the values equal); nothing here includes GLFW.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace quatview {

// The keys the viewer binds (viewer/viewer_keys.h), by GLFW's GLFW_KEY_* numbers. An event may carry
// any other key's number (it does nothing).
enum class Key : int {
  Space = 32,
  Digit1 = 49,
  Digit3 = 51,
  Digit7 = 55,
  Digit9 = 57,
  LeftBracket = 91,
  RightBracket = 93,
  A = 65,
  B = 66,
  C = 67,
  D = 68,
  E = 69,
  F = 70,
  G = 71,
  H = 72,
  I = 73,
  K = 75,
  L = 76,
  M = 77,
  N = 78,
  O = 79,
  P = 80,
  Q = 81,
  R = 82,
  S = 83,
  T = 84,
  V = 86,
  W = 87,
  X = 88,
  Y = 89,
  Z = 90,
  Escape = 256,
  Backspace = 259,
  Right = 262,
  Left = 263,
  PageUp = 266,
  PageDown = 267,
  Keypad1 = 321,
  Keypad3 = 323,
  Keypad7 = 327,
  Keypad9 = 329,
  LeftShift = 340,
  RightShift = 344,
};
// Every Key, for the tables that must cover them all (names, the host's GLFW check).
inline constexpr Key kKeys[] = {
    Key::Space,     Key::Digit1,   Key::Digit3,  Key::Digit7,  Key::Digit9,    Key::LeftBracket, Key::RightBracket,
    Key::A,         Key::B,        Key::C,       Key::D,       Key::E,         Key::F,           Key::G,
    Key::H,         Key::I,        Key::K,       Key::L,       Key::M,         Key::N,           Key::O,
    Key::P,         Key::Q,        Key::R,       Key::S,       Key::T,         Key::V,           Key::W,
    Key::X,         Key::Y,        Key::Z,       Key::Escape,  Key::Backspace, Key::Right,       Key::Left,
    Key::PageUp,    Key::PageDown, Key::Keypad1, Key::Keypad3, Key::Keypad7,   Key::Keypad9,     Key::LeftShift,
    Key::RightShift};

// GLFW_MOUSE_BUTTON_*.
enum class MouseButton : int { Left = 0, Right = 1, Middle = 2 };
// GLFW_RELEASE, GLFW_PRESS, GLFW_REPEAT: what happened to a key or a button.
enum class ButtonAction : int { Release = 0, Press = 1, Repeat = 2 };
// GLFW_MOD_* bits of InputEvent::mods.
inline constexpr int kModShift = 0x1, kModControl = 0x2, kModAlt = 0x4, kModSuper = 0x8;

// Tick is not from a device: the time that passed before a frame while an animation plays, recorded
// so that a replay of a playing animation is exact. Control is not from a device either: a HUD control
// that was used (a slider, a list), recorded so that a replay changes the picture as the click did.
enum class InputType { CursorMove, MouseButton, Key, Scroll, Resize, Drop, Tick, Control };

struct InputEvent {
  std::uint64_t frame = 0;  // the frame before which the event was handled
  InputType type = InputType::CursorMove;
  double x = 0, y = 0;                          // CursorMove: window coordinates (y down); Scroll: offsets
  MouseButton button = MouseButton::Left;       // MouseButton
  Key key = Key{0};                             // Key
  ButtonAction action = ButtonAction::Release;  // MouseButton/Key
  int mods = 0;                                 // MouseButton/Key: kMod* bits
  int width = 0, height = 0;                    // Resize: window size in screen coordinates
  std::vector<std::string> paths;               // Drop
  double seconds = 0;                           // Tick: time since the previous frame
  int control = 0;                              // Control: which one (viewer/viewer.h: ViewerControl)
  std::array<double, 4> values{};               // Control: its value (how many: viewer/viewer.h: controlArity)
};

// A recorded session: the window size it started with and its events in order.
struct InputRecording {
  int width = 0, height = 0;
  std::vector<InputEvent> events;
};

}  // namespace quatview
