#include "render/frame_pass.h"

#include <algorithm>

namespace quatview {

VariantKey variantKey(const Material& material, const GpuPrimitive& primitive, bool skinned, bool instanced,
                      const FramePass& pass) {
  const auto slots = material.slots();
  VariantKey key;
  key.measuring = pass.measuring;
  key.picking = pass.measuring && pass.picking;
  key.skinned = skinned;
  key.instanced = instanced;
  key.morphed = primitive.morphTargets > 0;
  // A slot without an image reads the white texture: it still counts.
  key.textures = std::any_of(slots.begin(), slots.end(), [](const TextureRef* slot) { return slot->present(); });
  key.lights = pass.punctualLights() && !pass.measuring;
  key.draft = pass.draftShading && !pass.measuring;
  key.debugViews = pass.debugViews && !pass.measuring;
  key.colors = (primitive.presentLocations & (1u << static_cast<unsigned>(AttributeLocation::Color0))) != 0;
  if (!pass.measuring && !pass.draftShading)
    for (const MaterialFeatureInfo& row : kMaterialFeatureInfo)
      if (material.has(row.feature)) key.features |= 1u << static_cast<unsigned>(row.feature);
  return key;
}

}  // namespace quatview
