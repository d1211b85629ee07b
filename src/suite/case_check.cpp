#include "suite/case_check.h"

#include <limits>

#include "core/files.h"
#include "core/number_text.h"

namespace quatview {

std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  return text;
}

std::string comparisonText(const MetricResult& result) {
  const bool higherIsBetter = result.metric == Metric::Ssim;  // a similarity; the others are errors
  const char* relation = result.pass ? (higherIsBetter ? " >= " : " <= ") : (higherIsBetter ? " < " : " > ");
  return std::string(enumName(kMetricInfo, result.metric)) + " " + numberText(result.value) + relation +
         numberText(result.threshold);
}

MetricResult identicalResult(const Image& image, const MetricOptions& options) {
  MetricResult result;
  result.metric = options.metric;
  result.value = options.metric == Metric::Ssim ? 1.0 : 0.0;
  result.threshold = options.threshold ? *options.threshold : defaultThreshold(options.metric);
  result.pass = true;
  result.pixel.totalPixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  result.pixel.psnr = std::numeric_limits<double>::infinity();
  result.pixel.matches = true;
  result.pixelOptions = options.pixel;
  result.antiAliasing = options.antiAliasing;
  result.maskBackground = options.maskBackground;
  return result;  // no error map: there is no error to show
}

void reportImage(const std::filesystem::path& folder, const std::string& name, const std::string* bytes,
                 nlohmann::ordered_json& images, const std::string& relative) {
  const std::filesystem::path file = folder / name;
  if (!bytes) {
    std::error_code ignored;
    std::filesystem::remove(file, ignored);
    return;
  }
  writeFileAtomically(file.string(), *bytes);
  images[name.substr(0, name.find('.'))] = relative + "/" + name;
}

nlohmann::ordered_json caseEntry(const SuiteCase& c, const std::vector<std::string>& errors,
                                 const std::vector<std::string>& failures, bool isNew, const std::string& baselineFile,
                                 const nlohmann::ordered_json& value, double threshold) {
  std::string message;
  for (const auto* list : {&errors, &failures})
    for (const std::string& m : *list) message += (message.empty() ? "" : "; ") + m;
  if (isNew && errors.empty()) message += (message.empty() ? "" : "; ") + std::string("no baseline ") + baselineFile;
  nlohmann::ordered_json entry;
  entry["name"] = c.name;
  entry["model"] = c.render.model;
  entry["verdict"] = !errors.empty() ? "error" : !failures.empty() ? "fail" : isNew ? "new" : "pass";
  entry["metric"] = enumName(kMetricInfo, c.metric.metric);
  entry["value"] = value;
  entry["threshold"] = threshold;
  entry["message"] = message;
  entry["seconds"] = 0.0;  // set last
  return entry;
}

}  // namespace quatview
