#pragma once
// Frame times of the frames `view` drew, for the HUD and --benchmark.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace quatview {

// In milliseconds, and how many of the frames were drafts.
class FrameTimes {
 public:
  // keepEach: every frame's time for summary() and draftSummary() (--benchmark); without it a long
  // session keeps only the last ones, so its memory does not grow with the frames drawn.
  explicit FrameTimes(bool keepEach) : keepEach_(keepEach) {}
  // A frame of `ms` (the whole frame, as --benchmark counts it), of which `selfCheckMs` went to the HUD's
  // self-check (its own measuring pass, no part of drawing the picture).
  void add(double ms, bool draft, std::size_t triangles, double selfCheckMs = 0);
  // The HUD's line, the last full frame's time and the last draft's apart, each with its rate:
  // "frame 36.2 ms (28 fps)   draft 8.1 ms (123 fps)". Before any full frame has ended (the first
  // frame), the frame being drawn's time so far, `drawingMs` (its picture, drawn and finished).
  std::string hudLine(double drawingMs) const;
  bool hasFullFrame() const { return lastFull_.has_value(); }
  // "frames: 240, mean frame time: 9.860 ms, 99th percentile: 12.000 ms, max: 14.000 ms".
  std::string summary() const;
  // "draft frames: 240 (1/2 size, 1 sample, 11445 of 100000 triangles), mean 9.860 ms": the drafts
  // among all frames (drawn at 1/draftDivisor of the size), and the triangles the last draft and the last
  // full frame drew.
  std::string draftSummary(int draftDivisor) const;

 private:
  bool keepEach_;
  std::vector<double> all_, drafts_;
  std::optional<double> lastFull_, lastDraft_;  // without the self-check
  std::size_t draftTriangles_ = 0, fullTriangles_ = 0;
};

}  // namespace quatview
