#pragma once
// The outline's choices of nodes from the command line (--hide, --isolate, --frame-node), resolved
// against the loaded scene by index or name, for render, view and verify alike.
#include <algorithm>
#include <string>

#include "cli/options.h"
#include "commands/selector.h"
#include "core/error.h"
#include "render/view_settings.h"
#include "scene/node_visibility.h"
#include "scene/pose.h"
#include "scene/scene.h"

namespace quatview {

// The node `selector` names for `flag`; InputError (exit 2) naming the file's nodes when it has no such
// node, or when the node is not part of the scene drawn.
inline int resolveNode(const std::string& path, const std::string& flag, const std::string& selector,
                       const Scene& scene) {
  const int node = resolveSelector(path, flag, selector, namesOf(scene.nodes), "node");
  if (std::find(scene.traversal.begin(), scene.traversal.end(), node) == scene.traversal.end())
    throw InputError(path, flag,
                     "node " + std::to_string(node) + " (\"" + selector + "\") is not in the scene drawn" +
                         (scene.sceneIndex >= 0 ? " (scene " + std::to_string(scene.sceneIndex) + ")" : ""));
  return node;
}

// --hide and --isolate into `view`; the --frame-node node, -1 when none is given.
inline int applyNodeChoices(const std::string& path, const NodeChoices& nodes, const Scene& scene, ViewSettings& view) {
  for (const std::string& hidden : nodes.hide) {
    const int node = resolveNode(path, "--hide", hidden, scene);
    if (std::find(view.hiddenNodes.begin(), view.hiddenNodes.end(), node) == view.hiddenNodes.end())
      view.hiddenNodes.push_back(node);
  }
  std::sort(view.hiddenNodes.begin(), view.hiddenNodes.end());
  if (!nodes.isolate.empty()) view.isolatedNode = resolveNode(path, "--isolate", nodes.isolate, scene);
  return nodes.frame.empty() ? -1 : resolveNode(path, "--frame-node", nodes.frame, scene);
}

// The framing of --frame-node's subtree at `pose`; InputError when no mesh is drawn under it.
inline Framing framedNodeFraming(const std::string& path, const Scene& scene, const Pose& pose, int node) {
  const Framing framing = poseFraming(scene, pose, subtreeNodes(scene, node));
  if (framing.bounds.empty())
    throw InputError(path, "--frame-node", "node " + std::to_string(node) + " has no mesh in its subtree to frame");
  return framing;
}

}  // namespace quatview
