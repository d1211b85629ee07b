#include "viewer/scene_outline.h"

#include <map>

namespace quatview {
namespace {

std::string indexed(int index, const std::string& name) {
  return std::to_string(index) + (name.empty() ? "" : " " + name);
}

template <typename T>
std::string named(const char* kind, const std::vector<T>& items, int index) {
  const std::string name =
      index >= 0 && static_cast<std::size_t>(index) < items.size() ? items[static_cast<std::size_t>(index)].name : "";
  return std::string(kind) + " " + indexed(index, name);
}

std::string carriedBy(const Scene& scene, const Node& node) {
  std::string text;
  const auto add = [&](const std::string& part) { text += (text.empty() ? "" : ", ") + part; };
  if (node.mesh >= 0) {
    const std::size_t primitives = static_cast<std::size_t>(node.mesh) < scene.meshes.size()
                                       ? scene.meshes[static_cast<std::size_t>(node.mesh)].primitives.size()
                                       : 0;
    add(named("mesh", scene.meshes, node.mesh) + " (" + std::to_string(primitives) +
        (primitives == 1 ? " primitive)" : " primitives)"));
  }
  if (node.skin >= 0) add(named("skin", scene.skins, node.skin));
  if (node.camera >= 0) add(named("camera", scene.cameras, node.camera));
  if (node.light >= 0) add(named("light", scene.lights, node.light));
  if (!node.instances.empty()) add(std::to_string(node.instances.size()) + " instances");
  return text;
}

}  // namespace

std::string nodeLabel(const Scene& scene, int node) {
  return indexed(node, scene.nodes[static_cast<std::size_t>(node)].name);
}

std::string materialLabel(const Scene& scene, int material) {
  return material < 0 ? "default" : indexed(material, scene.materials[static_cast<std::size_t>(material)].name);
}

std::vector<int> SceneOutline::ancestors(int node) const {
  std::vector<int> path;
  if (!shown(node)) return path;
  for (int n = nodes[static_cast<std::size_t>(node)].parent; n >= 0; n = nodes[static_cast<std::size_t>(n)].parent)
    path.insert(path.begin(), n);
  return path;
}

SceneOutline buildOutline(const Scene& scene, int variant) {
  SceneOutline outline;
  outline.variant = variant;
  outline.roots = scene.roots;
  outline.order = scene.traversal;
  outline.nodes.resize(scene.nodes.size());
  // The traversal puts parents before children: depth from the parent, and a mesh below marked upwards
  // after (children after parents, so a reverse pass sees every child before its parent).
  for (int n : scene.traversal) {
    const Node& node = scene.nodes[static_cast<std::size_t>(n)];
    OutlineNode& row = outline.nodes[static_cast<std::size_t>(n)];
    row.node = n;
    row.parent = node.parent;
    row.children = node.children;
    row.depth = node.parent >= 0 ? outline.nodes[static_cast<std::size_t>(node.parent)].depth + 1 : 0;
    row.label = nodeLabel(scene, n);
    row.carries = carriedBy(scene, node);
    row.mesh = node.mesh;
    row.camera = node.camera;
    row.light = node.light;
    row.skin = node.skin;
    row.instances = node.instances.size();
    row.meshBelow = node.mesh >= 0;
  }
  for (auto n = scene.traversal.rbegin(); n != scene.traversal.rend(); ++n) {
    const OutlineNode& row = outline.nodes[static_cast<std::size_t>(*n)];
    if (row.meshBelow && row.parent >= 0) outline.nodes[static_cast<std::size_t>(row.parent)].meshBelow = true;
  }
  // The materials as drawn: every primitive of every drawn node, once per node that draws it.
  std::map<int, std::vector<MaterialUse>> uses;
  for (int n : scene.drawnNodes) {
    const int mesh = scene.nodes[static_cast<std::size_t>(n)].mesh;
    const std::vector<Primitive>& primitives = scene.meshes[static_cast<std::size_t>(mesh)].primitives;
    for (std::size_t p = 0; p < primitives.size(); ++p)
      uses[primitives[p].materialIn(variant)].push_back({n, mesh, static_cast<int>(p)});
  }
  for (auto& [material, users] : uses)
    if (material >= 0) outline.materials.push_back({material, materialLabel(scene, material), std::move(users)});
  if (const auto defaults = uses.find(-1); defaults != uses.end())
    outline.materials.push_back({-1, materialLabel(scene, -1), std::move(defaults->second)});
  return outline;
}

}  // namespace quatview
