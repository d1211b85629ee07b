#include "app/recording.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace quatview {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kTypeNames[] = {"cursor", "button", "key", "scroll", "resize", "drop", "tick"};

Json toJson(const InputEvent& e) {
  Json j;
  j["frame"] = e.frame;
  j["type"] = kTypeNames[static_cast<int>(e.type)];
  switch (e.type) {
    case InputType::CursorMove:
    case InputType::Scroll:
      j["x"] = e.x;
      j["y"] = e.y;
      break;
    case InputType::MouseButton:
      j["x"] = e.x;  // where the press or release happened
      j["y"] = e.y;
      j["button"] = e.button;
      j["action"] = e.action;
      j["mods"] = e.mods;
      break;
    case InputType::Key:
      j["key"] = e.key;
      j["action"] = e.action;
      j["mods"] = e.mods;
      break;
    case InputType::Resize:
      j["width"] = e.width;
      j["height"] = e.height;
      break;
    case InputType::Drop: j["paths"] = e.paths; break;
    case InputType::Tick: j["seconds"] = e.seconds; break;
  }
  return j;
}

// Reads one field with its type checked; the error names the field.
template <typename T>
T field(const Json& object, const char* name, const std::string& where, const std::string& path) {
  const auto it = object.find(name);
  if (it == object.end()) throw InputError(path, where + "." + name, "is missing");
  try {
    if constexpr (std::is_same_v<T, double>) {
      if (!it->is_number() || !std::isfinite(it->get<double>()))
        throw InputError(path, where + "." + name, "must be a finite number");
    } else if constexpr (std::is_integral_v<T>) {
      if (!it->is_number_integer()) throw InputError(path, where + "." + name, "must be an integer");
    }
    return it->get<T>();
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, where + "." + name, std::string("has the wrong type (") + e.what() + ")");
  }
}

InputEvent fromJson(const Json& j, const std::string& where, const std::string& path) {
  if (!j.is_object()) throw InputError(path, where, "must be an object");
  InputEvent e;
  e.frame = field<std::uint64_t>(j, "frame", where, path);
  const std::string type = field<std::string>(j, "type", where, path);
  const auto known = std::find(std::begin(kTypeNames), std::end(kTypeNames), type);
  if (known == std::end(kTypeNames))
    throw InputError(path, where + ".type",
                     "\"" + type + "\" is not cursor, button, key, scroll, resize, drop or tick");
  e.type = static_cast<InputType>(known - std::begin(kTypeNames));
  switch (e.type) {
    case InputType::CursorMove:
    case InputType::Scroll:
      e.x = field<double>(j, "x", where, path);
      e.y = field<double>(j, "y", where, path);
      break;
    case InputType::MouseButton:
      e.x = field<double>(j, "x", where, path);
      e.y = field<double>(j, "y", where, path);
      e.button = field<int>(j, "button", where, path);
      e.action = field<int>(j, "action", where, path);
      e.mods = field<int>(j, "mods", where, path);
      break;
    case InputType::Key:
      e.key = field<int>(j, "key", where, path);
      e.action = field<int>(j, "action", where, path);
      e.mods = field<int>(j, "mods", where, path);
      break;
    case InputType::Resize:
      e.width = field<int>(j, "width", where, path);
      e.height = field<int>(j, "height", where, path);
      if (e.width < 1 || e.height < 1 || e.width > 16384 || e.height > 16384)
        throw InputError(path, where, "window size must be 1-16384");
      break;
    case InputType::Drop: e.paths = field<std::vector<std::string>>(j, "paths", where, path); break;
    case InputType::Tick:
      e.seconds = field<double>(j, "seconds", where, path);
      if (e.seconds < 0) throw InputError(path, where + ".seconds", "must not be negative");
      break;
  }
  return e;
}

}  // namespace

void writeRecording(const std::string& path, const InputRecording& recording) {
  Json j;
  j["quatview_events"] = 1;
  j["window"] = {recording.width, recording.height};
  j["events"] = Json::array();
  for (const InputEvent& e : recording.events) j["events"].push_back(toJson(e));
  std::ofstream out(path);
  out << j.dump(1) << "\n";
  if (!out) throw SystemError(path + ": cannot write the recording");
}

InputRecording readRecording(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  Json j;
  try {
    j = Json::parse(in);
  } catch (const nlohmann::json::exception& e) {  // syntax errors, and numbers like 1e999
    throw InputError(path, "", std::string("invalid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("events") || !j["events"].is_array())
    throw InputError(path, "events", "a recording is an object with an \"events\" array");
  InputRecording recording;
  const auto window = j.find("window");
  if (window == j.end() || !window->is_array() || window->size() != 2 || !(*window)[0].is_number_integer() ||
      !(*window)[1].is_number_integer())
    throw InputError(path, "window", "must be [width, height]");
  recording.width = (*window)[0].get<int>();
  recording.height = (*window)[1].get<int>();
  if (recording.width < 1 || recording.height < 1 || recording.width > 16384 || recording.height > 16384)
    throw InputError(path, "window", "size must be 1-16384");
  std::uint64_t lastFrame = 0;
  for (std::size_t i = 0; i < j["events"].size(); ++i) {
    const std::string where = "events[" + std::to_string(i) + "]";
    InputEvent e = fromJson(j["events"][i], where, path);
    if (e.frame < lastFrame) throw InputError(path, where + ".frame", "frames must not decrease");
    lastFrame = e.frame;
    recording.events.push_back(std::move(e));
  }
  return recording;
}

}  // namespace quatview
