#include "viewer/viewer_keys.h"

#include <iterator>
#include <stdexcept>
#include <vector>

#include "core/doc_block.h"

namespace quatview {
namespace {

struct KeyNaming {
  Key key;
  const char* name;
};
constexpr KeyNaming kKeyNames[] = {{Key::Space, "Space"},
                                   {Key::Digit1, "1"},
                                   {Key::Digit3, "3"},
                                   {Key::Digit7, "7"},
                                   {Key::Digit9, "9"},
                                   {Key::LeftBracket, "["},
                                   {Key::RightBracket, "]"},
                                   {Key::A, "A"},
                                   {Key::B, "B"},
                                   {Key::C, "C"},
                                   {Key::D, "D"},
                                   {Key::E, "E"},
                                   {Key::F, "F"},
                                   {Key::G, "G"},
                                   {Key::H, "H"},
                                   {Key::I, "I"},
                                   {Key::K, "K"},
                                   {Key::L, "L"},
                                   {Key::M, "M"},
                                   {Key::N, "N"},
                                   {Key::O, "O"},
                                   {Key::P, "P"},
                                   {Key::Q, "Q"},
                                   {Key::R, "R"},
                                   {Key::S, "S"},
                                   {Key::T, "T"},
                                   {Key::V, "V"},
                                   {Key::W, "W"},
                                   {Key::X, "X"},
                                   {Key::Y, "Y"},
                                   {Key::Z, "Z"},
                                   {Key::Escape, "Esc"},
                                   {Key::Backspace, "Backspace"},
                                   {Key::Right, "Right"},
                                   {Key::Left, "Left"},
                                   {Key::PageUp, "Page Up"},
                                   {Key::PageDown, "Page Down"},
                                   {Key::Keypad1, "Keypad 1"},
                                   {Key::Keypad3, "Keypad 3"},
                                   {Key::Keypad7, "Keypad 7"},
                                   {Key::Keypad9, "Keypad 9"},
                                   {Key::LeftShift, "Left Shift"},
                                   {Key::RightShift, "Right Shift"}};
static_assert(std::size(kKeyNames) == std::size(kKeys), "a name for every Key");

constexpr int bitCount(int bits) {
  int n = 0;
  for (; bits != 0; bits &= bits - 1) ++n;
  return n;
}

// The table binds every command, and no key and modifiers twice.
constexpr bool everyCommandBound() {
  for (int c = 0; c < kKeyCommandCount; ++c) {
    bool bound = false;
    for (const KeyBinding& b : kKeyBindings) bound = bound || static_cast<int>(b.command) == c;
    if (!bound) return false;
  }
  return true;
}
constexpr bool noBindingTwice() {
  for (std::size_t i = 0; i < std::size(kKeyBindings); ++i)
    for (std::size_t j = i + 1; j < std::size(kKeyBindings); ++j)
      if (kKeyBindings[i].key == kKeyBindings[j].key && kKeyBindings[i].mods == kKeyBindings[j].mods) return false;
  return true;
}
static_assert(everyCommandBound(), "a key for every KeyCommand");
static_assert(noBindingTwice(), "one command per key and modifiers");
static_assert(presetOf(KeyCommand::ViewFront) == ViewPreset::Front &&
                  presetOf(KeyCommand::ViewBack) == ViewPreset::Back &&
                  presetOf(KeyCommand::ViewLeft) == ViewPreset::Left &&
                  presetOf(KeyCommand::ViewRight) == ViewPreset::Right &&
                  presetOf(KeyCommand::ViewTop) == ViewPreset::Top &&
                  presetOf(KeyCommand::ViewBottom) == ViewPreset::Bottom &&
                  presetOf(KeyCommand::ViewIso) == ViewPreset::Iso,
              "the preset commands in ViewPreset's order");

// One line of the list: what the user does, what it does. Consecutive bindings with one help share it.
struct ControlLine {
  std::string input, help;
};
std::vector<ControlLine> controlLines() {
  std::vector<ControlLine> lines;
  for (const PointerControl& p : kPointerControls) lines.push_back({p.input, p.help});
  for (std::size_t i = 0; i < std::size(kKeyBindings); ++i) {
    const KeyBinding& b = kKeyBindings[i];
    if (i > 0 && std::string(kKeyBindings[i - 1].help) == b.help)
      lines.back().input += ", " + keyLabel(b);
    else
      lines.push_back({keyLabel(b), b.help});
  }
  return lines;
}

}  // namespace

const KeyBinding* bindingFor(Key key, int mods) {
  const KeyBinding* best = nullptr;
  for (const KeyBinding& b : kKeyBindings)
    if (b.key == key && (b.mods & ~mods) == 0 && (!best || bitCount(b.mods) > bitCount(best->mods))) best = &b;
  return best;
}

const char* keyName(Key key) {
  for (const KeyNaming& k : kKeyNames)
    if (k.key == key) return k.name;
  return "";
}

std::string keyLabel(const KeyBinding& binding) {
  std::string label;
  if (binding.mods & kModControl) label += "Ctrl+";
  if (binding.mods & kModAlt) label += "Alt+";
  if (binding.mods & kModSuper) label += "Super+";
  if (binding.mods & kModShift) label += "Shift+";
  return label + keyName(binding.key);
}

std::string commandKeyLabel(KeyCommand command) {
  for (const KeyBinding& b : kKeyBindings)
    if (b.command == command) return keyLabel(b);
  return "";
}

std::string viewerControlsText() {
  constexpr std::size_t kColumn = 16;  // where the help starts; a longer input is followed by two spaces
  std::string text;
  for (const ControlLine& line : controlLines()) {
    const std::string input = line.input.rfind("+ ", 0) == 0 ? "  " + line.input : line.input;
    text += input + std::string(input.size() + 2 > kColumn ? 2 : kColumn - input.size(), ' ') + line.help + "\n";
  }
  return text;
}

std::string viewerControlsMarkdown() {
  std::string text = "| input | does |\n| --- | --- |\n";
  for (const ControlLine& line : controlLines()) text += "| " + line.input + " | " + line.help + " |\n";
  return text;
}

std::string withViewerControls(const std::string& text) {
  return withDocBlock(text, "viewer-controls", viewerControlsMarkdown());
}

namespace {
const std::string& controlsText() {
  static const std::string text = viewerControlsText();
  return text;
}
}  // namespace

const char* const kViewerControls = controlsText().c_str();

}  // namespace quatview
