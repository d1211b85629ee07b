#include "scene/node_visibility.h"

#include <algorithm>

namespace quatview {

std::vector<bool> shownNodes(const Scene& scene, const std::vector<int>& hidden, int isolated) {
  const std::size_t count = scene.nodes.size();
  std::vector<bool> isHidden(count, false), inside(count, isolated < 0), shown(count, false);
  for (int n : hidden)
    if (n >= 0 && static_cast<std::size_t>(n) < count) isHidden[static_cast<std::size_t>(n)] = true;
  if (isolated >= 0 && static_cast<std::size_t>(isolated) < count) inside[static_cast<std::size_t>(isolated)] = true;
  // Parents come before children in the traversal: what a parent is decides for its subtree.
  for (int n : scene.traversal) {
    const auto i = static_cast<std::size_t>(n);
    const int parent = scene.nodes[i].parent;
    if (parent >= 0) {
      const auto p = static_cast<std::size_t>(parent);
      inside[i] = inside[i] || inside[p];
      isHidden[i] = isHidden[i] || isHidden[p];
    }
    shown[i] = inside[i] && !isHidden[i];
  }
  return shown;
}

std::vector<bool> subtreeNodes(const Scene& scene, int node) { return shownNodes(scene, {}, node); }

}  // namespace quatview
