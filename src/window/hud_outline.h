#pragma once
// The HUD's scene outline (I): the node tree of the scene shown, each node with what it carries, and
// per node a visibility toggle ("shown"), "isolate" (only its subtree drawn; again: every node) and
// "frame" (the view fitted to its subtree); then the materials with the primitives drawn with them.
// What the user does comes back as Control events (NodeHidden, IsolatedNode, FramedNode), so it records
// and replays like a key and `render --hide/--isolate/--frame-node` draws the same picture.
#include <vector>

#include "render/view_settings.h"
#include "scene/scene.h"
#include "viewer/input_event.h"
#include "viewer/scene_outline.h"

namespace quatview {

class OutlinePanel {
 public:
  // The panel's contents, inside a panel the HUD began. `selectedNode` (-1 none) is highlighted, its
  // parents opened and scrolled to when it changes; `framedNode` is the node the view is fitted to.
  void draw(const Scene& scene, const SceneOutline& outline, const ViewSettings& view, int framedNode, int selectedNode,
            std::vector<InputEvent>& events);

 private:
  int revealed_ = -1;  // the selected node last opened and scrolled to
};

}  // namespace quatview
