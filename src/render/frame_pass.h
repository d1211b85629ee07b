#pragma once
// One frame's facts, decided once by Renderer::render() or renderMeasured() before anything is drawn
// and handed to every draw of the frame, and the shader variant of a draw, derived from its material,
// its primitive and the pass in one function (as Filament's gltfio derives a MaterialKey). Internal to
// the renderer.
#include "render/frame_lights.h"
#include "render/gpu_scene.h"
#include "render/shader_interface.h"
#include "render/view_camera.h"

namespace quatview {

struct FramePass {
  ViewCamera camera;
  FrameLights lights;          // the punctual lights, view space
  bool measuring = false;      // the measuring variant: Normals, Silhouette, Coordinates (and the wireframe's edges)
  bool debugViews = false;     // a mode other than Lit
  bool imageLight = false;     // the environment lights the model
  bool background = false;     // the environment is drawn behind the model
  bool blending = true;        // blended primitives blend over the others (false: the measuring target, all opaque)
  bool transparent = false;    // drawn over nothing (--background none): the target's alpha is coverage
  bool draftShading = false;   // a lit draft: the drag-time variant
  bool draftGeometry = false;  // a draft: the coarser index lists where a primitive has one
  bool grid = false;           // the ground grid (overlays.h)
  bool shadow = false;         // the contact shadow on the ground (ground_shadow.h)
  bool twoSided = false;       // every face drawn, whatever its material says (casting the shadow from below)
  bool wireframe = false;      // every triangle's edges over the picture (overlays.h)
  bool picking = false;        // with measuring: the pick pass (Renderer::pick), ids and mesh space as well

  bool punctualLights() const { return !lights.lights.empty(); }
  // The pass the wireframe's edges are drawn in: the measuring variant, whose fragment shader is the
  // cheapest (the blend sets the colour), a third of the lit one's cost; the geometry as the frame's.
  FramePass edges() const {
    FramePass pass = *this;
    pass.measuring = true;
    return pass;
  }
};

// The variant that draws `primitive` with `material` in `pass`; `skinned`: its node's joints move it.
// The features a draw cannot use are left out (shader_interface.h: such a key draws the same bytes).
VariantKey variantKey(const Material& material, const GpuPrimitive& primitive, bool skinned, bool instanced,
                      const FramePass& pass);

}  // namespace quatview
