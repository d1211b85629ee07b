#pragma once
// A desktop window with an OpenGL 3.3 core context (GLFW 3.3). It turns GLFW's callbacks into
// InputEvents and knows nothing about what they mean; the viewer decides that.
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <glm/glm.hpp>

#include "core/gl_loader.h"
#include "viewer/input_event.h"

struct GLFWwindow;

namespace quatview {

// A key press (or repeat) or a typed character, in the order they came, for the HUD's typed fields
// (viewer/orientation_draft.h): kept between frames, where ImGui 1.86 loses a press and release that
// both come before its next frame.
struct TypedKey {
  unsigned codepoint = 0;  // a character, or 0 for a key
  int key = 0;             // GLFW_KEY_*
  int mods = 0;            // GLFW_MOD_*
};

class WindowHost {
 public:
  // Opens a resizable width x height window (screen coordinates) with its context current on this
  // thread. Throws InputError when there is no display (pointing to `quatview render` and xvfb-run),
  // SystemError when GLFW cannot make a 3.3 core context.
  WindowHost(int width, int height, const std::string& title, bool vsync);
  ~WindowHost();
  WindowHost(const WindowHost&) = delete;
  WindowHost& operator=(const WindowHost&) = delete;

  GlLoader loader() const;                 // glfwGetProcAddress
  void waitEvents();                       // sleeps until an event arrives (no CPU while idle)
  void waitEvents(double timeoutSeconds);  // ... or until the timeout passes
  void pollEvents();                       // gathers pending events without waiting
  // A wait for events (waitEvents()) ends by `at`: a thread posts GLFW's empty event then. The main
  // thread itself still waits without a timeout (as idle as it is without it).
  void wakeAt(std::chrono::steady_clock::time_point at);
  std::vector<InputEvent> takeEvents();  // what the callbacks gathered since the last call, in order
  std::vector<TypedKey> takeTyped();     // the key presses and characters since the last call, in order
  bool takeRefreshRequest();             // the window was exposed or restored: draw it again
  bool shouldClose() const;
  void requestClose();
  void swapBuffers();
  glm::ivec2 windowSize() const;       // screen coordinates (cursor positions use these)
  glm::ivec2 framebufferSize() const;  // pixels (larger than windowSize on HiDPI screens)
  bool iconified() const;
  float contentScale() const;  // the monitor's content scale (HiDPI: 2); a change asks for a redraw
  void setWindowSize(int width, int height);
  void setTitle(const std::string& title);
  GLFWwindow* handle() const { return window_; }  // for the HUD's platform backend

 private:
  friend struct WindowCallbacks;
  GLFWwindow* window_ = nullptr;
  std::vector<InputEvent> pending_;
  std::vector<TypedKey> typed_;
  glm::dvec2 cursor_{0.0};  // the last cursor event's position
  bool cursorKnown_ = false;
  bool refreshNeeded_ = false;
  // The waker thread (started by the first wakeAt) and what it waits for.
  std::thread waker_;
  std::mutex wakeMutex_;
  std::condition_variable wakeChanged_;
  std::optional<std::chrono::steady_clock::time_point> wakeAt_;
  bool stopWaker_ = false;
};

}  // namespace quatview
