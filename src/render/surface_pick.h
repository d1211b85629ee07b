#pragma once
// What is drawn at one pixel (Renderer::pick): the node, mesh, primitive, material, instance and
// triangle, and the surface point and normal there, in the scene's and the mesh's coordinates. GL-free.
#include <glm/glm.hpp>

namespace quatview {

struct SurfacePick {
  int node = -1;                // the node whose mesh is drawn there
  int mesh = -1;                // the node's mesh
  int primitive = -1;           // into the mesh's primitives
  int material = -1;            // into the scene's materials after the variant; -1 glTF's default material
  int instance = -1;            // EXT_mesh_gpu_instancing: the node's instance; -1 a node without instances
  int triangle = -1;            // the draw's triangle (gl_PrimitiveID: its index in the primitive's index order)
  glm::vec3 world{0.0f};        // the surface point in scene space (before the orientation), as drawn
  glm::vec3 model{0.0f};        // the same point in the mesh's own space (after morph targets, before skinning)
  glm::vec3 normal{0.0f};       // unit normal in scene space, facing the viewer
  glm::vec3 modelNormal{0.0f};  // unit normal in the mesh's space, facing the viewer
  float depth = 0.0f;           // distance in front of the camera along its view direction, scene units
};

}  // namespace quatview
