#pragma once
// The viewer's controls as one table: every key binding (key, modifiers, command, help line) and every
// pointer gesture (help line only: the controller's handle() does the drag, pan, zoom and drop). The
// controller finds a key's command here (bindingFor); the help overlay, `view --help`, the man page
// (kViewerControls) and docs/CLI.md's list (viewerControlsMarkdown, checked by a test) are made from it.
#include <cstddef>
#include <string>

#include "core/view_presets.h"
#include "viewer/input_event.h"

namespace quatview {

// What a key does (ViewerController runs it).
enum class KeyCommand {
  ResetView,
  ResetDisplay,
  FrameModel,
  ViewFront,  // the view presets, in ViewPreset's order (presetOf)
  ViewBack,
  ViewLeft,
  ViewRight,
  ViewTop,
  ViewBottom,
  ViewIso,
  RotationMode,
  ToggleProjection,
  Screenshot,
  ScreenshotWithHud,
  SaveKeyframes,
  AddKeyframe,
  RemoveKeyframe,
  PlayKeyframes,
  LoopKeyframes,
  PlayAnimation,
  NextAnimation,
  AnimationBack,
  AnimationOn,
  NextCamera,
  NextVariant,
  NextScene,
  Grid,
  Shadow,
  Wireframe,
  EnvironmentLight,
  Background,
  ToneMap,
  ExposureDown,
  ExposureUp,
  NextShading,
  MeasureMode,
  OpenFile,
  NextModel,
  PreviousModel,
  Outline,
  Help,
  ClearSelection,
  Quit,
};
inline constexpr int kKeyCommandCount = static_cast<int>(KeyCommand::Quit) + 1;

struct KeyBinding {
  Key key;
  int mods;  // the kMod* bits it needs; more may be held (the binding that needs the most of them wins)
  KeyCommand command;
  const char* help;
};

// The view preset a command turns to (KeyCommand::ViewFront...ViewIso), and its help (the preset table's).
constexpr ViewPreset presetOf(KeyCommand command) {
  return static_cast<ViewPreset>(static_cast<int>(command) - static_cast<int>(KeyCommand::ViewFront));
}
constexpr bool isViewPreset(KeyCommand command) {
  return command >= KeyCommand::ViewFront && command <= KeyCommand::ViewIso;
}
constexpr const char* presetHelp(ViewPreset preset) { return kViewPresetInfo[static_cast<int>(preset)].help; }

// The help and docs list bindings in this order; consecutive ones with the same help share a line.
// The presets: the digits and the keypad as in Blender and F3D (1 front, 3 right, 7 top, Ctrl for the
// opposite side; 9 F3D's isometric view).
inline constexpr KeyBinding kKeyBindings[] = {
    {Key::R, 0, KeyCommand::ResetView, "reset orientation, zoom, pan and projection"},
    {Key::R, kModShift, KeyCommand::ResetDisplay,
     "reset the view and every display mode to how the window opened (shading, tone mapper, exposure, "
     "light, background, camera, variant, grid, shadow, wireframe, the drag's mode; closes help and outline, "
     "stops the keyframes)"},
    {Key::F, 0, KeyCommand::FrameModel, "frame the whole model (zoom and pan back, after a part was framed too)"},
    {Key::Digit1, 0, KeyCommand::ViewFront, presetHelp(ViewPreset::Front)},
    {Key::Keypad1, 0, KeyCommand::ViewFront, presetHelp(ViewPreset::Front)},
    {Key::Digit1, kModControl, KeyCommand::ViewBack, presetHelp(ViewPreset::Back)},
    {Key::Keypad1, kModControl, KeyCommand::ViewBack, presetHelp(ViewPreset::Back)},
    {Key::Digit3, 0, KeyCommand::ViewRight, presetHelp(ViewPreset::Right)},
    {Key::Keypad3, 0, KeyCommand::ViewRight, presetHelp(ViewPreset::Right)},
    {Key::Digit3, kModControl, KeyCommand::ViewLeft, presetHelp(ViewPreset::Left)},
    {Key::Keypad3, kModControl, KeyCommand::ViewLeft, presetHelp(ViewPreset::Left)},
    {Key::Digit7, 0, KeyCommand::ViewTop, presetHelp(ViewPreset::Top)},
    {Key::Keypad7, 0, KeyCommand::ViewTop, presetHelp(ViewPreset::Top)},
    {Key::Digit7, kModControl, KeyCommand::ViewBottom, presetHelp(ViewPreset::Bottom)},
    {Key::Keypad7, kModControl, KeyCommand::ViewBottom, presetHelp(ViewPreset::Bottom)},
    {Key::Digit9, 0, KeyCommand::ViewIso, presetHelp(ViewPreset::Iso)},
    {Key::Keypad9, 0, KeyCommand::ViewIso, presetHelp(ViewPreset::Iso)},
    {Key::A, 0, KeyCommand::RotationMode, "left drag: arcball / orbit (about the up axis, the up kept up; --rotation)"},
    {Key::O, 0, KeyCommand::ToggleProjection, "orthographic / perspective"},
    {Key::S, 0, KeyCommand::Screenshot, "save a screenshot PNG (path printed)"},
    {Key::K, 0, KeyCommand::AddKeyframe, "add the orientation as a keyframe (1 s after the last)"},
    {Key::Backspace, 0, KeyCommand::RemoveKeyframe, "remove the last keyframe"},
    {Key::Space, 0, KeyCommand::PlayKeyframes, "play / pause the keyframes (slerp)"},
    {Key::L, 0, KeyCommand::LoopKeyframes, "loop the keyframes on / off"},
    {Key::S, kModControl, KeyCommand::SaveKeyframes,
     "save the keyframes (--keyframes FILE, or quatview_keyframes.json)"},
    {Key::S, kModShift, KeyCommand::ScreenshotWithHud, "save a screenshot PNG with the HUD over it (path printed)"},
    {Key::P, 0, KeyCommand::PlayAnimation, "play / pause the file's animation (the first plays on open, looping)"},
    {Key::N, 0, KeyCommand::NextAnimation, "next animation of the file (after the last: none, the rest pose)"},
    {Key::Left, 0, KeyCommand::AnimationBack, "the file's animation 0.1 s back (pauses it)"},
    {Key::Right, 0, KeyCommand::AnimationOn, "the file's animation 0.1 s on (pauses it)"},
    {Key::C, 0, KeyCommand::NextCamera, "next camera of the file (after the last: the framing camera)"},
    {Key::V, 0, KeyCommand::NextVariant,
     "next material variant of the file (KHR_materials_variants; after the last: the primitives' own)"},
    {Key::G, kModShift, KeyCommand::NextScene, "next scene of the file (reloads it)"},
    {Key::G, 0, KeyCommand::Grid, "ground grid on / off (under the model, across its up axis)"},
    {Key::D, 0, KeyCommand::Shadow, "contact shadow on the ground on / off (drop shadow)"},
    {Key::W, 0, KeyCommand::Wireframe, "wireframe on / off (the triangles' edges over the model)"},
    {Key::E, 0, KeyCommand::EnvironmentLight, "image-based light on / off"},
    {Key::B, 0, KeyCommand::Background, "background: colour / blurred environment"},
    {Key::T, 0, KeyCommand::ToneMap, "next tone mapper (pbr-neutral, aces, none)"},
    {Key::LeftBracket, 0, KeyCommand::ExposureDown, "exposure -0.5 EV (down to -10)"},
    {Key::RightBracket, 0, KeyCommand::ExposureUp, "exposure +0.5 EV (up to +10)"},
    {Key::M, 0, KeyCommand::NextShading, "next shading: lit, then the debug views (base-color ... alpha)"},
    {Key::M, kModShift, KeyCommand::MeasureMode,
     "measure mode on / off: two clicks give the distance between the points (a third starts anew)"},
    {Key::O, kModControl, KeyCommand::OpenFile, "open a file: the file browser and the recent files"},
    {Key::PageDown, 0, KeyCommand::NextModel, "next .gltf or .glb of the model's folder (name order)"},
    {Key::PageUp, 0, KeyCommand::PreviousModel, "previous .gltf or .glb of the model's folder"},
    {Key::I, 0, KeyCommand::Outline, "the scene outline on / off: the nodes (hide, isolate, frame), the materials"},
    {Key::H, 0, KeyCommand::Help, "the help overlay (this list)"},
    {Key::Escape, 0, KeyCommand::ClearSelection, "clear the selection and measurement; with nothing selected, quit"},
    {Key::Q, 0, KeyCommand::Quit, "quit"},
};

// What the pointer does, listed before the keys.
struct PointerControl {
  const char* input;  // "left drag"; a leading "+ " qualifies the line before
  const char* help;
};
inline constexpr PointerControl kPointerControls[] = {
    {"left drag", "rotate (Shoemake arcball; orbit with A or --rotation orbit)"},
    {"+ hold X/Y/Z", "arcball: about the view's x, y or z axis only"},
    {"+ hold Shift", "arcball: about the nearest of the three"},
    {"left click", "pick: select the part under the cursor (outlined, in the HUD, a JSON line on stdout)"},
    {"right/middle drag", "pan"},
    {"scroll", "zoom (dolly)"},
    {"drop a .gltf/.glb", "open it (one that fails to load is shown; the model before stays)"},
};

// The binding a press of `key` with `mods` held runs, or nullptr.
const KeyBinding* bindingFor(Key key, int mods);
// "Page Down", "[", "Esc"; "" for a key that is not a Key.
const char* keyName(Key key);
// "Ctrl+S", "Shift+G", "R".
std::string keyLabel(const KeyBinding& binding);
// The label of the first key bound to `command` ("M" for NextShading).
std::string commandKeyLabel(KeyCommand command);

// The controls as text, one per line ("R               reset orientation, ..."), and as docs/CLI.md's
// Markdown table.
std::string viewerControlsText();
std::string viewerControlsMarkdown();
// `text` with the block between "<!-- viewer-controls -->" and "<!-- /viewer-controls -->" replaced by
// viewerControlsMarkdown(); throws std::invalid_argument when the markers are missing.
std::string withViewerControls(const std::string& text);

// The controls, as listed by `quatview view --help`, the man page and the help overlay (H): viewerControlsText().
extern const char* const kViewerControls;

}  // namespace quatview
