// mergeSuiteResults and copySuiteImages (commands/suite_report.h): the shards' results joined into one
// document, and a merged document's images brought into one report folder.
#include <algorithm>
#include <cstdint>
#include <map>
#include <set>

#include "core/error.h"
#include "core/files.h"
#include "core/json_input.h"
#include "suite/suite_report.h"
#include "suite/suite_results.h"

namespace quatview {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

inline constexpr std::uint64_t kMaxResultsFileBytes = std::uint64_t{1} << 30;  // 10^6 cases of 1 KB
inline constexpr std::size_t kMaxResultsCases = 1000000;
inline constexpr std::uint64_t kMaxImageFileBytes = std::uint64_t{1} << 30;

// One results file parsed, its cases streamed (parseJson bounds the values of each part, and a big suite's
// cases are many parts) and put back.
json readResultsFile(const fs::path& file) {
  std::vector<json> cases;
  const JsonStream stream{"cases", kMaxResultsCases, "cases",
                          [&](const Json& element, std::size_t) { cases.emplace_back(element); }};
  json document(
      parseJson(readRegularFile(file.string(), kMaxResultsFileBytes, "a results file"), file.string(), &stream));
  if (document.is_object() && document.contains("cases") && document["cases"].is_array())
    document["cases"] = std::move(cases);
  return document;
}

}  // namespace

json mergeSuiteResults(const std::vector<fs::path>& resultFiles) {
  if (resultFiles.empty()) throw InputError("", "--merge", "names no results");
  struct Seen {
    std::string file;
    std::size_t index;
  };
  std::map<std::string, Seen> names;  // case name -> where it was first
  std::map<int, std::string> shards;  // shard index -> its file
  std::vector<json> cases;
  json merged = {{"quatview_test", 1}};
  std::string suiteName;
  int total = 0;
  double seconds = 0;
  json files = json::array();
  for (const fs::path& file : resultFiles) {
    const std::string source = file.string();
    json document = readResultsFile(file);
    const SuiteResults results = readSuiteResults(document, source, ImagePaths::RelativeOnly);
    if (files.empty()) {
      suiteName = results.suite;
      total = results.shardTotal;
    } else if (results.suite != suiteName) {
      throw InputError(source, "/suite",
                       "\"" + results.suite + "\" is another suite than " + resultFiles.front().string() + "'s \"" +
                           suiteName + "\"");
    } else if (results.shardTotal != total) {
      throw InputError(source, "/shard/total",
                       "is " + std::to_string(results.shardTotal) + ", " + resultFiles.front().string() + "'s " +
                           std::to_string(total));
    }
    if (const auto [it, fresh] = shards.emplace(results.shardIndex, source); !fresh)
      throw InputError(source, "/shard/index",
                       "shard " + std::to_string(results.shardIndex) + " is also " + it->second);
    const fs::path folder = fs::absolute(file).parent_path();
    json& documentCases = document["cases"];
    for (std::size_t i = 0; i < documentCases.size(); ++i) {
      const std::string& name = results.cases[i].name;
      const std::string where = "/cases/" + std::to_string(i) + "/name";
      if (const auto [it, fresh] = names.emplace(name, Seen{source, i}); !fresh)
        throw InputError(source, where,
                         "case \"" + name + "\" is also in " + it->second.file + " (/cases/" +
                             std::to_string(it->second.index) + ")");
      json c = std::move(documentCases[i]);
      const auto absolute = [&folder](json& images) {
        for (auto& [key, path] : images.items()) path = (folder / path.get<std::string>()).lexically_normal().string();
      };
      if (c.contains("images")) absolute(c["images"]);
      if (c.contains("frame_images"))
        for (json& images : c["frame_images"]) absolute(images);
      cases.push_back(std::move(c));
    }
    seconds += results.seconds;
    files.push_back(source);
  }
  for (int k = 1; k <= total; ++k)
    if (!shards.count(k))
      throw InputError(
          resultFiles.front().string(), "/shard",
          "shard " + std::to_string(k) + " of " + std::to_string(total) + " is not among the files merged");
  std::sort(cases.begin(), cases.end(), [](const json& a, const json& b) {
    return a["name"].get_ref<const std::string&>() < b["name"].get_ref<const std::string&>();
  });
  merged["suite"] = suiteName;
  merged["shard"] = {{"index", 1}, {"total", 1}};
  merged["merged"] = std::move(files);
  merged["cases"] = std::move(cases);
  merged["summary"] = suiteSummary(readSuiteResults(merged, "merged").cases, seconds);
  return merged;
}

json copySuiteImages(const json& results, const fs::path& dir) {
  const SuiteResults suite = readSuiteResults(results, "results");
  json out = results;
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    const CaseResult& c = suite.cases[i];
    std::map<std::string, std::string> copied;  // source -> its name in DIR: a case's images are a frame's too
    const auto copy = [&](const CaseImage& image, const fs::path& relative) -> std::string {
      const fs::path source(image.path);
      if (!source.is_absolute()) return image.path;
      if (const auto it = copied.find(image.path); it != copied.end()) return it->second;
      const fs::path target = dir / relative;
      if (!sameFile(source.string(), target.string())) {
        std::error_code error;
        fs::create_directories(target.parent_path(), error);
        if (error) throw SystemError(target.parent_path().string() + ": cannot create: " + error.message());
        writeFileAtomically(target.string(), readRegularFile(source.string(), kMaxImageFileBytes, "an image"));
      }
      return copied[image.path] = relative.string();
    };
    for (std::size_t k = 0; k < c.frameImages.size(); ++k)
      for (const CaseImage& image : c.frameImages[k])
        out["cases"][i]["frame_images"][k][image.key] =
            copy(image, fs::path("cases") / c.name / "frames" / fs::path(image.path).filename());
    for (const CaseImage& image : c.images)
      out["cases"][i]["images"][image.key] =
          copy(image, fs::path("cases") / c.name / (image.key + fs::path(image.path).extension().string()));
  }
  return out;
}

int mergeSuiteOutputs(const std::vector<fs::path>& inputs, const SuiteOutputs& outputs) {
  for (const fs::path* output : {&outputs.junit, &outputs.json})
    if (!output->empty()) requireOutputPath(output->string());
  if (!outputs.report.empty()) {
    std::error_code error;
    if (fs::exists(outputs.report, error) && !fs::is_directory(outputs.report, error))
      throw InputError(outputs.report.string(), "", "is not a folder (--report)");
  }
  std::vector<fs::path> files;
  for (const fs::path& input : inputs) {
    std::error_code error;
    files.push_back(fs::is_directory(input, error) ? input / "results.json" : input);
  }
  json merged = mergeSuiteResults(files);
  if (!outputs.report.empty()) {
    merged = copySuiteImages(merged, outputs.report);
    writeSuiteReport(merged, outputs.report);
    writeFileAtomically((outputs.report / "results.json").string(), merged.dump(1) + "\n");
  }
  if (!outputs.junit.empty()) writeJunit(merged, outputs.junit);
  if (!outputs.json.empty()) writeFileAtomically(outputs.json.string(), merged.dump(1) + "\n");
  const json& summary = merged["summary"];
  return summary["passed"] == summary["cases"] ? 0 : 1;
}

}  // namespace quatview
