# quatview_scene: the engine-neutral Scene (plain structs linked by index), its geometry helpers, the Pose
# and the animations that write it. Nothing here reads a file: src/gltf builds a Scene from glTF.
quatview_layer(scene
  SOURCES scene.cpp geometry.cpp pose.cpp node_visibility.cpp animation.cpp animation_pointer.cpp
  DEPENDS core)
