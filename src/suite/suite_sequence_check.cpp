#include "suite/suite_sequence_check.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/number_text.h"
#include "image/png.h"
#include "image/webp_animation.h"
#include "suite/baseline_file.h"
#include "suite/case_check.h"

namespace quatview {
namespace {

using Json = nlohmann::ordered_json;

std::string sizeText(const Image& image) { return std::to_string(image.width) + "x" + std::to_string(image.height); }

// Whether `a` is further from passing than `b` (a similarity is worse lower; an error, higher).
bool worse(const MetricResult& a, const MetricResult& b) {
  return a.metric == Metric::Ssim ? a.value < b.value : a.value > b.value;
}

// A frame's report image name: frames/0003-actual.png.
std::string frameImage(std::size_t k, const char* key) {
  char name[48];
  std::snprintf(name, sizeof name, "%04zu-%s.png", k, key);
  return name;
}

std::string encodeSequence(const RenderSession::Frames& frames) {
  WebpAnimationWriter writer(frames.images.front().width, frames.images.front().height);
  for (std::size_t k = 0; k < frames.images.size(); ++k) writer.add(frames.images[k], frames.durationsMs[k]);
  return writer.finish();
}

}  // namespace

CaseOutcome checkSequence(const SuiteCase& c, std::size_t index, const RenderSession::Frames* frames,
                          const std::string& error, double drawSeconds, const SuiteRunSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  CaseOutcome outcome;
  outcome.index = index;
  const std::string baselineFile = baselinePath(settings.baselines, c);
  const BaselineFile<std::vector<WebpFrame>> baseline =
      readBaselineFile(baselineFile, settings.maxImageBytes, decodeWebpFrames);
  const std::vector<WebpFrame>& expectedFrames = baseline.decoded;
  const bool drawn = frames && !frames->images.empty();
  const std::size_t count = drawn ? frames->images.size() : 0;

  std::vector<std::string> errors, failures;
  if (!error.empty()) errors.push_back(error);
  bool isNew = false, baselineFailed = false;
  std::vector<std::optional<MetricResult>> results(count);  // each frame's comparison, when it was compared
  if (drawn) {
    if (!baseline.exists) {
      isNew = true;
    } else if (!baseline.error.empty()) {
      errors.push_back(baseline.error);
      baselineFailed = true;
    } else if (expectedFrames.size() != count) {
      failures.push_back(std::to_string(count) + " frames, the baseline has " + std::to_string(expectedFrames.size()));
      baselineFailed = true;
    } else if (expectedFrames[0].image.width != frames->images[0].width ||
               expectedFrames[0].image.height != frames->images[0].height) {
      failures.push_back("size " + sizeText(frames->images[0]) + " differs from the baseline's " +
                         sizeText(expectedFrames[0].image));
      baselineFailed = true;
    } else {
      for (std::size_t k = 0; k < count; ++k) {
        const Image& actual = frames->images[k];
        const Image& expected = expectedFrames[k].image;
        results[k] =
            actual.rgba == expected.rgba ? identicalResult(actual, c.metric) : measure(actual, expected, c.metric);
      }
    }
  }
  // The frame a reader looks at first: the first that fails, else the worst.
  std::optional<std::size_t> firstFailed, worst;
  std::size_t failedFrames = 0;
  for (std::size_t k = 0; k < count; ++k) {
    if (!results[k]) continue;
    if (!worst || worse(*results[k], *results[*worst])) worst = k;
    if (results[k]->pass) continue;
    ++failedFrames;
    if (!firstFailed) firstFailed = k;
  }
  const std::optional<std::size_t> shown = firstFailed ? firstFailed : worst;
  if (firstFailed) {
    baselineFailed = true;
    std::string text = "frame " + std::to_string(*firstFailed) + " of " + std::to_string(count) +
                       " differs: " + comparisonText(*results[*firstFailed]) + " (" + std::to_string(failedFrames) +
                       (failedFrames == 1 ? " frame fails" : " frames fail");
    if (*worst != *firstFailed)
      text += "; the worst, frame " + std::to_string(*worst) + ": " + comparisonText(*results[*worst]);
    failures.push_back(text + ")");
  }

  // Every frame compared and the same pixels: the baseline is the sequence already (nothing to encode).
  bool samePixels = worst.has_value() && !firstFailed;
  for (std::size_t k = 0; samePixels && k < count; ++k)
    samePixels = frames->images[k].rgba == expectedFrames[k].image.rgba;
  const SuiteUpdate update = settings.update;
  const bool writeBaseline =
      drawn &&
      ((isNew && update != SuiteUpdate::None) ||
       (baselineFailed && (update == SuiteUpdate::Failed || update == SuiteUpdate::All)) || update == SuiteUpdate::All);
  if (writeBaseline && !samePixels) {
    writeFileAtomically(baselineFile, encodeSequence(*frames));  // the whole sequence or nothing
    const char* why = isNew ? "new" : !baseline.error.empty() ? "unreadable" : baselineFailed ? "failed" : "changed";
    outcome.updated = "updated " + baselineFile + " (" + why + ")";
  }
  const bool mended = writeBaseline && error.empty();
  outcome.failing = !error.empty() || ((isNew || baselineFailed) && !mended);

  Json entry = caseEntry(c, errors, failures, isNew, baselineFile, shown ? Json(results[*shown]->value) : Json(nullptr),
                         c.metric.threshold ? *c.metric.threshold : defaultThreshold(c.metric.metric));
  entry["baseline"] = baselineFile;
  if (!outcome.updated.empty()) entry["updated"] = true;
  entry["frames"] = count;
  entry["frame"] = shown ? Json(*shown) : Json(nullptr);
  entry["failed_frames"] = failedFrames;
  entry["worst_frame"] = worst ? Json(*worst) : Json(nullptr);
  entry["worst_value"] = worst ? Json(results[*worst]->value) : Json(nullptr);
  Json values = Json::array();
  for (const auto& result : results) values.push_back(result ? Json(result->value) : Json(nullptr));
  entry["frame_values"] = values;

  if (!settings.report.empty()) {
    const std::string relative = "cases/" + c.name;
    const std::filesystem::path folder = std::filesystem::path(settings.report) / relative;
    std::error_code ignored;
    std::filesystem::remove_all(folder / "frames", ignored);  // an earlier run's frames
    std::filesystem::create_directories(folder / "frames");
    Json unused = Json::object();
    for (const char* name : {"expected.png", "actual.png", "diff.png"}) reportImage(folder, name, nullptr, unused, "");
    // Every frame's images; the case's own are the shown frame's (the page opens on it).
    const bool expected = baseline.exists && baseline.error.empty();
    const std::size_t total = std::max(count, expected ? expectedFrames.size() : 0);
    Json frameImages = Json::array();
    for (std::size_t k = 0; k < total; ++k) {
      Json images = Json::object();
      const auto write = [&](const char* key, const std::string& bytes) {
        const std::string name = frameImage(k, key);
        writeFileAtomically((folder / "frames" / name).string(), bytes);
        images[key] = relative + "/frames/" + name;
      };
      if (expected && k < expectedFrames.size()) write("expected", encodePng(expectedFrames[k].image));
      if (k < count) write("actual", encodePng(frames->images[k]));
      if (k < count && results[k] && results[k]->errorMap.width > 0) write("diff", encodePng(results[k]->errorMap));
      frameImages.push_back(std::move(images));
    }
    entry["images"] = frameImages.empty() ? Json::object() : frameImages[shown ? *shown : 0];
    entry["frame_images"] = frameImages;
  }
  entry["seconds"] = drawSeconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.entry = entry.dump();
  return outcome;
}

}  // namespace quatview
