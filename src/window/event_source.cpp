#include "window/event_source.h"

#include <algorithm>

#include "viewer/file_watch.h"

namespace quatview {

std::vector<InputEvent> LiveInput::next(Shown shown) {
  if (wakeAt_) window_.wakeAt(*wakeAt_);  // a notice's end wakes an idle wait
  if ((window_.iconified() || shown == Shown::Current) && watching_)
    window_.waitEvents(std::chrono::duration<double>(FileWatch::kWatchInterval).count());
  else if (window_.iconified() || shown == Shown::Current)
    window_.waitEvents();  // idle, or minimised (nothing can be drawn): no CPU until something happens
  else if (shown == Shown::Draft)
    window_.waitEvents(std::chrono::duration<double>(kSettleDelay).count());  // no event: the pointer stopped
  else
    window_.pollEvents();
  std::vector<InputEvent> events = window_.takeEvents();
  const auto now = std::chrono::steady_clock::now();
  if (viewer_.animating() && lastFrameStart_) {
    // The animation's clock, as an event so that recordings replay it exactly. A stall (a dragged
    // window, a breakpoint) does not jump the animation by more than 0.1 s. None before the first
    // frame: it shows the animation's start (so `view --screenshot` is deterministic).
    InputEvent tick;
    tick.type = InputType::Tick;
    tick.seconds = std::min(std::chrono::duration<double>(now - *lastFrameStart_).count(), 0.1);
    events.push_back(tick);
  }
  lastFrameStart_ = now;
  return events;
}

std::vector<InputEvent> ReplayInput::next(Shown shown) {
  window_.pollEvents();
  window_.takeEvents();  // live input is ignored while the replay runs (closing the window still works)
  std::vector<InputEvent> events;
  const std::vector<InputEvent>& all = recording_.events;
  if (shown == Shown::Draft && (ended() || all[next_].frame > lastFrame_ + 1)) return events;
  if (next_ < all.size()) {
    lastFrame_ = all[next_].frame;
    while (next_ < all.size() && all[next_].frame == lastFrame_) {
      const InputEvent& e = all[next_++];
      if (e.type == InputType::Resize) window_.setWindowSize(e.width, e.height);
      events.push_back(e);
    }
  }
  return events;
}

}  // namespace quatview
