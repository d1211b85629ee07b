#include "window/window_host.h"

#include <cstdlib>
#include <iterator>
#include <utility>

#include <GLFW/glfw3.h>

#include "core/error.h"

namespace quatview {
namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

GlFunction glfwProc(const char* name) { return glfwGetProcAddress(name); }

// The viewer's key, button, action and modifier numbers (viewer/input_event.h) are GLFW's, so the
// callbacks pass GLFW's numbers on as they are; these tables prove every one equal.
struct KeyNumber {
  Key key;
  int glfw;
};
constexpr KeyNumber kGlfwKeys[] = {{Key::Space, GLFW_KEY_SPACE},
                                   {Key::Digit1, GLFW_KEY_1},
                                   {Key::Digit3, GLFW_KEY_3},
                                   {Key::Digit7, GLFW_KEY_7},
                                   {Key::Digit9, GLFW_KEY_9},
                                   {Key::LeftBracket, GLFW_KEY_LEFT_BRACKET},
                                   {Key::RightBracket, GLFW_KEY_RIGHT_BRACKET},
                                   {Key::A, GLFW_KEY_A},
                                   {Key::B, GLFW_KEY_B},
                                   {Key::C, GLFW_KEY_C},
                                   {Key::D, GLFW_KEY_D},
                                   {Key::E, GLFW_KEY_E},
                                   {Key::F, GLFW_KEY_F},
                                   {Key::G, GLFW_KEY_G},
                                   {Key::H, GLFW_KEY_H},
                                   {Key::I, GLFW_KEY_I},
                                   {Key::K, GLFW_KEY_K},
                                   {Key::L, GLFW_KEY_L},
                                   {Key::M, GLFW_KEY_M},
                                   {Key::N, GLFW_KEY_N},
                                   {Key::O, GLFW_KEY_O},
                                   {Key::P, GLFW_KEY_P},
                                   {Key::Q, GLFW_KEY_Q},
                                   {Key::R, GLFW_KEY_R},
                                   {Key::S, GLFW_KEY_S},
                                   {Key::T, GLFW_KEY_T},
                                   {Key::V, GLFW_KEY_V},
                                   {Key::W, GLFW_KEY_W},
                                   {Key::X, GLFW_KEY_X},
                                   {Key::Y, GLFW_KEY_Y},
                                   {Key::Z, GLFW_KEY_Z},
                                   {Key::Escape, GLFW_KEY_ESCAPE},
                                   {Key::Backspace, GLFW_KEY_BACKSPACE},
                                   {Key::Right, GLFW_KEY_RIGHT},
                                   {Key::Left, GLFW_KEY_LEFT},
                                   {Key::PageUp, GLFW_KEY_PAGE_UP},
                                   {Key::PageDown, GLFW_KEY_PAGE_DOWN},
                                   {Key::Keypad1, GLFW_KEY_KP_1},
                                   {Key::Keypad3, GLFW_KEY_KP_3},
                                   {Key::Keypad7, GLFW_KEY_KP_7},
                                   {Key::Keypad9, GLFW_KEY_KP_9},
                                   {Key::LeftShift, GLFW_KEY_LEFT_SHIFT},
                                   {Key::RightShift, GLFW_KEY_RIGHT_SHIFT}};
constexpr bool everyKeyIsGlfws() {
  if (std::size(kGlfwKeys) != std::size(kKeys)) return false;
  for (std::size_t i = 0; i < std::size(kKeys); ++i)
    if (kGlfwKeys[i].key != kKeys[i] || static_cast<int>(kGlfwKeys[i].key) != kGlfwKeys[i].glfw) return false;
  return true;
}
static_assert(everyKeyIsGlfws(), "every Key (in kKeys' order) has GLFW's number");
static_assert(static_cast<int>(MouseButton::Left) == GLFW_MOUSE_BUTTON_LEFT &&
                  static_cast<int>(MouseButton::Right) == GLFW_MOUSE_BUTTON_RIGHT &&
                  static_cast<int>(MouseButton::Middle) == GLFW_MOUSE_BUTTON_MIDDLE,
              "mouse buttons");
static_assert(static_cast<int>(ButtonAction::Release) == GLFW_RELEASE &&
                  static_cast<int>(ButtonAction::Press) == GLFW_PRESS &&
                  static_cast<int>(ButtonAction::Repeat) == GLFW_REPEAT,
              "actions");
static_assert(kModShift == GLFW_MOD_SHIFT && kModControl == GLFW_MOD_CONTROL && kModAlt == GLFW_MOD_ALT &&
                  kModSuper == GLFW_MOD_SUPER,
              "modifiers");

}  // namespace

