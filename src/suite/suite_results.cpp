#include "suite/suite_results.h"

#include <cmath>
#include <filesystem>

#include "core/error.h"

namespace quatview {
namespace {

using nlohmann::json;

struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw InputError(source, where, reason);
  }
  const json& field(const json& object, const std::string& where, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end()) fail(where, std::string("has no \"") + key + "\"");
    return *it;
  }
  std::string text(const json& object, const std::string& where, const char* key) const {
    const json& value = field(object, where, key);
    if (!value.is_string()) fail(where + "/" + key, "must be a string");
    return value.get<std::string>();
  }
  double number(const json& value, const std::string& where) const {
    if (!value.is_number() || !std::isfinite(value.get<double>())) fail(where, "must be a finite number");
    return value.get<double>();
  }
  // A number that may be absent or null (an error case has no value).
  std::optional<double> optionalNumber(const json& object, const std::string& where, const char* key) const {
    const auto it = object.find(key);
    if (it == object.end() || it->is_null()) return std::nullopt;
    return number(*it, where + "/" + key);
  }
};

bool fileNameSafe(const std::string& name) {
  return !name.empty() && name != "." && name != ".." && name.find('/') == std::string::npos &&
         name.find('\0') == std::string::npos;
}

void checkImagePath(const Reader& reader, const std::string& path, const std::string& where, ImagePaths paths) {
  const std::filesystem::path p(path);
  if (path.empty() || path.find('\0') != std::string::npos) reader.fail(where, "must be a file name");
  if (p.is_absolute() && paths == ImagePaths::RelativeOnly)
    reader.fail(where, "must be relative to the results file's folder");
  if (!p.is_absolute())
    for (const auto& part : p)
      if (part == "..") reader.fail(where, "must not leave the results file's folder (\"..\")");
}

// A case's (or a frame's) "images" object, in kCaseImageKeys order.
std::vector<CaseImage> readImages(const Reader& reader, const json& images, const std::string& where,
                                  ImagePaths paths) {
  if (!images.is_object()) reader.fail(where, "must be an object");
  for (const auto& [key, value] : images.items()) {
    const std::string at = where + "/" + key;
    bool shown = false;
    for (const char* k : kCaseImageKeys) shown = shown || key == k;
    if (!shown) reader.fail(at, "is not an image of a case (expected, actual or diff)");
    if (!value.is_string()) reader.fail(at, "must be a string");
    checkImagePath(reader, value.get<std::string>(), at, paths);
  }
  std::vector<CaseImage> out;
  for (const char* key : kCaseImageKeys)
    if (const auto it = images.find(key); it != images.end()) out.push_back({key, it->get<std::string>()});
  return out;
}

// A whole number from 0 below `end`, or absent (null).
std::optional<std::size_t> optionalIndex(const Reader& reader, const json& object, const std::string& where,
                                         const char* key, std::size_t end) {
  const std::optional<double> value = reader.optionalNumber(object, where, key);
  if (!value) return std::nullopt;
  if (*value != std::floor(*value) || *value < 0 || *value >= static_cast<double>(end))
    reader.fail(where + "/" + key, "must be a whole number below " + std::to_string(end));
  return static_cast<std::size_t>(*value);
}

// The sequence's fields of a case (CaseResult::frames).
void readFrames(const Reader& reader, const json& c, const std::string& where, ImagePaths paths, CaseResult& sc) {
  constexpr std::size_t kMaxFrames = 1000000;
  const auto frames = optionalIndex(reader, c, where, "frames", kMaxFrames);
  if (!frames || *frames == 0) return;
  sc.frames = *frames;
  sc.frame = optionalIndex(reader, c, where, "frame", sc.frames);
  sc.worstFrame = optionalIndex(reader, c, where, "worst_frame", sc.frames);
  sc.worstValue = reader.optionalNumber(c, where, "worst_value");
  sc.failedFrames = optionalIndex(reader, c, where, "failed_frames", sc.frames + 1).value_or(0);
  if (const auto values = c.find("frame_values"); values != c.end()) {
    if (!values->is_array() || values->size() != sc.frames)
      reader.fail(where + "/frame_values", "must be an array of a value (or null) per frame");
    for (std::size_t k = 0; k < values->size(); ++k)
      sc.frameValues.push_back(
          (*values)[k].is_null()
              ? std::nullopt
              : std::optional<double>(reader.number((*values)[k], where + "/frame_values/" + std::to_string(k))));
  }
  if (const auto images = c.find("frame_images"); images != c.end()) {
    if (!images->is_array() || images->size() > kMaxFrames)
      reader.fail(where + "/frame_images", "must be an array of each frame's images");
    for (std::size_t k = 0; k < images->size(); ++k)
      sc.frameImages.push_back(readImages(reader, (*images)[k], where + "/frame_images/" + std::to_string(k), paths));
  }
}

}  // namespace

