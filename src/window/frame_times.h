#pragma once
// Frame times of the frames `view` drew, for the HUD and --benchmark.
#include <cstddef>
#include <string>
#include <vector>

namespace quatview {

// In milliseconds, and how many of the frames were drafts.
class FrameTimes {
 public:
  void add(double ms, bool draft, std::size_t triangles);
  double recentMean() const;  // over the last 60 frames, for the HUD
  // "frames: 240, mean frame time: 9.860 ms, 99th percentile: 12.000 ms, max: 14.000 ms".
  std::string summary() const;
  // "draft frames: 240 (1/2 size, 1 sample, 11445 of 100000 triangles), mean 9.860 ms": the drafts
  // among all frames (drawn at 1/draftDivisor of the size), and the triangles the last draft and the last
  // full frame drew.
  std::string draftSummary(int draftDivisor) const;

 private:
  std::vector<double> all_, drafts_;
  std::size_t draftTriangles_ = 0, fullTriangles_ = 0;
};

}  // namespace quatview