// GLFW calls plain functions; these forward into the host that owns the window.
struct WindowCallbacks {
  static WindowHost& host(GLFWwindow* w) { return *static_cast<WindowHost*>(glfwGetWindowUserPointer(w)); }
  static void push(GLFWwindow* w, InputEvent e) { host(w).pending_.push_back(std::move(e)); }

  static void cursor(GLFWwindow* w, double x, double y) {
    host(w).cursor_ = {x, y};
    host(w).cursorKnown_ = true;
    InputEvent e;
    e.type = InputType::CursorMove;
    e.x = x;
    e.y = y;
    push(w, e);
  }
  static void button(GLFWwindow* w, int button, int action, int mods) {
    InputEvent e;
    e.type = InputType::MouseButton;
    e.button = static_cast<MouseButton>(button);  // GLFW's numbers (the tables above)
    e.action = static_cast<ButtonAction>(action);
    e.mods = mods;
    // Where the press happened matters (the arcball starts there). GLFW does not say; the last
    // cursor event is where the pointer was in event order. Asking X now (glfwGetCursorPos) would
    // give where it is after a quick drag, so that is only the fallback before any motion.
    WindowHost& h = host(w);
    if (h.cursorKnown_) {
      e.x = h.cursor_.x;
      e.y = h.cursor_.y;
    } else {
      glfwGetCursorPos(w, &e.x, &e.y);
    }
    push(w, e);
  }
  static void key(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
    InputEvent e;
    e.type = InputType::Key;
    e.key = static_cast<Key>(key);  // any key's number: the viewer ignores those it does not bind
    e.action = static_cast<ButtonAction>(action);
    e.mods = mods;
    push(w, e);
    if (action != GLFW_RELEASE) host(w).typed_.push_back({0, key, mods});
  }
  static void character(GLFWwindow* w, unsigned codepoint) { host(w).typed_.push_back({codepoint, 0, 0}); }
  static void scroll(GLFWwindow* w, double x, double y) {
    InputEvent e;
    e.type = InputType::Scroll;
    e.x = x;
    e.y = y;
    push(w, e);
  }
  static void resize(GLFWwindow* w, int width, int height) {
    if (width <= 0 || height <= 0) return;  // minimised: nothing to draw into
    InputEvent e;
    e.type = InputType::Resize;
    e.width = width;
    e.height = height;
    push(w, e);
  }
  // Exposed again (restored, uncovered) or iconified/restored: the picture must be drawn again.
  // Not an input event: it changes nothing a recording has to replay.
  static void refresh(GLFWwindow* w) { host(w).refreshNeeded_ = true; }
  static void iconify(GLFWwindow* w, int /*iconified*/) { host(w).refreshNeeded_ = true; }
  // Moved to a monitor of another scale (or the desktop's setting changed): the HUD is drawn again at it.
  static void contentScale(GLFWwindow* w, float /*x*/, float /*y*/) { host(w).refreshNeeded_ = true; }
  static void drop(GLFWwindow* w, int count, const char** paths) {
    InputEvent e;
    e.type = InputType::Drop;
    e.paths.assign(paths, paths + count);
    push(w, e);
  }
};

