#pragma once
// The scene outline, GL-free: the node tree of the scene shown, each node with what it carries (mesh,
// camera, light, skin, instances), and the materials with the primitives drawn with them. Built once per
// model (and material variant) for the HUD's outline panel (window/hud_outline.h); what the outline
// changes is the view's hiddenNodes and isolatedNode (render/view_settings.h, drawn by
// scene/node_visibility.h) and the framed node (ViewerController::framedNode).
#include <cstddef>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace quatview {

// One node of the scene shown.
struct OutlineNode {
  int node = -1;              // index into Scene::nodes
  int parent = -1;            // -1 for a root of the scene shown
  std::vector<int> children;  // node indices, in the file's order
  int depth = 0;              // 0 for a root
  std::string label;          // "3 wheel" (index, then the name when it has one)
  std::string carries;        // "mesh 1 tyre (2 primitives), skin 0 rig", "" for a bare transform
  int mesh = -1, camera = -1, light = -1, skin = -1;
  std::size_t instances = 0;  // EXT_mesh_gpu_instancing copies, 0 when not instanced
  bool meshBelow = false;     // a mesh is drawn in its subtree (itself included): it can be framed
};

// A primitive drawn with a material: which node draws it, of which mesh.
struct MaterialUse {
  int node = -1, mesh = -1, primitive = -1;
};

// A material of the scene shown and its users; `material` -1 is glTF's default material.
struct OutlineMaterial {
  int material = -1;
  std::string label;  // "2 rubber", "default"
  std::vector<MaterialUse> uses;
};

struct SceneOutline {
  int variant = -1;                        // the material variant the materials are listed for
  std::vector<int> roots;                  // of the scene shown
  std::vector<OutlineNode> nodes;          // one per Scene::nodes entry; node -1 for those not shown
  std::vector<int> order;                  // the nodes shown, depth first, parents before children
  std::vector<OutlineMaterial> materials;  // in material order, the default material last; only used ones

  bool shown(int node) const {
    return node >= 0 && static_cast<std::size_t>(node) < nodes.size() &&
           nodes[static_cast<std::size_t>(node)].node >= 0;
  }
  // The nodes above `node`, its root first (empty for a root or a node not shown).
  std::vector<int> ancestors(int node) const;
};

// The outline of `scene` with its materials as `variant` draws them (-1 the primitives' own).
SceneOutline buildOutline(const Scene& scene, int variant = -1);

// "3 wheel": a node's index and its name; "default" for material -1.
std::string nodeLabel(const Scene& scene, int node);
std::string materialLabel(const Scene& scene, int material);

}  // namespace quatview