const VerdictInfo& verdictInfo(Verdict verdict) {
  for (const VerdictInfo& info : kVerdictInfo)
    if (info.verdict == verdict) return info;
  return kVerdictInfo.back();
}

const CaseImage* CaseResult::image(std::string_view key) const {
  for (const CaseImage& i : images)
    if (i.key == key) return &i;
  return nullptr;
}

SuiteResults readSuiteResults(const json& results, const std::string& source, ImagePaths paths) {
  const Reader reader{source};
  if (!results.is_object()) reader.fail("", "must be a JSON object (a quatview test results document)");
  const auto format = results.find("quatview_test");
  if (format == results.end() || *format != 1)
    reader.fail("/quatview_test", "must be 1 (a quatview test results document)");
  SuiteResults out;
  out.suite = reader.text(results, "", "suite");
  if (const auto shard = results.find("shard"); shard != results.end()) {
    if (!shard->is_object()) reader.fail("/shard", "must be an object");
    const auto whole = [&](const char* key) {
      const std::string where = std::string("/shard/") + key;
      const double v = reader.number(reader.field(*shard, "/shard", key), where);
      if (v != std::floor(v) || v < 1 || v > 1e6) reader.fail(where, "must be a whole number from 1");
      return static_cast<int>(v);
    };
    out.shardIndex = whole("index");
    out.shardTotal = whole("total");
    if (out.shardIndex > out.shardTotal) reader.fail("/shard/index", "must not exceed /shard/total");
  }
  const json& cases = reader.field(results, "", "cases");
  if (!cases.is_array()) reader.fail("/cases", "must be an array");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const json& c = cases[i];
    const std::string where = "/cases/" + std::to_string(i);
    if (!c.is_object()) reader.fail(where, "must be an object");
    CaseResult sc;
    sc.name = reader.text(c, where, "name");
    if (!fileNameSafe(sc.name)) reader.fail(where + "/name", "must be a file name (not empty, \".\", \"..\", no '/')");
    const std::string verdict = reader.text(c, where, "verdict");
    bool known = false;
    for (const VerdictInfo& info : kVerdictInfo)
      if (verdict == info.name) sc.verdict = info.verdict, known = true;
    if (!known) reader.fail(where + "/verdict", "must be pass, fail, new or error (not \"" + verdict + "\")");
    for (const auto& [key, target] :
         {std::pair{"model", &sc.model}, {"metric", &sc.metric}, {"message", &sc.message}}) {
      const auto it = c.find(key);
      if (it == c.end()) continue;
      if (!it->is_string()) reader.fail(where + "/" + key, "must be a string");
      *target = it->get<std::string>();
    }
    sc.value = reader.optionalNumber(c, where, "value");
    sc.threshold = reader.optionalNumber(c, where, "threshold");
    sc.seconds = reader.optionalNumber(c, where, "seconds").value_or(0);
    if (const auto verify = c.find("verify"); verify != c.end() && !verify->is_null()) sc.verify = verify->dump();
    if (const auto images = c.find("images"); images != c.end())
      sc.images = readImages(reader, *images, where + "/images", paths);
    readFrames(reader, c, where, paths, sc);
    out.cases.push_back(std::move(sc));
  }
  if (const auto summary = results.find("summary"); summary != results.end() && summary->is_object())
    out.seconds = reader.optionalNumber(*summary, "/summary", "seconds").value_or(0);
  return out;
}

json suiteSummary(const std::vector<CaseResult>& cases, double seconds) {
  std::array<std::size_t, kVerdictInfo.size()> counts{};
  for (const CaseResult& c : cases) ++counts[static_cast<std::size_t>(c.verdict)];
  json summary;
  summary["cases"] = cases.size();
  for (const VerdictInfo& info : kVerdictInfo)
    summary[info.summaryKey] = counts[static_cast<std::size_t>(info.verdict)];
  summary["seconds"] = seconds;
  return summary;
}

}  // namespace quatview