WindowHost::WindowHost(int width, int height, const std::string& title, bool vsync) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  const std::string advice =
      "; render offscreen with `quatview render MODEL -o OUT.png`, or run the window under a virtual X "
      "server: `xvfb-run -a quatview view MODEL`";
  if ((!display || !*display) && (!wayland || !*wayland))
    throw InputError("", "view", "no display to open a window on (DISPLAY is not set)" + advice);
  if (!glfwInit()) throw InputError("", "view", "cannot open the display: " + lastGlfwError() + advice);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window keeps its size in points
  glfwWindowHint(GLFW_SAMPLES, 0);                   // the renderer antialiases in its own framebuffer
  glfwWindowHint(GLFW_DEPTH_BITS, 0);                // and has its own depth buffer
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string error = lastGlfwError();
    glfwTerminate();
    throw SystemError("cannot create an OpenGL 3.3 core window: " + error);
  }
  glfwSetWindowUserPointer(window_, this);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(vsync ? 1 : 0);
  glfwSetCursorPosCallback(window_, WindowCallbacks::cursor);
  glfwSetMouseButtonCallback(window_, WindowCallbacks::button);
  glfwSetKeyCallback(window_, WindowCallbacks::key);
  glfwSetCharCallback(window_, WindowCallbacks::character);
  glfwSetScrollCallback(window_, WindowCallbacks::scroll);
  glfwSetWindowSizeCallback(window_, WindowCallbacks::resize);
  glfwSetDropCallback(window_, WindowCallbacks::drop);
  glfwSetWindowRefreshCallback(window_, WindowCallbacks::refresh);
  glfwSetWindowIconifyCallback(window_, WindowCallbacks::iconify);
  glfwSetWindowContentScaleCallback(window_, WindowCallbacks::contentScale);
}

WindowHost::~WindowHost() {
  if (waker_.joinable()) {
    {
      const std::lock_guard<std::mutex> lock(wakeMutex_);
      stopWaker_ = true;
    }
    wakeChanged_.notify_all();
    waker_.join();
  }
  glfwDestroyWindow(window_);
  glfwTerminate();
}

GlLoader WindowHost::loader() const { return &glfwProc; }
void WindowHost::waitEvents() { glfwWaitEvents(); }
void WindowHost::waitEvents(double timeoutSeconds) { glfwWaitEventsTimeout(timeoutSeconds); }
void WindowHost::pollEvents() { glfwPollEvents(); }

void WindowHost::wakeAt(std::chrono::steady_clock::time_point at) {
  {
    const std::lock_guard<std::mutex> lock(wakeMutex_);
    if (wakeAt_ == at) return;
    wakeAt_ = at;
  }
  wakeChanged_.notify_all();
  if (waker_.joinable()) return;
  waker_ = std::thread([this] {
    std::unique_lock<std::mutex> lock(wakeMutex_);
    while (!stopWaker_) {
      if (!wakeAt_) {
        wakeChanged_.wait(lock);
      } else if (wakeChanged_.wait_until(lock, *wakeAt_) == std::cv_status::timeout && wakeAt_ &&
                 std::chrono::steady_clock::now() >= *wakeAt_) {
        wakeAt_.reset();
        glfwPostEmptyEvent();  // thread-safe: ends the main thread's glfwWaitEvents
      }
    }
  });
}

std::vector<InputEvent> WindowHost::takeEvents() {
  std::vector<InputEvent> events;
  events.swap(pending_);
  return events;
}

std::vector<TypedKey> WindowHost::takeTyped() {
  std::vector<TypedKey> typed;
  typed.swap(typed_);
  return typed;
}

bool WindowHost::takeRefreshRequest() { return std::exchange(refreshNeeded_, false); }

bool WindowHost::shouldClose() const { return glfwWindowShouldClose(window_); }
void WindowHost::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void WindowHost::swapBuffers() { glfwSwapBuffers(window_); }

glm::ivec2 WindowHost::windowSize() const {
  glm::ivec2 size;
  glfwGetWindowSize(window_, &size.x, &size.y);
  return size;
}

glm::ivec2 WindowHost::framebufferSize() const {
  glm::ivec2 size;
  glfwGetFramebufferSize(window_, &size.x, &size.y);
  return size;
}

bool WindowHost::iconified() const { return glfwGetWindowAttrib(window_, GLFW_ICONIFIED) == GLFW_TRUE; }
float WindowHost::contentScale() const {
  float x = 1, y = 1;
  glfwGetWindowContentScale(window_, &x, &y);
  return x > 0 ? x : 1.0f;
}

void WindowHost::setWindowSize(int width, int height) { glfwSetWindowSize(window_, width, height); }
void WindowHost::setTitle(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }

}  // namespace quatview
