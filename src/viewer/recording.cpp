#include "viewer/recording.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

#include "core/error.h"
#include "core/files.h"
#include "core/json_input.h"
#include "viewer/viewer_control.h"

namespace quatview {
namespace {

constexpr const char* kTypeNames[] = {"cursor", "button", "key", "scroll", "resize", "drop", "tick", "control"};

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
      j["button"] = static_cast<int>(e.button);
      j["action"] = static_cast<int>(e.action);
      j["mods"] = e.mods;
      break;
    case InputType::Key:
      j["key"] = static_cast<int>(e.key);
      j["action"] = static_cast<int>(e.action);
      j["mods"] = e.mods;
      break;
    case InputType::Resize:
      j["width"] = e.width;
      j["height"] = e.height;
      break;
    case InputType::Drop: j["paths"] = e.paths; break;
    case InputType::Tick: j["seconds"] = e.seconds; break;
    case InputType::Control: {
      const auto control = static_cast<ViewerControl>(e.control);
      j["control"] = controlName(control);
      j["values"] = std::vector<double>(e.values.begin(), e.values.begin() + controlArity(control));
      break;
    }
  }
  return j;
}

// Reads one field with its type checked; the error names the field. Integers must fit the type.
template <typename T>
T field(const Json& object, const char* name, const std::string& where, const std::string& path) {
  const auto it = object.find(name);
  const std::string place = where.empty() ? name : where + "." + name;
  if (it == object.end()) throw InputError(path, place, "is missing");
  if constexpr (std::is_same_v<T, double>) {
    if (!it->is_number() || !std::isfinite(it->get<double>())) throw InputError(path, place, "must be a finite number");
    return it->get<double>();
  } else if constexpr (std::is_integral_v<T>) {
    if (!it->is_number_integer()) throw InputError(path, place, "must be an integer");
    if (it->is_number_unsigned()) {
      const std::uint64_t v = it->get<std::uint64_t>();
      if (v > static_cast<std::uint64_t>(std::numeric_limits<T>::max()))
        throw InputError(path, place, "is " + std::to_string(v) + ", too large");
      return static_cast<T>(v);
    }
    const std::int64_t v = it->get<std::int64_t>();
    if (v < 0 && std::is_unsigned_v<T>) throw InputError(path, place, "is " + std::to_string(v) + ", negative");
    if constexpr (std::is_signed_v<T>) {
      if (v < std::numeric_limits<T>::min() || v > std::numeric_limits<T>::max())
        throw InputError(path, place, "is " + std::to_string(v) + ", out of range");
    }
    return static_cast<T>(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!it->is_string())
      throw InputError(path, place, std::string("must be a string (found ") + it->type_name() + ")");
    return it->get<std::string>();
  } else {  // std::vector<std::string>
    if (!it->is_array()) throw InputError(path, place, std::string("must be an array (found ") + it->type_name() + ")");
    T values;
    values.reserve(it->size());
    for (std::size_t i = 0; i < it->size(); ++i) {
      const Json& v = (*it)[i];
      if (!v.is_string())
        throw InputError(path, place + "[" + std::to_string(i) + "]",
                         std::string("must be a string (found ") + v.type_name() + ")");
      values.push_back(v.get<std::string>());
    }
    return values;
  }
}

