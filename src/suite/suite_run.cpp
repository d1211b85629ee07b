#include "suite/suite_run.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <utility>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/number_text.h"
#include "core/rotation.h"
#include "image/image_sink.h"
#include "image/png.h"
#include "suite/baseline_file.h"
#include "suite/case_check.h"
#include "suite/suite_sequence_check.h"
#include "verify/pixel_orientation.h"

namespace quatview {
namespace {

using Json = nlohmann::ordered_json;

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// A PNG baseline's pixels.
Image decodePngBaseline(const std::string& bytes, std::uint64_t maxBytes) {
  Image image;
  decodePngRgba8(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), maxBytes, image.width,
                 image.height, image.rgba);
  return image;
}

}  // namespace

SuiteRunner::SuiteRunner(const Suite& suite, SuiteRunSettings settings)
    : suite_(suite), settings_(std::move(settings)), checks_(2, [this](Drawn& drawn) { return checkOrError(drawn); }) {}

void SuiteRunner::run(std::size_t index) {
  const auto start = std::chrono::steady_clock::now();
  const SuiteCase& c = suite_.cases[index];
  Drawn drawn{index, std::nullopt, std::nullopt, std::nullopt, "", 0};
  try {
    if (c.render.sequence())
      drawn.frames = session_.renderFrames(c.render, settings_.maxImageBytes);
    else
      drawn.image = session_.renderImage(c.render);
    if (c.verifyDegrees) drawn.measured = session_.measure(c.render);
  } catch (const InputError& e) {
    drawn.error = oneLine(e.what());
  } catch (const SystemError& e) {
    if (!session_.started()) throw;  // no OpenGL: no case can draw
    drawn.error = oneLine(e.what());
  }
  drawn.seconds = secondsSince(start);
  checks_.push(std::move(drawn));
}

std::vector<CaseOutcome> SuiteRunner::take(bool all) { return checks_.take(all); }

CaseOutcome SuiteRunner::checkOrError(Drawn& drawn) const {
  try {
    return check(drawn);
  } catch (const std::exception& e) {  // a report image that cannot be written: the case's error
    CaseOutcome outcome;
    outcome.index = drawn.index;
    outcome.failing = true;
    outcome.entry = Json{
        {"name", suite_.cases[drawn.index].name},
        {"verdict", "error"},
        {"message", oneLine(e.what())},
        {"seconds",
         drawn.seconds}}.dump();
    return outcome;
  }
}

