#pragma once
// Which nodes' meshes are drawn when the outline hides some (a hidden node hides its subtree) or
// isolates one (only its subtree is drawn). Read by the renderer, the outline and `--frame-node`'s
// framing; nothing else about the scene changes (its framing, lights and cameras stay).
#include <vector>

#include "scene/scene.h"

namespace quatview {

// Per node of `scene`: inside the isolated node's subtree (every node of the drawn scene when
// `isolated` < 0) and neither a hidden node nor below one. Nodes outside the drawn scene are false;
// indices `scene` does not have are ignored.
std::vector<bool> shownNodes(const Scene& scene, const std::vector<int>& hidden, int isolated);

// Every node of the subtree under `node` (itself included), for a frame of that part.
std::vector<bool> subtreeNodes(const Scene& scene, int node);

}  // namespace quatview
