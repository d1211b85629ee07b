#pragma once
// The results document of `quatview test` (commands/suite_report.h describes it) read back and checked:
// what the report page, JUnit and --merge take from it.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace quatview {

// A case's verdict: its name in the document, the order of the report page (failures first), and
// what JUnit makes of it.
enum class Verdict { Fail, Error, New, Pass };
struct VerdictInfo {
  Verdict verdict;
  const char* name;        // "fail"
  const char* label;       // on the report page
  const char* junitTag;    // the element in a <testcase>, or nullptr for a pass
  const char* summaryKey;  // its count in the document's "summary"
};
inline constexpr std::array<VerdictInfo, 4> kVerdictInfo{{
    {Verdict::Fail, "fail", "failed", "failure", "failed"},
    {Verdict::Error, "error", "error", "error", "errors"},
    {Verdict::New, "new", "new", "failure", "new"},
    {Verdict::Pass, "pass", "passed", nullptr, "passed"},
}};
const VerdictInfo& verdictInfo(Verdict verdict);

// The image keys of a case, in the order the page shows them.
inline constexpr std::array<const char*, 3> kCaseImageKeys{"expected", "actual", "diff"};

struct CaseImage {
  std::string key;   // one of kCaseImageKeys
  std::string path;  // as the document gives it
};

struct CaseResult {
  std::string name, model, metric, message;
  Verdict verdict = Verdict::Pass;
  std::optional<double> value, threshold;
  double seconds = 0;
  std::vector<CaseImage> images;  // in kCaseImageKeys order, the absent ones left out
  std::string verify;             // the "verify" object as compact JSON, or ""
  // A sequence case's (frames > 0): the frame the value and images are of (the first failing, else the
  // worst), the worst frame and its value, how many failed, each frame's value (null where it was not
  // compared) and images (with a report; one per frame of the sequence or of its baseline, the longer).
  std::size_t frames = 0, failedFrames = 0;
  std::optional<std::size_t> frame, worstFrame;
  std::optional<double> worstValue;
  std::vector<std::optional<double>> frameValues;
  std::vector<std::vector<CaseImage>> frameImages;
  const CaseImage* image(std::string_view key) const;
};

struct SuiteResults {
  std::string suite;
  int shardIndex = 1, shardTotal = 1;
  std::vector<CaseResult> cases;  // in the document's order
  double seconds = 0;             // summary.seconds
};

// How strictly image paths are checked: a document read from a file has only relative paths inside
// its folder; a merged document (mergeSuiteResults) has absolute ones.
enum class ImagePaths { RelativeOnly, AbsoluteToo };

// Reads and checks `results`. Throws InputError(source, JSON pointer, reason) for a document that is
// not a results document: "quatview_test" not 1, a missing or mistyped field, an unknown verdict, a case
// name that is not file-name safe (empty, ".", "..", holding '/' or NUL), an image path that is absolute
// (unless allowed) or climbs out with "..", a sequence's frame index out of its frames.
SuiteResults readSuiteResults(const nlohmann::json& results, const std::string& source,
                              ImagePaths paths = ImagePaths::AbsoluteToo);

// The summary object of `cases`: counts per verdict, and `seconds`.
nlohmann::json suiteSummary(const std::vector<CaseResult>& cases, double seconds);

}  // namespace quatview
