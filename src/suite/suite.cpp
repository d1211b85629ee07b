#include "suite/suite.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "cli/values.h"
#include "commands/batch.h"
#include "core/error.h"
#include "core/files.h"
#include "core/json_input.h"
#include "core/number_text.h"

namespace quatview {
namespace {

// The keys a case has besides its batch job's: what it is checked against.
const std::set<std::string> kCheckKeys = {"metric",    "threshold",     "verify",
                                          "tolerance", "anti-aliasing", "mask-background"};
// Keys whose values are files, resolved against the suite's folder.
const std::set<std::string> kPathKeys = {"model", "environment", "resource-dir", "keyframes"};
// Keys that make a case a sequence (compared frame by frame against NAME.webp).
const std::set<std::string> kSequenceKeys = {"turntable", "frames", "fps", "keyframes"};

// A batch job's key a case may not have: the suite decides where images go, and a case is one image.
const char* refusedKey(const std::string& key) {
  if (key == "output") return "the suite writes a case's image (to --report DIR/cases/NAME/actual.png); drop output";
  if (key == "depth") return "a case compares colour images; depth is for render";
  return nullptr;
}

bool nameCharacter(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-'; }

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// A relative file name of the suite, as seen from the working directory.
std::string resolved(const std::string& folder, const std::string& value) {
  if (folder.empty() || value.empty() || value == "none" || std::filesystem::path(value).is_absolute()) return value;
  return (std::filesystem::path(folder) / value).string();
}

// A case's or the defaults' object with the suite's folder put before every relative path.
Json withPaths(const Json& object, const std::string& folder) {
  Json out = object;
  for (auto& [key, value] : out.items()) {
    if (!kPathKeys.count(key)) continue;
    if (value.is_string()) value = resolved(folder, value.get<std::string>());
    if (value.is_array())
      for (Json& element : value)
        if (element.is_string()) element = resolved(folder, element.get<std::string>());
  }
  return out;
}

// The batch job's keys of an object (the check keys and the name left out), as a batch line's options.
std::vector<JobOption> jobOptions(const Json& object) {
  Json job = Json::object();
  for (const auto& [key, value] : object.items())
    if (key != "name" && !kCheckKeys.count(key)) job[key] = value;
  return parseJobLine(job.dump());
}

class SuiteReader {
 public:
  SuiteReader(std::string path, std::string defaultModel)
      : path_(std::move(path)), defaultModel_(std::move(defaultModel)) {
    suite_.path = path_;
    suite_.folder = std::filesystem::path(path_).parent_path().string();
  }

  Suite read() {
    const std::string text = readRegularFile(path_, kMaxSuiteBytes, "the suite's budget of 64 MiB");
    if (lowerExtension(path_) == ".jsonl")
      readLines(text);
    else
      readDocument(text);
    return std::move(suite_);
  }

 private:
  void readDocument(const std::string& text) {
    std::vector<Json> cases;
    JsonStream stream{"cases", kMaxBatchJobs, "cases",
                      [&](const Json& element, std::size_t) { cases.push_back(element); }};
    const auto first = text.find_first_not_of(" \t\r\n");
    const bool plainArray = first != std::string::npos && text[first] == '[';
    // A plain array is read as the object's "cases", element by element (no DOM of the whole file).
    const Json document = parseJson(plainArray ? "{\"cases\": " + text + "\n}" : text, path_, &stream);
    if (!document.is_object())
      throw InputError(path_, "",
                       "a suite is a JSON object {\"defaults\": {...}, \"cases\": [...]} or an array of cases");
    for (const auto& [key, value] : document.items())
      if (key != "defaults" && key != "cases")
        throw InputError(path_, "/" + key, "is not a key of a suite (defaults, cases)");
    if (!document.contains("cases") || !document["cases"].is_array())
      throw InputError(path_, "/cases", "a suite needs \"cases\": an array of case objects");
    Json defaults = Json::object();
    if (document.contains("defaults")) {
      defaults = document["defaults"];
      if (!defaults.is_object()) throw InputError(path_, "/defaults", "must be an object of case keys");
      if (defaults.contains("name")) throw InputError(path_, "/defaults/name", "each case has its own name");
    }
    setDefaults(defaults, "/defaults");
    const std::string prefix = plainArray ? "" : "/cases";
    for (std::size_t i = 0; i < cases.size(); ++i) addCase(cases[i], path_, prefix + "/" + std::to_string(i));
  }

  void readLines(const std::string& text) {
    setDefaults(Json::object(), "");
    std::size_t line = 0, start = 0;
    while (start < text.size()) {
      const std::size_t end = std::min(text.find('\n', start), text.size());
      const std::string content = text.substr(start, end - start);
      start = end + 1;
      ++line;
      const auto first = content.find_first_not_of(" \t\r");
      if (first == std::string::npos || content[first] == '#') continue;
      const std::string place = path_ + ":" + std::to_string(line);
      if (suite_.cases.size() >= kMaxBatchJobs)
        throw InputError(place, "", "more than " + std::to_string(kMaxBatchJobs) + " cases");
      if (content.size() > kMaxJobLineBytes)
        throw InputError(place, "", "a case's line is longer than " + std::to_string(kMaxJobLineBytes) + " bytes");
      std::set<std::string> keys;
      std::string duplicate;
      bool tooDeep = false;
      const Json::parser_callback_t noDuplicates = [&](int depth, Json::parse_event_t event, Json& parsed) {
        if (depth == 1 && event == Json::parse_event_t::key && !keys.insert(parsed.get<std::string>()).second)
          duplicate = parsed.get<std::string>();
        tooDeep = tooDeep || depth > static_cast<int>(kMaxJsonDepth);
        return !tooDeep;
      };
      Json parsed;
      try {
        parsed = Json::parse(content, noDuplicates);
      } catch (const Json::exception& e) {
        throw InputError(place, "", std::string("not JSON: ") + e.what());
      }
      if (tooDeep) throw InputError(place, "", "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      if (!duplicate.empty()) throw InputError(place, "/" + duplicate, "is given twice");
      addCase(parsed, place, "");
    }
  }

  void setDefaults(const Json& defaults, const std::string& pointer) {
    defaultsJson_ = defaults;
    defaultsPointer_ = pointer;
    const Json object = withPaths(defaults, suite_.folder);
    for (const auto& [key, value] : object.items())
      if (const char* why = refusedKey(key)) throw InputError(path_, pointer + "/" + key, why);
    std::vector<JobOption> options;
    try {
      options = jobOptions(object);
    } catch (const InputError& e) {
      throw InputError(path_, pointer + e.where(), e.reason());
    }
    defaults_ = BatchDefaults{defaultModel_, {{"-o", kStandardStream}}};  // "-": the image stays in memory
    for (const JobOption& option : options) {
      if (option.name == "model") {
        if (option.kind != JobOption::Kind::Value) throw InputError(path_, pointer + "/model", "needs a file name");
        defaults_.model = option.values[0];
        continue;
      }
      const std::string flag = "--" + option.name;
      if (option.kind == JobOption::Kind::True) defaults_.options.emplace_back(flag, "");
      for (const std::string& value : option.values) defaults_.options.emplace_back(flag, value);
    }
  }

  // The place of a parse error: the case's key when the case gives it, else the default's.
  std::string placeOf(const InputError& e, const Json& object, const std::string& pointer) const {
    const std::string& where = e.where();
    if (where.empty()) return pointer;
    if (where[0] == '/') return pointer + where;
    const std::string key = where == "-o"               ? "output"
                            : where == "MODEL"          ? "model"
                            : where.rfind("--", 0) == 0 ? where.substr(2)
                                                        : where;
    if (!object.contains(key) && defaultsJson_.contains(key)) return defaultsPointer_ + "/" + key;
    return pointer + "/" + key;
  }

  // A check key of the case, else of the defaults.
  const Json* checkValue(const Json& object, const std::string& key, std::string& place,
                         const std::string& pointer) const {
    if (object.contains(key)) {
      place = pointer + "/" + key;
      return &object[key];
    }
    if (defaultsJson_.contains(key)) {
      place = defaultsPointer_ + "/" + key;
      return &defaultsJson_[key];
    }
    return nullptr;
  }

  void readChecks(const Json& object, const std::string& file, const std::string& pointer, SuiteCase& c) const {
    std::string place;
    const auto number = [&](const Json& value, double low, double high) {
      if (!value.is_number() || !std::isfinite(value.get<double>()) || value.get<double>() < low ||
          value.get<double>() > high)
        throw InputError(file, place, "must be a number from " + numberText(low) + " to " + numberText(high));
      return value.get<double>();
    };
    const auto boolean = [&](const Json& value) {
      if (!value.is_boolean()) throw InputError(file, place, "is a switch: true or false");
      return value.get<bool>();
    };
    if (const Json* value = checkValue(object, "metric", place, pointer)) {
      const auto metric = value->is_string() ? enumValue(kMetricInfo, value->get<std::string>()) : std::nullopt;
      if (!metric) throw InputError(file, place, "must be one of " + enumNames(kMetricInfo));
      c.metric.metric = *metric;
    }
    if (const Json* value = checkValue(object, "threshold", place, pointer)) c.metric.threshold = number(*value, 0, 1);
    if (const Json* value = checkValue(object, "tolerance", place, pointer))
      c.metric.pixel.channelTolerance = static_cast<int>(number(*value, 0, 255));
    if (const Json* value = checkValue(object, "anti-aliasing", place, pointer))
      c.metric.antiAliasing = boolean(*value);
    if (const Json* value = checkValue(object, "mask-background", place, pointer))
      c.metric.maskBackground = boolean(*value);
    if (const Json* value = checkValue(object, "verify", place, pointer)) {
      c.verifyDegrees = number(*value, 0, 180);
      if (!c.render.motion.animation.empty())
        throw InputError(file, place, "reads the orientation of the rest pose; a case with an animation cannot verify");
      if (c.render.sequence()) throw InputError(file, place, "reads the orientation of one image, not a sequence's");
    }
  }

  void addCase(const Json& raw, const std::string& file, const std::string& pointer) {
    if (!raw.is_object())
      throw InputError(file, pointer, "a case is a JSON object, e.g. {\"name\": \"box\", \"model\": \"box.glb\"}");
    SuiteCase c;
    c.pointer = pointer;
    const std::string namePlace = pointer + "/name";
    if (!raw.contains("name") || !raw["name"].is_string())
      throw InputError(file, namePlace, "every case needs a name (a string: its baseline is NAME.png)");
    c.name = raw["name"].get<std::string>();
    if (c.name.empty() || c.name.size() > kMaxSuiteNameBytes || c.name[0] == '.' || c.name[0] == '-' ||
        !std::all_of(c.name.begin(), c.name.end(), nameCharacter))
      throw InputError(file, namePlace,
                       "\"" + c.name.substr(0, kMaxSuiteNameBytes) + "\" is not a file-name safe name (1-" +
                           std::to_string(kMaxSuiteNameBytes) + " of A-Z a-z 0-9 . _ -, not starting with . or -)");
    const auto [seen, fresh] = names_.emplace(lower(c.name), c.name);
    if (!fresh)
      throw InputError(
          file, namePlace,
          "duplicate name \"" + c.name + "\"" +
              (seen->second == c.name ? "" : " (the same file as \"" + seen->second + "\" where case is ignored)"));
    for (const auto& [key, value] : raw.items())
      if (const char* why = refusedKey(key)) throw InputError(file, pointer + "/" + key, why);
    Json object = withPaths(raw, suite_.folder);
    // A sequence is parsed as one written to an animated WebP (its frames stay in memory; nothing is
    // written there): the parser's checks of a sequence, not of an image on standard output.
    bool sequence = false;
    for (const std::string& key : kSequenceKeys)
      sequence = sequence || raw.contains(key) || defaultsJson_.contains(key);
    if (sequence) object["output"] = c.name + ".webp";
    try {
      const CommandLine parsed = parseBatchJob(defaults_, jobOptions(object));
      c.render = std::get<RenderOptions>(parsed.command);
      c.warnings = parsed.warnings;
    } catch (const InputError& e) {
      throw InputError(file, placeOf(e, raw, pointer), (e.path().empty() ? "" : e.path() + ": ") + e.reason());
    }
    if (c.render.bits != 8)
      throw InputError(file, placeOf(InputError("", "bits", ""), raw, pointer), "a case compares 8-bit PNGs");
    readChecks(raw, file, pointer, c);
    suite_.cases.push_back(std::move(c));
  }

  const std::string path_, defaultModel_;
  Suite suite_;
  Json defaultsJson_ = Json::object();
  std::string defaultsPointer_;
  BatchDefaults defaults_;
  std::map<std::string, std::string> names_;  // lower case -> as written
};

// FNV-1a, then splitmix64's finaliser: every bit of the name moves the shard.
std::uint64_t nameHash(const std::string& name) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : name) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

}  // namespace

Suite readSuite(const std::string& path, const std::string& defaultModel) {
  return SuiteReader(path, defaultModel).read();
}

std::string baselinePath(const std::string& folder, const SuiteCase& c) {
  return (std::filesystem::path(folder) / (c.name + (c.render.sequence() ? ".webp" : ".png"))).string();
}

std::string defaultBaselines(const std::string& suitePath) {
  const std::filesystem::path suite(suitePath);
  return (suite.parent_path() / (suite.stem().string() + ".baselines")).string();
}

bool inShard(const std::string& name, int index, int total) {
  return nameHash(name) % static_cast<std::uint64_t>(total) == static_cast<std::uint64_t>(index - 1);
}

}  // namespace quatview
