#include "viewer/viewer_control.h"

#include <iterator>

namespace quatview {
namespace {

struct ControlSpec {
  ViewerControl control;
  const char* name;
  int arity;
};
constexpr ControlSpec kControls[] = {
    {ViewerControl::Orientation, "orientation", 4},
    {ViewerControl::JumpToKey, "jump-to-key", 1},
    {ViewerControl::Animation, "animation", 1},
    {ViewerControl::AnimationPlaying, "animation-playing", 1},
    {ViewerControl::AnimationTime, "animation-time", 1},
    {ViewerControl::AnimationSpeed, "animation-speed", 1},
    {ViewerControl::AnimationLoop, "animation-loop", 1},
    {ViewerControl::Camera, "camera", 1},
    {ViewerControl::Variant, "variant", 1},
    {ViewerControl::Scene, "scene", 1},
    {ViewerControl::EnvironmentLight, "environment-light", 1},
    {ViewerControl::ToneMap, "tone-map", 1},
    {ViewerControl::Exposure, "exposure", 1},
    {ViewerControl::Shading, "shading", 1},
    {ViewerControl::Background, "background", 1},
    {ViewerControl::RotationMode, "rotation-mode", 1},
    {ViewerControl::Pick, "pick", 2},
    {ViewerControl::NodeHidden, "node-hidden", 2},
    {ViewerControl::IsolatedNode, "isolated-node", 1},
    {ViewerControl::FramedNode, "framed-node", 1},
};
static_assert(std::size(kControls) == kViewerControlCount, "one entry per control, in enum order");

const ControlSpec& specOf(ViewerControl control) { return kControls[static_cast<int>(control)]; }

}  // namespace

const char* controlName(ViewerControl control) { return specOf(control).name; }
int controlArity(ViewerControl control) { return specOf(control).arity; }

std::optional<ViewerControl> controlNamed(std::string_view name) {
  for (const ControlSpec& spec : kControls)
    if (name == spec.name) return spec.control;
  return std::nullopt;
}

InputEvent controlEvent(ViewerControl control, double value) {
  InputEvent e;
  e.type = InputType::Control;
  e.control = static_cast<int>(control);
  e.values[0] = value;
  return e;
}

InputEvent orientationEvent(const glm::quat& orientation) {
  InputEvent e = controlEvent(ViewerControl::Orientation, orientation.w);
  e.values = {orientation.w, orientation.x, orientation.y, orientation.z};
  return e;
}

InputEvent pickEvent(double x, double y) {
  InputEvent e = controlEvent(ViewerControl::Pick, x);
  e.values[1] = y;
  return e;
}

}  // namespace quatview
