#include "core/keyframe_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/constants.hpp>

#include "core/error.h"
#include "core/files.h"
#include "core/json_input.h"
#include "core/number_text.h"
#include "core/rotation.h"

namespace quatview {
namespace {

// A number in the written file as the JSON library writes a double ("2.0", "0.70710677"): read back bit for
// bit, and a float to the reader's eye.
std::string jsonNumber(double value) { return Json(value).dump(); }

std::string index(const std::string& where, std::size_t i) { return where + "[" + std::to_string(i) + "]"; }

void rejectUnknownFields(const Json& object, std::initializer_list<const char*> known, const std::string& path,
                         const std::string& where, const std::string& expected) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    const bool ok = std::any_of(known.begin(), known.end(), [&](const char* name) { return it.key() == name; });
    if (!ok) throw InputError(path, (where.empty() ? "" : where + ".") + it.key(), "unknown field (" + expected + ")");
  }
}

double finiteNumber(const Json& value, const std::string& path, const std::string& where) {
  if (!value.is_number())
    throw InputError(path, where, std::string("must be a number (found ") + value.type_name() + ")");
  const double number = value.get<double>();
  if (!std::isfinite(number)) throw InputError(path, where, "must be a finite number");
  return number;
}

// Four finite numbers; `form` describes them for the error message, e.g. "[w, x, y, z]".
glm::dvec4 fourNumbers(const Json& value, const std::string& path, const std::string& where, const char* form) {
  if (!value.is_array() || value.size() != 4)
    throw InputError(path, where, std::string("must be an array of 4 numbers ") + form);
  glm::dvec4 v;
  for (std::size_t k = 0; k < 4; ++k) v[static_cast<glm::length_t>(k)] = finiteNumber(value[k], path, index(where, k));
  return v;
}

// |v| without overflow for huge finite components.
double scaledLength(const glm::dvec4& v) {
  const double m = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2]), std::abs(v[3])});
  return m == 0.0 ? 0.0 : m * glm::length(v / m);
}

glm::quat readOrientation(const Json& value, const std::string& path, const std::string& where,
                          std::vector<std::string>& warnings) {
  const glm::dvec4 wxyz = fourNumbers(value, path, where, "[w, x, y, z]");
  const double norm = scaledLength(wxyz);
  if (!(norm >= 1e-12))  // normalizedRotation's threshold
    throw InputError(path, where, "is a zero quaternion (norm " + numberText(norm) + "), not a rotation");
  glm::dvec4 q = wxyz;
  if (std::abs(norm - 1.0) > kKeyUnitNormTolerance) {
    warnings.push_back(where + ": not a unit quaternion (norm " + numberText(norm) + "), normalised");
    q = wxyz / norm;
  }
  return glm::quat(static_cast<float>(q[0]), static_cast<float>(q[1]), static_cast<float>(q[2]),
                   static_cast<float>(q[3]));
}

glm::quat readAxisAngle(const Json& value, const std::string& path, const std::string& where) {
  const glm::dvec4 v = fourNumbers(value, path, where, "[x, y, z, degrees]");
  const glm::dvec3 axis(v[0], v[1], v[2]);
  const double m = std::max({std::abs(axis.x), std::abs(axis.y), std::abs(axis.z)});
  if (m == 0.0) throw InputError(path, where, "has a zero axis");
  // fmod by 720°, the period of the quaternion (not just of the rotation), keeps huge angles in float range
  // without changing q.
  const double radians = std::fmod(v[3], 720.0) * glm::pi<double>() / 180.0;
  try {
    return rotationFromAxisAngle(glm::vec3(axis / m), static_cast<float>(radians));
  } catch (const std::invalid_argument& e) {
    throw InputError(path, where, e.what());
  }
}

Interpolation readInterpolation(const Json& value, const std::string& path) {
  if (!value.is_string())
    throw InputError(path, "interpolation",
                     std::string("must be \"slerp\" or \"squad\" (found ") + value.type_name() + ")");
  const std::string name = value.get<std::string>();
  if (name == "slerp") return Interpolation::Slerp;
  if (name == "squad") return Interpolation::Squad;
  throw InputError(path, "interpolation", value.dump() + " is not \"slerp\" or \"squad\"");
}

