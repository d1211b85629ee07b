#pragma once
// What a HUD control does, as an event: the viewer applies it (viewer.h), recordings name it
// (recording.cpp). Apart from the viewer so that the recording reader (and its fuzzer) needs no viewer.
#include <optional>
#include <string_view>

#include <glm/gtc/quaternion.hpp>

#include "viewer/input_event.h"

namespace quatview {

// What a HUD control does, carried by a Control event (InputEvent::control, ::values), so that HUD use
// records and replays like a key. Values out of range (a hand-edited recording) are ignored.
enum class ViewerControl : int {
  Orientation,       // w, x, y, z: a typed orientation (normalised; zero is ignored)
  JumpToKey,         // a keyframe's index
  Animation,         // the file's animation to play from its start (-1: none, the rest pose)
  AnimationPlaying,  // 1 plays the file's animation, 0 pauses it
  AnimationTime,     // seconds: scrubs to that time (clamped to the animation) and pauses
  AnimationSpeed,    // times real time, kMinSpeed-kMaxSpeed
  AnimationLoop,     // 1 loops, 0 stops at the end
  Camera,            // the file's camera to look through, -1 the framing camera
  Variant,           // the file's material variant, -1 the primitives' own materials
  Scene,             // the glTF scene to show (reloads the file)
  EnvironmentLight,  // 1 on, 0 off
  ToneMap,           // a ToneMap, as its number
  Exposure,          // EV, within +-kMaxExposure
  Shading,           // a Shading, as its number
  Background,        // a BackgroundKind, as its number
  RotationMode,      // what a left drag does: a RotationMode, as its number (--rotation, recorded at the start)
  Pick,              // x, y: a click's pick at those window coordinates (recorded live; a replay picks from it)
  NodeHidden,        // node, 1 hides it (and its subtree), 0 shows it again (the outline's toggle)
  IsolatedNode,      // the node whose subtree alone is drawn, -1 every node (the outline's isolate)
  FramedNode,        // the node whose subtree the view is fitted to, -1 the whole model (the outline's frame)
};
inline constexpr int kViewerControlCount = static_cast<int>(ViewerControl::FramedNode) + 1;

// The name a recording gives a control ("animation-time"), and back.
const char* controlName(ViewerControl control);
std::optional<ViewerControl> controlNamed(std::string_view name);
// How many of InputEvent::values the control uses (4 for Orientation, 2 for Pick and NodeHidden, else 1).
int controlArity(ViewerControl control);
InputEvent controlEvent(ViewerControl control, double value);
InputEvent orientationEvent(const glm::quat& orientation);
InputEvent pickEvent(double x, double y);

}  // namespace quatview
