#pragma once
// What checking a case against its baseline shares between a single image (suite_run.cpp) and a
// sequence (suite_sequence_check.cpp): the words of a comparison, the result of identical pixels, and
// the report's images of a case, the fields its results entry starts with.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "image/image.h"
#include "image/metrics.h"
#include "suite/suite.h"

namespace quatview {

// An error's text on one line (a model's error may quote a multi-line reason).
std::string oneLine(std::string text);

// The words of a comparison: "ssim 0.9421 < 0.99".
std::string comparisonText(const MetricResult& result);

// The result of every metric for two images of the same pixels, exact without computing anything:
// no pixel differs, SSIM is 1, FLIP 0 (the common case: llvmpipe draws the same input to the same bytes).
MetricResult identicalResult(const Image& image, const MetricOptions& options);

// Writes `bytes` as the report's image FOLDER/NAME and records it in `images` under NAME's stem as
// RELATIVE/NAME; with no bytes, removes an image of an earlier run there.
void reportImage(const std::filesystem::path& folder, const std::string& name, const std::string* bytes,
                 nlohmann::ordered_json& images, const std::string& relative);

// The fields every case's results entry starts with, in this order: name, model, verdict, metric, value,
// threshold, message (the errors, then the failures, then "no baseline FILE" for a new case without
// errors) and seconds (0: the caller sets it last).
nlohmann::ordered_json caseEntry(const SuiteCase& c, const std::vector<std::string>& errors,
                                 const std::vector<std::string>& failures, bool isNew, const std::string& baselineFile,
                                 const nlohmann::ordered_json& value, double threshold);

}  // namespace quatview
