#pragma once
// What `quatview test` hands people and CI from its results document (the DIR/results.json the runner
// writes, docs/CI.md): the report page, JUnit XML, and the shards' documents joined into one.
//
// The results document: {"quatview_test": 1, "suite": "suite.json", "shard": {"index": K, "total": N},
// "cases": [{"name", "model", "verdict": "pass|fail|new|error", "metric", "value", "threshold",
// "message" (one line, empty on pass), "seconds", "verify" (optional), "images": {"expected", "actual",
// "diff"} (each optional: a missing image is an absent key), and for a sequence case "frames", "frame",
// "failed_frames", "worst_frame", "worst_value", "frame_values" and "frame_images" (suite_results.h,
// CaseResult)}], "summary": {"cases", "passed", "failed", "new", "errors", "seconds"}}. Image paths are
// relative to the document's folder.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

namespace quatview {

// The report page: DIR/index.html, one self-contained file (its CSS, script and data inline, so it works
// opened from the file system with no server and no network), linking the images by their relative
// paths. A case's image given by an absolute path (a merged document's, mergeSuiteResults) is first
// copied into DIR as copySuiteImages does. Written through AtomicFile; throws SystemError when it cannot be.
void writeSuiteReport(const nlohmann::json& results, const std::filesystem::path& dir);

// JUnit XML for GitHub (dorny/test-reporter, mikepenz/action-junit-report), GitLab (artifacts:reports:junit)
// and Jenkins: one testsuite (the suite's name), one testcase per case (classname the suite, name the
// case, time), <failure> for "fail" and "new", <error> for "error" (its body every fact of the case: a
// sequence's frames, the frame shown and the worst); every string XML-escaped. Written
// through AtomicFile.
void writeJunit(const nlohmann::json& results, const std::filesystem::path& file);

// The shards' results documents (each a DIR/results.json) joined: cases sorted by name, the summary
// recomputed (seconds: the shards' added), "merged": the files in the order given. Each image path
// becomes absolute (the shard's folder joined), so writeSuiteReport or copySuiteImages can bring the
// images into the merged report's folder. Throws InputError(file, JSON pointer, reason) for a file that
// is not a results document, and for a case name in two files (naming both) or shards of different
// suites or totals.
nlohmann::json mergeSuiteResults(const std::vector<std::filesystem::path>& resultFiles);

// `results` with every absolutely-named image copied to DIR/cases/NAME/KEY.png (KEY expected, actual,
// diff; a sequence's frames to DIR/cases/NAME/frames/, keeping their file names) and named relative to DIR; relative
// names are kept (they are DIR's already). What --merge does before writing DIR/results.json, so the merged report is
// one folder that can be uploaded alone.
nlohmann::json copySuiteImages(const nlohmann::json& results, const std::filesystem::path& dir);

// What `quatview test --merge INPUT...` writes: each INPUT a shard's report folder (its results.json is
// read) or a results file, merged by mergeSuiteResults; then, for each output given (an empty path is not
// written), the merged report (its images copied in, and REPORT/results.json with paths relative to it),
// the JUnit XML and the merged document (--json: the report's copy when there is a report, else with
// absolute image paths). Every output is checked before anything is read. Returns 0 when every case
// passed, 1 otherwise (kExitOk, kExitDiffer); throws InputError for a bad input.
struct SuiteOutputs {
  std::filesystem::path report, junit, json;
};
int mergeSuiteOutputs(const std::vector<std::filesystem::path>& inputs, const SuiteOutputs& outputs);

}  // namespace quatview
