#pragma once
// Input events as the viewer sees them, whether they come live from the window or from a recording.
// Key and button numbers are GLFW's (stable across GLFW versions), so recordings stay readable.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace quatview {

// Tick is not from a device: the time that passed before a frame while an animation plays, recorded
// so that a replay of a playing animation is exact. Control is not from a device either: a HUD control
// that was used (a slider, a list), recorded so that a replay changes the picture as the click did.
enum class InputType { CursorMove, MouseButton, Key, Scroll, Resize, Drop, Tick, Control };

struct InputEvent {
  std::uint64_t frame = 0;  // the frame before which the event was handled
  InputType type = InputType::CursorMove;
  double x = 0, y = 0;             // CursorMove: window coordinates (y down); Scroll: offsets
  int button = 0;                  // MouseButton: GLFW_MOUSE_BUTTON_*
  int key = 0;                     // Key: GLFW_KEY_*
  int action = 0;                  // MouseButton/Key: GLFW_PRESS (1), GLFW_RELEASE (0), GLFW_REPEAT (2)
  int mods = 0;                    // MouseButton/Key: GLFW_MOD_* bits
  int width = 0, height = 0;       // Resize: window size in screen coordinates
  std::vector<std::string> paths;  // Drop
  double seconds = 0;              // Tick: time since the previous frame
  int control = 0;                 // Control: which one (viewer/viewer.h: ViewerControl)
  std::array<double, 4> values{};  // Control: its value (how many: viewer/viewer.h: controlArity)
};

// A recorded session: the window size it started with and its events in order.
struct InputRecording {
  int width = 0, height = 0;
  std::vector<InputEvent> events;
};

}  // namespace quatview