// One key, keyframes[i]; `previous` is the key before it (nullptr for the first).
Keyframe readKey(const Json& key, std::size_t i, const Keyframe* previous, const std::string& path,
                 std::vector<std::string>& warnings) {
  const std::string where = index("keyframes", i);
  if (!key.is_object()) throw InputError(path, where, std::string("must be an object (found ") + key.type_name() + ")");
  rejectUnknownFields(key, {"time", "orientation", "axis_angle"}, path, where,
                      "expected time, orientation or axis_angle");
  const auto time = key.find("time");
  if (time == key.end()) throw InputError(path, where + ".time", "is missing");
  const double t = finiteNumber(*time, path, where + ".time");
  if (previous && !(t > previous->time))
    throw InputError(
        path, where + ".time",
        "is " + numberText(t) + ", not greater than the previous key's time " + numberText(previous->time));
  const auto orientation = key.find("orientation");
  const auto axisAngle = key.find("axis_angle");
  if (orientation != key.end() && axisAngle != key.end())
    throw InputError(path, where, "has both orientation and axis_angle (give one)");
  if (orientation == key.end() && axisAngle == key.end())
    throw InputError(path, where, "needs orientation [w, x, y, z] or axis_angle [x, y, z, degrees]");
  const glm::quat q = orientation != key.end() ? readOrientation(*orientation, path, where + ".orientation", warnings)
                                               : readAxisAngle(*axisAngle, path, where + ".axis_angle");
  return {t, q};
}

// The document with its keys already read (parseJson streamed them into `keyframes`).
KeyframeTrack readTrack(const Json& j, std::vector<Keyframe> keyframes, const std::string& path) {
  if (!j.is_object()) throw InputError(path, "", "a keyframe file is a JSON object with a \"keyframes\" array");
  rejectUnknownFields(j, {"interpolation", "loop", "keyframes"}, path, "", "expected interpolation, loop or keyframes");
  Interpolation interpolation = Interpolation::Slerp;
  if (const auto it = j.find("interpolation"); it != j.end()) interpolation = readInterpolation(*it, path);
  bool loop = false;
  if (const auto it = j.find("loop"); it != j.end()) {
    if (!it->is_boolean())
      throw InputError(path, "loop", std::string("must be true or false (found ") + it->type_name() + ")");
    loop = it->get<bool>();
  }
  const auto keys = j.find("keyframes");
  if (keys == j.end()) throw InputError(path, "keyframes", "is missing");
  if (!keys->is_array())
    throw InputError(path, "keyframes", std::string("must be an array (found ") + keys->type_name() + ")");
  if (keyframes.empty()) throw InputError(path, "keyframes", "has no keys (at least one is needed)");
  try {
    return KeyframeTrack(std::move(keyframes), interpolation, loop);
  } catch (const std::invalid_argument& e) {  // everything was checked above; kept as a safety net
    throw InputError(path, "keyframes", e.what());
  }
}

// The fewest significant digits (at most 9, which always suffice) that read back as the same float.
double shortestFloat(float value) {
  char text[32];
  for (int digits = 1; digits <= 9; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, static_cast<double>(value));
    if (static_cast<float>(std::strtod(text, nullptr)) == value) break;
  }
  return std::strtod(text, nullptr);
}

}  // namespace

KeyframeTrack readKeyframes(const std::string& path, std::vector<std::string>& warnings) {
  const std::string text = readRegularFile(path, kMaxKeyframeFileBytes, "the most a keyframe file may have");
  std::vector<Keyframe> keys;
  std::vector<std::string> found;
  JsonStream stream;
  stream.key = "keyframes";
  stream.maxElements = kMaxKeyframes;
  stream.elementsName = "keys";
  stream.onElement = [&](const Json& key, std::size_t i) {
    keys.push_back(readKey(key, i, keys.empty() ? nullptr : &keys.back(), path, found));
  };
  const Json j = parseJson(text, path, &stream);
  KeyframeTrack track = readTrack(j, std::move(keys), path);
  warnings.insert(warnings.end(), found.begin(), found.end());
  return track;
}

void writeKeyframes(const std::string& path, const KeyframeTrack& track) {
  if (track.empty()) throw std::invalid_argument("writeKeyframes: the track has no keys");
  std::ostringstream text;
  text << "{\n  \"interpolation\": " << (track.interpolation() == Interpolation::Squad ? "\"squad\"" : "\"slerp\"")
       << ",\n  \"loop\": " << (track.loops() ? "true" : "false") << ",\n  \"keyframes\": [\n";
  const std::vector<Keyframe>& keys = track.keys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const glm::quat& q = keys[i].orientation;
    text << "    {\"time\": " << jsonNumber(keys[i].time) << ", \"orientation\": [";
    const float wxyz[4] = {q.w, q.x, q.y, q.z};
    for (int k = 0; k < 4; ++k) text << (k ? ", " : "") << jsonNumber(shortestFloat(wxyz[k]));
    text << "]}" << (i + 1 < keys.size() ? "," : "") << "\n";
  }
  text << "  ]\n}\n";
  writeFileAtomically(path, text.str());
}

}  // namespace quatview
