#include "viewer/selection.h"

#include <charconv>
#include <cmath>

#include <nlohmann/json.hpp>

namespace quatview {

std::optional<Measurement> Selection::add(const Pick& pick) {
  selected_ = pick.surface;
  if (!measuring_ || !pick.surface) return std::nullopt;
  if (points_.size() >= 2) points_.clear();  // a third pick starts a new measurement
  points_.push_back(pick.surface->world);
  return measurement();
}

bool Selection::clear() {
  const bool had = selected_.has_value() || !points_.empty();
  selected_.reset();
  points_.clear();
  return had;
}

void Selection::setMeasuring(bool on) {
  measuring_ = on;
  if (!on) points_.clear();
}

std::optional<Measurement> Selection::measurement() const {
  if (points_.size() != 2) return std::nullopt;
  return Measurement{points_[0], points_[1]};
}

std::string floatText(float value) {
  if (!std::isfinite(value)) return "null";  // JSON has no infinity; a pick's values are finite
  char text[32];
  const std::to_chars_result result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

namespace {

std::string vectorText(const glm::vec3& v) {
  return "[" + floatText(v.x) + "," + floatText(v.y) + "," + floatText(v.z) + "]";
}

std::string nameText(const std::string& name) { return nlohmann::json(name).dump(); }

}  // namespace

std::string pickJson(const Scene& scene, const Pick& pick) {
  const std::string pixel = "\"x\":" + std::to_string(pick.x) + ",\"y\":" + std::to_string(pick.y);
  if (!pick.surface) return "{\"pick\":null," + pixel + "}";
  const SurfacePick& s = *pick.surface;
  const auto index = [](int i) { return i >= 0 ? std::to_string(i) : std::string("null"); };
  const std::string& nodeName = scene.nodes[static_cast<std::size_t>(s.node)].name;
  const std::string materialName = s.material >= 0 ? scene.materials[static_cast<std::size_t>(s.material)].name : "";
  return "{\"pick\":{" + pixel + ",\"node\":" + std::to_string(s.node) + ",\"nodeName\":" + nameText(nodeName) +
         ",\"mesh\":" + std::to_string(s.mesh) + ",\"primitive\":" + std::to_string(s.primitive) +
         ",\"material\":" + index(s.material) + ",\"materialName\":" + nameText(materialName) +
         ",\"instance\":" + index(s.instance) + ",\"triangle\":" + std::to_string(s.triangle) +
         ",\"world\":" + vectorText(s.world) + ",\"model\":" + vectorText(s.model) +
         ",\"normal\":" + vectorText(s.normal) + ",\"modelNormal\":" + vectorText(s.modelNormal) +
         ",\"depth\":" + floatText(s.depth) + "}}";
}

std::string measurementJson(const Measurement& m) {
  return "{\"measure\":{\"from\":" + vectorText(m.from) + ",\"to\":" + vectorText(m.to) +
         ",\"distance\":" + floatText(m.distance()) + ",\"delta\":" + vectorText(m.delta()) + "}}";
}

}  // namespace quatview