InputEvent fromJson(const Json& j, const std::string& where, const std::string& path) {
  if (!j.is_object()) throw InputError(path, where, std::string("must be an object (found ") + j.type_name() + ")");
  InputEvent e;
  e.frame = field<std::uint64_t>(j, "frame", where, path);
  if (e.frame > kMaxRecordingFrames)
    throw InputError(path, where + ".frame",
                     "is " + std::to_string(e.frame) + ", more than a recording may have (" +
                         std::to_string(kMaxRecordingFrames) + " frames)");
  const std::string type = field<std::string>(j, "type", where, path);
  const auto known = std::find(std::begin(kTypeNames), std::end(kTypeNames), type);
  if (known == std::end(kTypeNames))
    throw InputError(path, where + ".type",
                     "\"" + type + "\" is not cursor, button, key, scroll, resize, drop, tick or control");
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
      e.button = static_cast<MouseButton>(field<int>(j, "button", where, path));
      e.action = static_cast<ButtonAction>(field<int>(j, "action", where, path));
      e.mods = field<int>(j, "mods", where, path);
      break;
    case InputType::Key:
      e.key = static_cast<Key>(field<int>(j, "key", where, path));
      e.action = static_cast<ButtonAction>(field<int>(j, "action", where, path));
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
    case InputType::Control: {
      const std::string name = field<std::string>(j, "control", where, path);
      const std::optional<ViewerControl> control = controlNamed(name);
      if (!control) throw InputError(path, where + ".control", "\"" + name + "\" is not a control of the viewer");
      e.control = static_cast<int>(*control);
      const auto values = j.find("values");
      const auto arity = static_cast<std::size_t>(controlArity(*control));
      if (values == j.end() || !values->is_array() || values->size() != arity)
        throw InputError(path, where + ".values", "must be an array of " + std::to_string(arity) + " numbers");
      for (std::size_t k = 0; k < arity; ++k) {
        const Json& v = (*values)[k];
        if (!v.is_number() || !std::isfinite(v.get<double>()))
          throw InputError(path, where + ".values[" + std::to_string(k) + "]", "must be a finite number");
        e.values[k] = v.get<double>();
      }
      break;
    }
  }
  return e;
}

}  // namespace

void writeRecording(const std::string& path, const InputRecording& recording, std::optional<std::uint64_t> frames) {
  const std::uint64_t count = frames ? *frames : recording.events.empty() ? 0 : recording.events.back().frame;
  Json j;
  j["quatview_events"] = 1;
  j["window"] = {recording.width, recording.height};
  j["frames"] = count;
  j["events"] = Json::array();
  for (const InputEvent& e : recording.events) j["events"].push_back(toJson(e));
  writeFileAtomically(path, j.dump(1) + "\n");
}

InputRecording readRecording(const std::string& path) {
  const std::string text = readRegularFile(path, kMaxRecordingFileBytes, "the most a recording may have");
  InputRecording recording;
  JsonStream stream;
  stream.key = "events";
  stream.maxElements = kMaxRecordingEvents;
  stream.elementsName = "events";
  stream.onElement = [&](const Json& element, std::size_t i) {
    const std::string where = "events[" + std::to_string(i) + "]";
    InputEvent e = fromJson(element, where, path);
    if (!recording.events.empty() && e.frame < recording.events.back().frame)
      throw InputError(path, where + ".frame",
                       "is " + std::to_string(e.frame) + ", before the previous event's frame " +
                           std::to_string(recording.events.back().frame) + " (frames must not decrease)");
    recording.events.push_back(std::move(e));
  };
  const Json j = parseJson(text, path, &stream);
  if (!j.is_object() || !j.contains("events") || !j["events"].is_array())
    throw InputError(path, "events", "a recording is an object with an \"events\" array");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "quatview_events" && it.key() != "window" && it.key() != "frames" && it.key() != "events")
      throw InputError(path, it.key(), "unknown field (expected quatview_events, window, frames or events)");
  if (const auto version = j.find("quatview_events"); version != j.end() && *version != 1)
    throw InputError(path, "quatview_events", "must be 1 (the only version there is)");
  const auto window = j.find("window");
  if (window == j.end() || !window->is_array() || window->size() != 2 || !(*window)[0].is_number_integer() ||
      !(*window)[1].is_number_integer())
    throw InputError(path, "window", "must be [width, height]");
  const std::int64_t width = (*window)[0].get<std::int64_t>(), height = (*window)[1].get<std::int64_t>();
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw InputError(path, "window", "size must be 1-16384");
  recording.width = static_cast<int>(width);
  recording.height = static_cast<int>(height);
  // The length: declared, or implied by the last event. No event may lie beyond it.
  if (const auto frames = j.find("frames"); frames != j.end()) {
    const Json holder = {{"frames", *frames}};
    const auto count = field<std::uint64_t>(holder, "frames", "", path);
    if (count > kMaxRecordingFrames)
      throw InputError(path, "frames",
                       "is " + std::to_string(count) + ", more than a recording may have (" +
                           std::to_string(kMaxRecordingFrames) + ")");
    for (std::size_t i = 0; i < recording.events.size(); ++i)
      if (recording.events[i].frame > count)
        throw InputError(path, "events[" + std::to_string(i) + "].frame",
                         "is " + std::to_string(recording.events[i].frame) + ", beyond the recording's length (" +
                             std::to_string(count) + " frames)");
  }
  return recording;
}

}  // namespace quatview
