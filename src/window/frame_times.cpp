#include "window/frame_times.h"

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace quatview {
namespace {

double mean(const std::vector<double>& ms) {
  return ms.empty() ? 0 : std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
}

}  // namespace

void FrameTimes::add(double ms, bool draft, std::size_t triangles, double selfCheckMs) {
  if (keepEach_) all_.push_back(ms);
  if (draft) {
    if (keepEach_) drafts_.push_back(ms);
    draftTriangles_ = triangles;
    lastDraft_ = ms - selfCheckMs;
  } else {
    fullTriangles_ = triangles;
    lastFull_ = ms - selfCheckMs;
  }
}

std::string FrameTimes::hudLine(double drawingMs) const {
  const auto part = [](const char* name, double ms) {
    char text[64];
    std::snprintf(text, sizeof text, "%s %.1f ms (%.0f fps)", name, ms, 1000.0 / std::max(ms, 1e-3));
    return std::string(text);
  };
  std::string line = part("frame", lastFull_ ? *lastFull_ : drawingMs);
  if (lastDraft_) line += "   " + part("draft", *lastDraft_);
  return line;
}

std::string FrameTimes::summary() const {
  if (all_.empty()) return "frames: 0";
  std::vector<double> sorted = all_;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t p99 =
      std::min(sorted.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(sorted.size())));
  char text[160];
  std::snprintf(text, sizeof text, "frames: %zu, mean frame time: %.3f ms, 99th percentile: %.3f ms, max: %.3f ms",
                sorted.size(), mean(sorted), sorted[p99], sorted.back());
  return text;
}

std::string FrameTimes::draftSummary(int draftDivisor) const {
  char text[200];
  std::snprintf(text, sizeof text, "draft frames: %zu (1/%d size, 1 sample, %zu of %zu triangles), mean %.3f ms",
                drafts_.size(), draftDivisor, draftTriangles_, fullTriangles_, mean(drafts_));
  return text;
}

}  // namespace quatview
