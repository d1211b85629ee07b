#include "gltf/extensions.h"

#include "core/doc_block.h"

namespace quatview {

const ExtensionInfo* drawnExtension(const std::string& name) {
  for (const ExtensionInfo& e : kDrawnExtensions)
    if (name == e.name) return &e;
  return nullptr;
}

std::string drawnExtensionsMarkdown() {
  std::string text;
  for (const ExtensionInfo& e : kDrawnExtensions)
    text += std::string("- `") + e.name + "`: " + e.what + (e.decoded ? " (`decoded` in `info`)" : "") + "\n";
  return text;
}

std::string withDrawnExtensions(const std::string& text) {
  return withDocBlock(text, "drawn-extensions", drawnExtensionsMarkdown());
}

}  // namespace quatview
