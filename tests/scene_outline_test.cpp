// The scene outline's model (viewer/scene_outline.h), the visibility it drives (scene/node_visibility.h)
// and the viewer's outline state, on tests/outline/outline_model.py's file: a known tree with nested
// nodes, a shared mesh, a camera, a light, a skinned mesh, an instanced node and shared materials.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "gltf/gltf_loader.h"
#include "scene/node_visibility.h"
#include "viewer/scene_outline.h"
#include "viewer/viewer.h"

namespace quatview {
namespace {

const Scene& outlineScene() {
  static const LoadedScene loaded = loadGltf(QUATVIEW_OUTLINE_MODEL);
  return loaded.scene;
}

std::vector<int> shownList(const std::vector<bool>& shown) {
  std::vector<int> nodes;
  for (std::size_t n = 0; n < shown.size(); ++n)
    if (shown[n]) nodes.push_back(static_cast<int>(n));
  return nodes;
}

TEST(SceneOutline, TheTreeIsTheFilesInDepthFirstOrder) {
  const SceneOutline outline = buildOutline(outlineScene());
  EXPECT_EQ(outline.roots, (std::vector<int>{0, 6, 8, 9}));
  EXPECT_EQ(outline.order, (std::vector<int>{0, 1, 3, 4, 2, 5, 6, 7, 8, 9}));
  ASSERT_EQ(outline.nodes.size(), 11u);
  const std::vector<int> depths{0, 1, 1, 2, 2, 1, 0, 1, 0, 0};
  const std::vector<int> parents{-1, 0, 0, 1, 1, 0, -1, 6, -1, -1};
  for (int n = 0; n < 10; ++n) {
    EXPECT_EQ(outline.nodes[n].node, n);
    EXPECT_EQ(outline.nodes[n].depth, depths[n]) << n;
    EXPECT_EQ(outline.nodes[n].parent, parents[n]) << n;
  }
  EXPECT_EQ(outline.nodes[0].children, (std::vector<int>{1, 2, 5}));
  EXPECT_EQ(outline.nodes[1].children, (std::vector<int>{3, 4}));
  EXPECT_FALSE(outline.shown(10));  // "spare" is in no scene
  EXPECT_FALSE(outline.shown(11));
  EXPECT_FALSE(outline.shown(-1));
  EXPECT_EQ(outline.ancestors(4), (std::vector<int>{0, 1}));
  EXPECT_EQ(outline.ancestors(7), (std::vector<int>{6}));
  EXPECT_TRUE(outline.ancestors(0).empty());
  EXPECT_TRUE(outline.ancestors(10).empty());
}

TEST(SceneOutline, EachNodeSaysWhatItCarries) {
  const SceneOutline outline = buildOutline(outlineScene());
  const auto& nodes = outline.nodes;
  EXPECT_EQ(nodes[4].label, "4 wheel_r");
  EXPECT_EQ(nodes[3].mesh, 1);
  EXPECT_EQ(nodes[4].mesh, 1);  // the shared mesh
  EXPECT_EQ(nodes[4].carries, "mesh 1 wheel (1 primitive)");
  EXPECT_EQ(nodes[2].camera, 0);
  EXPECT_EQ(nodes[2].carries, "camera 0 chase");
  EXPECT_EQ(nodes[5].light, 0);
  EXPECT_EQ(nodes[5].carries, "mesh 2 bulb (2 primitives), light 0 headlight");
  EXPECT_EQ(nodes[8].skin, 0);
  EXPECT_EQ(nodes[8].carries, "mesh 3 arm (1 primitive), skin 0 rig");
  EXPECT_EQ(nodes[9].instances, 3u);
  EXPECT_EQ(nodes[9].carries, "mesh 4 peg (1 primitive), 3 instances");
  EXPECT_EQ(nodes[1].carries, "");  // a bare transform
  EXPECT_EQ(nodes[6].carries, "");  // a joint
  // What can be framed: a mesh in the subtree.
  const std::vector<bool> below{true, true, false, true, true, true, false, false, true, true};
  for (int n = 0; n < 10; ++n) EXPECT_EQ(nodes[n].meshBelow, below[n]) << n;
}

TEST(SceneOutline, MaterialsListThePrimitivesDrawnWithThem) {
  const SceneOutline outline = buildOutline(outlineScene());
  ASSERT_EQ(outline.materials.size(), 3u);  // no primitive draws the default material
  const auto uses = [&](std::size_t m) {
    std::vector<std::vector<int>> list;
    for (const MaterialUse& use : outline.materials[m].uses) list.push_back({use.node, use.mesh, use.primitive});
    return list;
  };
  EXPECT_EQ(outline.materials[0].label, "0 paint");
  EXPECT_EQ(uses(0), (std::vector<std::vector<int>>{{0, 0, 0}, {5, 2, 0}}));  // shared by two meshes
  EXPECT_EQ(outline.materials[1].label, "1 rubber");
  EXPECT_EQ(uses(1), (std::vector<std::vector<int>>{{3, 1, 0}, {4, 1, 0}, {9, 4, 0}}));  // a mesh drawn twice
  EXPECT_EQ(outline.materials[2].label, "2 glass");
  EXPECT_EQ(uses(2), (std::vector<std::vector<int>>{{5, 2, 1}, {8, 3, 0}}));
}

TEST(NodeVisibility, AHiddenNodeHidesItsSubtreeAndIsolatingKeepsOneSubtree) {
  const Scene& scene = outlineScene();
  const std::vector<int> all{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_EQ(shownList(shownNodes(scene, {}, -1)), all);  // 10 is in no scene
  EXPECT_EQ(shownList(shownNodes(scene, {1}, -1)), (std::vector<int>{0, 2, 5, 6, 7, 8, 9}));
  EXPECT_EQ(shownList(shownNodes(scene, {0, 8}, -1)), (std::vector<int>{6, 7, 9}));
  EXPECT_EQ(shownList(shownNodes(scene, {}, 1)), (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(shownList(shownNodes(scene, {5, 1}, 0)), (std::vector<int>{0, 2}));
  EXPECT_EQ(shownList(shownNodes(scene, {4}, 4)), (std::vector<int>{}));
  EXPECT_EQ(shownList(shownNodes(scene, {-3, 99}, -1)), all);  // indices the file lacks are ignored
  EXPECT_EQ(shownList(shownNodes(scene, {}, 10)), (std::vector<int>{}));
  EXPECT_EQ(shownList(subtreeNodes(scene, 6)), (std::vector<int>{6, 7}));
}

InputEvent control(ViewerControl c, double a, double b = 0) {
  InputEvent e = controlEvent(c, a);
  e.values[1] = b;
  return e;
}

TEST(ViewerOutline, ControlsHideIsolateAndFrameNodesOfTheOpenModel) {
  ViewerController viewer(ViewSettings{}, 640, 480);
  viewer.openModel(outlineScene(), -1);
  EXPECT_TRUE(viewer.handle(control(ViewerControl::NodeHidden, 4, 1)));
  EXPECT_TRUE(viewer.handle(control(ViewerControl::NodeHidden, 1, 1)));
  EXPECT_FALSE(viewer.handle(control(ViewerControl::NodeHidden, 1, 1)));  // already hidden
  EXPECT_EQ(viewer.view().hiddenNodes, (std::vector<int>{1, 4}));
  EXPECT_TRUE(viewer.handle(control(ViewerControl::NodeHidden, 4, 0)));
  EXPECT_EQ(viewer.view().hiddenNodes, (std::vector<int>{1}));
  EXPECT_FALSE(viewer.handle(control(ViewerControl::NodeHidden, 11, 1)));  // no such node
  EXPECT_FALSE(viewer.handle(control(ViewerControl::NodeHidden, 2.5, 1)));
  EXPECT_TRUE(viewer.handle(control(ViewerControl::IsolatedNode, 0)));
  EXPECT_EQ(viewer.view().isolatedNode, 0);
  EXPECT_FALSE(viewer.handle(control(ViewerControl::IsolatedNode, 11)));
  EXPECT_EQ(viewer.view().isolatedNode, 0);
  EXPECT_TRUE(viewer.handle(control(ViewerControl::FramedNode, 8)));
  EXPECT_EQ(viewer.framedNode(), 8);
  EXPECT_EQ(viewer.view().zoom, 1.0f);
  // F frames the whole model again; the hidden and isolated nodes stay.
  InputEvent f;
  f.type = InputType::Key;
  f.key = Key::F;
  f.action = ButtonAction::Press;
  EXPECT_TRUE(viewer.handle(f));
  EXPECT_EQ(viewer.framedNode(), -1);
  EXPECT_EQ(viewer.view().hiddenNodes, (std::vector<int>{1}));
  // I shows and hides the outline.
  InputEvent i = f;
  i.key = Key::I;
  EXPECT_FALSE(viewer.outlineVisible());
  EXPECT_TRUE(viewer.handle(i));
  EXPECT_TRUE(viewer.outlineVisible());
  // Another model starts with everything shown.
  viewer.setNodeChoices({3, 99, 3, -1}, 42, 5);
  EXPECT_EQ(viewer.view().hiddenNodes, (std::vector<int>{3}));
  EXPECT_EQ(viewer.view().isolatedNode, -1);
  EXPECT_EQ(viewer.framedNode(), 5);
  viewer.openModel(outlineScene(), -1);
  EXPECT_TRUE(viewer.view().hiddenNodes.empty());
  EXPECT_EQ(viewer.view().isolatedNode, -1);
  EXPECT_EQ(viewer.framedNode(), -1);
}

TEST(ViewerOutline, TheControlsRecordByName) {
  EXPECT_STREQ(controlName(ViewerControl::NodeHidden), "node-hidden");
  EXPECT_EQ(controlArity(ViewerControl::NodeHidden), 2);
  EXPECT_EQ(controlNamed("isolated-node"), ViewerControl::IsolatedNode);
  EXPECT_EQ(controlNamed("framed-node"), ViewerControl::FramedNode);
}

}  // namespace
}  // namespace quatview