CaseOutcome SuiteRunner::check(Drawn& drawn) const {
  const auto start = std::chrono::steady_clock::now();
  const SuiteCase& c = suite_.cases[drawn.index];
  if (c.render.sequence())
    return checkSequence(c, drawn.index, drawn.frames ? &*drawn.frames : nullptr, drawn.error, drawn.seconds,
                         settings_);
  CaseOutcome outcome;
  outcome.index = drawn.index;
  const std::string baselineFile = baselinePath(settings_.baselines, c);
  Json verify;  // only when the case asks

  // What each check found: the verdict is the worst of them (error, fail, new, pass).
  std::vector<std::string> errors, failures;
  bool isNew = false, verifyFailed = false;
  if (!drawn.error.empty()) errors.push_back(drawn.error);

  if (drawn.measured) {
    const RenderSession::Measured& m = *drawn.measured;
    verify = {{"requested_deg", *c.verifyDegrees}};
    try {
      const PixelOrientation found = orientationFromPixels(m.coordinates, m.depth, m.camera);
      const double error =
          glm::degrees(static_cast<double>(angleBetween(glm::quat(found.rotation), c.render.view.orientation)));
      verify["measured_error_deg"] = error;
      verifyFailed = error > *c.verifyDegrees;
      if (verifyFailed)
        failures.push_back("orientation read back " + numberText(error) + " deg off (allowed " +
                           numberText(*c.verifyDegrees) + ")");
    } catch (const std::invalid_argument& e) {
      verifyFailed = true;
      failures.push_back(std::string("orientation not measurable: ") + e.what());
    }
  }

  const BaselineFile<Image> baseline = readBaselineFile(baselineFile, settings_.maxImageBytes, decodePngBaseline);
  const Image& expectedImage = baseline.decoded;
  std::optional<MetricResult> compared;
  bool baselineFailed = false;  // the image, not the orientation
  if (drawn.image) {
    if (!baseline.exists) {
      isNew = true;
    } else if (!baseline.error.empty()) {
      errors.push_back(baseline.error);
      baselineFailed = true;
    } else if (expectedImage.width != drawn.image->width || expectedImage.height != drawn.image->height) {
      failures.push_back("size " + std::to_string(drawn.image->width) + "x" + std::to_string(drawn.image->height) +
                         " differs from the baseline's " + std::to_string(expectedImage.width) + "x" +
                         std::to_string(expectedImage.height));
      baselineFailed = true;
    } else if (drawn.image->rgba == expectedImage.rgba) {
      compared = identicalResult(*drawn.image, c.metric);
    } else {
      compared = measure(*drawn.image, expectedImage, c.metric);
      if (!compared->pass) {
        failures.push_back(comparisonText(*compared));
        baselineFailed = true;
      }
    }
  }

  std::string actualBytes;
  const bool report = !settings_.report.empty();
  const SuiteUpdate update = settings_.update;
  const bool writeBaseline =
      drawn.image &&
      ((isNew && update != SuiteUpdate::None) ||
       (baselineFailed && (update == SuiteUpdate::Failed || update == SuiteUpdate::All)) || update == SuiteUpdate::All);
  // The same pixels: the baseline's PNG is the actual image already (no encoding for a passing case).
  const bool samePixels = baseline.exists && baseline.error.empty() && drawn.image &&
                          drawn.image->rgba == expectedImage.rgba && expectedImage.width == drawn.image->width;
  if (drawn.image && (report || writeBaseline)) actualBytes = samePixels ? baseline.bytes : encodePng(*drawn.image);
  if (writeBaseline && !(baseline.exists && baseline.error.empty() && baseline.bytes == actualBytes)) {
    writeFileAtomically(baselineFile, actualBytes);
    const char* why = isNew ? "new" : !baseline.error.empty() ? "unreadable" : baselineFailed ? "failed" : "changed";
    outcome.updated = "updated " + baselineFile + " (" + why + ")";
  }
  // The baseline written mends what only the baseline was wrong about (new, failed, unreadable).
  const bool mended = writeBaseline && drawn.error.empty();
  outcome.failing = !drawn.error.empty() || verifyFailed || ((isNew || baselineFailed) && !mended);

  const double threshold = compared             ? compared->threshold
                           : c.metric.threshold ? *c.metric.threshold
                                                : defaultThreshold(c.metric.metric);
  Json entry =
      caseEntry(c, errors, failures, isNew, baselineFile, compared ? Json(compared->value) : Json(nullptr), threshold);
  if (!verify.is_null()) entry["verify"] = verify;
  entry["baseline"] = baselineFile;
  if (!outcome.updated.empty()) entry["updated"] = true;

  if (report) {
    const std::string relative = "cases/" + c.name;
    const std::filesystem::path folder = std::filesystem::path(settings_.report) / relative;
    std::filesystem::create_directories(folder);
    Json images = Json::object();
    const bool expected = baseline.exists && baseline.error.empty();
    reportImage(folder, "expected.png", expected ? &baseline.bytes : nullptr, images, relative);
    reportImage(folder, "actual.png", drawn.image ? &actualBytes : nullptr, images, relative);
    const std::string diffBytes = compared && compared->errorMap.width > 0 ? encodePng(compared->errorMap) : "";
    reportImage(folder, "diff.png", diffBytes.empty() ? nullptr : &diffBytes, images, relative);
    entry["images"] = images;
  }
  entry["seconds"] = drawn.seconds + secondsSince(start);
  outcome.entry = entry.dump();
  return outcome;
}

}  // namespace quatview
