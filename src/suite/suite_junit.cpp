// writeJunit: the results document as JUnit XML (commands/suite_report.h).
#include <cstdio>
#include <string>

#include "core/files.h"
#include "core/number_text.h"
#include "suite/markup_text.h"
#include "suite/suite_report.h"
#include "suite/suite_results.h"

namespace quatview {
namespace {

std::string secondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", seconds < 0 ? 0.0 : seconds);
  return text;
}

// What a failure or an error says in one line: the runner's message, else the metric's value and
// threshold.
std::string failureMessage(const CaseResult& c) {
  if (!c.message.empty()) return c.message;
  std::string text = c.metric.empty() ? std::string(verdictInfo(c.verdict).label) : c.metric;
  if (c.value) text += " " + numberText(*c.value);
  if (c.threshold) text += ", threshold " + numberText(*c.threshold);
  return text;
}

// The failure's body: every fact of the case a CI page can show under it.
std::string failureDetails(const CaseResult& c) {
  std::string text = "verdict: " + std::string(verdictInfo(c.verdict).name);
  if (!c.model.empty()) text += "\nmodel: " + c.model;
  if (!c.metric.empty()) text += "\nmetric: " + c.metric;
  if (c.value) text += "\nvalue: " + numberText(*c.value);
  if (c.threshold) text += "\nthreshold: " + numberText(*c.threshold);
  if (!c.message.empty()) text += "\nmessage: " + c.message;
  if (!c.verify.empty()) text += "\nverify: " + c.verify;
  if (c.frames) {
    text += "\nframes: " + std::to_string(c.frames);
    if (c.frame) text += "\nframe: " + std::to_string(*c.frame);
    text += "\nfailed frames: " + std::to_string(c.failedFrames);
    if (c.worstFrame) text += "\nworst frame: " + std::to_string(*c.worstFrame);
    if (c.worstValue) text += "\nworst value: " + numberText(*c.worstValue);
  }
  for (const CaseImage& image : c.images) text += "\n" + image.key + ": " + image.path;
  return text;
}

}  // namespace

void writeJunit(const nlohmann::json& results, const std::filesystem::path& file) {
  const SuiteResults suite = readSuiteResults(results, "results");
  std::size_t failures = 0, errors = 0;
  double seconds = 0;
  for (const CaseResult& c : suite.cases) {
    const char* tag = verdictInfo(c.verdict).junitTag;
    if (tag && std::string(tag) == "error")
      ++errors;
    else if (tag)
      ++failures;
    seconds += c.seconds;
  }
  const std::string name = markupEscaped(suite.suite);
  // testsuites/testsuite counts: what Jenkins and GitLab show before they read the cases.
  std::string counts = " tests=\"" + std::to_string(suite.cases.size()) + "\" failures=\"" + std::to_string(failures) +
                       "\" errors=\"" + std::to_string(errors) + "\" skipped=\"0\"";
  std::string xml = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  xml += "<testsuites name=\"quatview test\"" + counts + " time=\"" + secondsText(suite.seconds) + "\">\n";
  xml += "  <testsuite name=\"" + name + "\"" + counts + " time=\"" + secondsText(seconds) + "\">\n";
  for (const CaseResult& c : suite.cases) {
    xml += "    <testcase classname=\"" + name + "\" name=\"" + markupEscaped(c.name) + "\" time=\"" +
           secondsText(c.seconds) + "\"";
    const VerdictInfo& info = verdictInfo(c.verdict);
    if (!info.junitTag) {
      xml += "/>\n";
      continue;
    }
    xml += ">\n      <" + std::string(info.junitTag) + " message=\"" + markupEscaped(failureMessage(c)) + "\" type=\"" +
           info.name + "\">" + markupEscaped(failureDetails(c)) + "</" + info.junitTag + ">\n";
    xml += "    </testcase>\n";
  }
  xml += "  </testsuite>\n</testsuites>\n";
  writeFileAtomically(file.string(), xml);
}

}  // namespace quatview
