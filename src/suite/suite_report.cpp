// writeSuiteReport: the results document as one HTML page (commands/suite_report.h).
#include "suite/suite_report.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/files.h"
#include "core/number_text.h"
#include "suite/markup_text.h"
#include "suite/suite_report_page.h"
#include "suite/suite_results.h"

namespace quatview {
namespace {

std::string fixed(const char* format, double value) {
  char text[64];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

// A metric's value to six significant digits: enough to tell 0.99949 from a threshold of 0.999.
std::string valueText(double value) { return fixed("%.6g", value); }

// The caption under each image, by its key.
std::string imageCaption(const std::string& key, const std::string& metric) {
  if (key == "expected") return "expected (baseline)";
  if (key == "actual") return "actual (rendered)";
  return "diff (" + (metric.empty() ? std::string("the metric") : markupEscaped(metric)) + " error map)";
}

std::string imageTag(const CaseImage& image, const std::string& name, const char* extraClass = nullptr) {
  std::string tag = "<img src=\"" + markupEscaped(urlPathEscaped(image.path)) + "\" alt=\"" + image.key + " image of " +
                    markupEscaped(name) + "\" data-image=\"" + image.key + "\"";
  if (extraClass) tag += std::string(" class=\"") + extraClass + "\"";
  return tag + ">";
}

// A sequence case's frame bar: which frame is shown, the first failing and the worst, buttons to step
// through the frames (the script swaps the images from the section's data-frames).
std::string frameBar(const CaseResult& c) {
  const std::string shown = c.frame ? std::to_string(*c.frame) : "0";
  std::string html = "<p class=\"frames\">frame <b class=\"frame-index\">" + shown + "</b> of " +
                     std::to_string(c.frames) + " <span class=\"frame-value\"></span>";
  if (c.failedFrames) html += " &middot; " + std::to_string(c.failedFrames) + " failing";
  if (c.worstFrame && c.worstValue)
    html += " &middot; worst frame " + std::to_string(*c.worstFrame) + " (" + valueText(*c.worstValue) + ")";
  if (c.frameImages.size() > 1)
    html +=
        " <button type=\"button\" data-step=\"-1\">&#9664; previous frame</button>"
        "<button type=\"button\" data-step=\"1\">next frame &#9654;</button>";
  return html + "</p>\n";
}

// What the script steps through: each frame's image URLs by key, and its value.
std::string framesData(const CaseResult& c) {
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t k = 0; k < c.frameImages.size(); ++k) {
    nlohmann::json frame = {{"images", nlohmann::json::object()}};
    for (const CaseImage& image : c.frameImages[k]) frame["images"][image.key] = urlPathEscaped(image.path);
    if (k < c.frameValues.size() && c.frameValues[k]) frame["value"] = valueText(*c.frameValues[k]);
    frames.push_back(std::move(frame));
  }
  return markupEscaped(frames.dump());
}

std::string caseSection(const CaseResult& c) {
  const VerdictInfo& info = verdictInfo(c.verdict);
  const std::string name = markupEscaped(c.name);
  std::string html = "<section class=\"case\" id=\"case-" + name + "\" data-verdict=\"" + info.name +
                     "\" data-view=\"side\" tabindex=\"-1\" aria-label=\"" + info.label + ": " + name + "\"";
  if (!c.frameImages.empty())
    html += " data-frames=\"" + framesData(c) + "\" data-frame=\"" + std::to_string(c.frame.value_or(0)) + "\"";
  html += ">\n";
  html += "<h2><span class=\"badge " + std::string(info.name) + "\">" + info.label + "</span> <code>" + name +
          "</code></h2>\n";
  html += "<p class=\"facts\">";
  if (!c.model.empty()) html += "model <code>" + markupEscaped(c.model) + "</code> &middot; ";
  if (!c.metric.empty()) {
    html += markupEscaped(c.metric);
    if (c.value) html += " <b class=\"value\">" + valueText(*c.value) + "</b>";
    if (c.threshold) html += " (threshold <span class=\"threshold\">" + numberText(*c.threshold) + "</span>)";
    html += " &middot; ";
  }
  html += fixed("%.2f", c.seconds) + " s</p>\n";
  if (!c.message.empty()) html += "<p class=\"message\">" + markupEscaped(c.message) + "</p>\n";
  if (c.frames) html += frameBar(c);
  if (!c.verify.empty()) html += "<p class=\"facts\">verify <code>" + markupEscaped(c.verify) + "</code></p>\n";
  if (c.images.empty()) return html + "</section>\n";
  const CaseImage* expected = c.image("expected");
  const CaseImage* actual = c.image("actual");
  const bool both = expected && actual;
  if (both)
    html += "<div class=\"viewbar\" role=\"group\" aria-label=\"View of " + name +
            "\">"
            "<button type=\"button\" data-view=\"side\" aria-pressed=\"true\">Side by side</button>"
            "<button type=\"button\" data-view=\"slider\" aria-pressed=\"false\">Slider</button>"
            "<button type=\"button\" data-view=\"flicker\" aria-pressed=\"false\">Flicker</button></div>\n";
  if (!expected && c.verdict == Verdict::New) html += "<p class=\"facts\">No baseline yet: the rendered image.</p>\n";
  html += "<div class=\"view side\">\n";
  for (const CaseImage& image : c.images)
    html += "<figure><a href=\"" + markupEscaped(urlPathEscaped(image.path)) + "\">" + imageTag(image, c.name) +
            "</a><figcaption>" + imageCaption(image.key, c.metric) + "</figcaption></figure>\n";
  html += "</div>\n";
  if (!both) return html + "</section>\n";
  html += "<div class=\"view slider\" hidden>\n<div class=\"stage\" style=\"--split: 50%\">" +
          imageTag(*expected, c.name) + imageTag(*actual, c.name, "over") + "<div class=\"line\"></div></div>\n";
  html += "<label>actual &#9664; <input type=\"range\" min=\"0\" max=\"100\" value=\"50\" aria-label=\"Split of " +
          name + ": actual left, expected right\"> &#9654; expected</label>\n</div>\n";
  html += "<div class=\"view flicker\" hidden>\n<div class=\"stage\">" + imageTag(*expected, c.name) +
          imageTag(*actual, c.name, "over") + "</div>\n";
  html +=
      "<p>showing <b class=\"showing\">actual</b> <button type=\"button\" "
      "aria-pressed=\"false\">Pause</button></p>\n</div>\n";
  return html + "</section>\n";
}

}  // namespace

void writeSuiteReport(const nlohmann::json& results, const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw SystemError(dir.string() + ": cannot create: " + error.message());
  const SuiteResults suite = readSuiteResults(copySuiteImages(results, dir), "results");
  std::vector<const CaseResult*> cases;
  for (const CaseResult& c : suite.cases) cases.push_back(&c);
  // Failures first, then errors, new and passes (kVerdictInfo's order); by name within each.
  std::stable_sort(cases.begin(), cases.end(), [](const CaseResult* a, const CaseResult* b) {
    return a->verdict != b->verdict ? a->verdict < b->verdict : a->name < b->name;
  });
  const nlohmann::json summary = suiteSummary(suite.cases, suite.seconds);
  const std::string suiteName = markupEscaped(suite.suite);
  const auto count = [&](const char* key) { return std::to_string(summary[key].get<std::size_t>()); };
  const bool green = summary["passed"] == summary["cases"];
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  html += "<title>" + std::string(green ? "passed" : "FAILED") + ": quatview test " + suiteName + "</title>\n";
  html += "<style>" + std::string(kSuiteReportStyle) + "</style>\n</head>\n<body>\n<header>\n";
  html += "<h1>quatview test <code>" + suiteName + "</code></h1>\n<p class=\"summary\">";
  for (const VerdictInfo& info : kVerdictInfo) {
    html += "<span class=\"badge " + std::string(info.name) + "\">" + count(info.summaryKey) + " " + info.label +
            "</span> ";
  }
  html += "&middot; " + count("cases") + " cases &middot; " + fixed("%.2f", suite.seconds) + " s";
  if (suite.shardTotal > 1)
    html += " &middot; shard " + std::to_string(suite.shardIndex) + "/" + std::to_string(suite.shardTotal);
  html += "</p>\n<nav aria-label=\"Cases\"><ol>\n";
  for (const CaseResult* c : cases) {
    const std::string name = markupEscaped(c->name);
    html += "<li><a class=\"" + std::string(verdictInfo(c->verdict).name) + "\" href=\"#case-" +
            markupEscaped(urlPathEscaped(c->name)) + "\">" + name + "</a></li>\n";
  }
  html += "</ol></nav>\n<p class=\"keys\" id=\"keys\"></p>\n</header>\n<main>\n";
  for (const CaseResult* c : cases) html += caseSection(*c);
  html += "</main>\n<script>" + std::string(kSuiteReportScript) + "</script>\n</body>\n</html>\n";
  writeFileAtomically((dir / "index.html").string(), html);
}

}  // namespace quatview
