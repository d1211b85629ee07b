#pragma once
// Where `view`'s loop gets its events: the window (live input) or a recording (a replay). The loop is
// the same for both; only a source knows whether to wait, when the pointer stopped, and when a replay
// is over.
#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

#include "viewer/input_event.h"
#include "viewer/viewer.h"
#include "window/window_host.h"

namespace quatview {

// While the pointer moves the view, the window draws drafts; the full frame follows once no input has
// come for this long after a draft (window/view_session.h).
inline constexpr auto kSettleDelay = std::chrono::milliseconds(50);

// What the window shows, which tells an event source whether (and how long) to wait for input.
enum class Shown {
  Current,  // the picture is up to date: wait for input
  Stale,    // a frame is due (a change, a refresh, an animation): gather input without waiting
  Draft,    // a draft (the pointer was moving the view): the full frame is due once the pointer stops
};

class EventSource {
 public:
  virtual ~EventSource() = default;
  // The events to handle before the next frame; none after a draft means the pointer stopped.
  virtual std::vector<InputEvent> next(Shown shown) = 0;
  // Live input: the HUD may take the mouse and keyboard, and any event redraws (the HUD reacts to hover).
  virtual bool live() const = 0;
  // A replay whose last event has been handed out.
  virtual bool ended() const { return false; }
  // An idle wait ends by `at` (a notice's end), if given.
  virtual void wakeAt(std::optional<std::chrono::steady_clock::time_point> /*at*/) {}
};

class LiveInput : public EventSource {
 public:
  // `watching`: idle waits end after FileWatch::kWatchInterval, for --watch to look at the file.
  LiveInput(WindowHost& window, const ViewerController& viewer, bool watching)
      : window_(window), viewer_(viewer), watching_(watching) {}
  std::vector<InputEvent> next(Shown shown) override;
  bool live() const override { return true; }
  void wakeAt(std::optional<std::chrono::steady_clock::time_point> at) override { wakeAt_ = at; }

 private:
  WindowHost& window_;
  const ViewerController& viewer_;
  bool watching_;
  std::optional<std::chrono::steady_clock::time_point> lastFrameStart_;
  std::optional<std::chrono::steady_clock::time_point> wakeAt_;
};

// Recorded input replaces live input: each call hands out the events of the next recorded frame that
// has any (frames in which nothing happened would draw the same picture again, so they are skipped: a
// replay takes time in proportion to its events, whatever its frame numbers). After a draft, a frame
// without events is not skipped: there the session drew the full frame, and so does the replay.
class ReplayInput : public EventSource {
 public:
  ReplayInput(WindowHost& window, const InputRecording& recording) : window_(window), recording_(recording) {}
  std::vector<InputEvent> next(Shown shown) override;
  bool live() const override { return false; }
  bool ended() const override { return next_ == recording_.events.size(); }

 private:
  WindowHost& window_;
  const InputRecording& recording_;
  std::size_t next_ = 0;
  std::uint64_t lastFrame_ = 0;  // of the events handed out last
};

}  // namespace quatview
