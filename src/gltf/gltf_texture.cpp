// Textures: RGBA8 pixels with their sampler.
#include <cstring>

#include "gltf/gltf_builder.h"

namespace quatview {
namespace {

// glTF's sampler numbers (OpenGL's enum values; the pre-pass refused any other; tinygltf gives -1 for an
// absent filter) as the Scene's types.
Filter filterOf(int gl, Filter absent) {
  switch (gl) {
    case 9728:
    case 9984:
    case 9986: return Filter::Nearest;  // NEAREST, NEAREST_MIPMAP_*
    case 9729:
    case 9985:
    case 9987: return Filter::Linear;  // LINEAR, LINEAR_MIPMAP_*
    default: return absent;
  }
}

std::optional<Filter> mipFilterOf(int gl, std::optional<Filter> absent) {
  switch (gl) {
    case 9728:
    case 9729: return std::nullopt;  // no mipmaps
    case 9984:
    case 9985: return Filter::Nearest;  // *_MIPMAP_NEAREST
    case 9986:
    case 9987: return Filter::Linear;  // *_MIPMAP_LINEAR
    default: return absent;
  }
}

Wrap wrapOf(int gl) {
  switch (gl) {
    case 33071: return Wrap::ClampToEdge;
    case 33648: return Wrap::MirroredRepeat;
    default: return Wrap::Repeat;  // 10497, and tinygltf's value for an absent wrap
  }
}

Sampler samplerOf(const tinygltf::Sampler& s) {
  const Sampler defaults;
  Sampler sampler;
  sampler.magFilter = filterOf(s.magFilter, defaults.magFilter);
  sampler.minFilter = filterOf(s.minFilter, defaults.minFilter);
  sampler.mipFilter = mipFilterOf(s.minFilter, defaults.mipFilter);
  sampler.wrapS = wrapOf(s.wrapS);
  sampler.wrapT = wrapOf(s.wrapT);
  return sampler;
}

}  // namespace
// `built`: the textures before `index`; one that shows the same image lends its pixels.
Texture buildTexture(BuildContext& ctx, int index, const std::vector<Texture>& built) {
  const tinygltf::Texture& source = ctx.model.textures[static_cast<std::size_t>(index)];
  const std::string where = indexed("textures", index);
  Texture texture;
  texture.name = source.name;
  if (source.sampler >= static_cast<int>(ctx.model.samplers.size()))
    fail(ctx, where + ".sampler", "sampler index " + std::to_string(source.sampler) + " is out of range");
  if (source.sampler >= 0) {
    const tinygltf::Sampler& s = ctx.model.samplers[source.sampler];
    texture.sampler = samplerOf(s);
  }
  if (source.source < 0) return texture;  // no image (e.g. an extension's only): drawn untextured
  if (source.source >= static_cast<int>(ctx.model.images.size()))
    fail(ctx, where + ".source", "image index " + std::to_string(source.source) + " is out of range");
  tinygltf::Image& image = ctx.model.images[source.source];
  const std::string imageWhere = indexed("images", source.source);
  if (ctx.imageTexture.empty()) ctx.imageTexture.assign(ctx.model.images.size(), -1);
  if (const int earlier = ctx.imageTexture[source.source]; earlier >= 0) {  // the image is converted already
    const Texture& first = built[static_cast<std::size_t>(earlier)];
    charge(ctx, Budget::ImageBytes, first.rgba.size(), where,
           "its RGBA copy of " + imageWhere + " (" + std::to_string(first.rgba.size()) + " bytes)");
    texture.width = first.width;
    texture.height = first.height;
    texture.rgba = first.rgba;
    return texture;
  }
  if (image.image.empty()) return texture;  // not decoded (the loader warned, naming the image): drawn without
  const int channels = image.component;
  const int bytesPerChannel = image.bits == 16 ? 2 : 1;
  if (image.width <= 0 || image.height <= 0 || channels < 1 || channels > 4 || (image.bits != 8 && image.bits != 16))
    fail(ctx, imageWhere, "could not be decoded");
  const std::size_t pixels = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  if (image.image.size() < pixels * static_cast<std::size_t>(channels * bytesPerChannel))
    fail(ctx, imageWhere, "decoded data is shorter than its size");
  const auto rgbaBytes = static_cast<std::uint64_t>(pixels) * 4;
  texture.width = image.width;
  texture.height = image.height;
  if (channels == 4 && bytesPerChannel == 1 && image.image.size() == rgbaBytes) {
    ctx.imageTexture[source.source] = index;
    texture.rgba = std::move(image.image);  // already RGBA8: no copy
    return texture;
  }
  charge(ctx, Budget::ImageBytes, rgbaBytes, where,
         "its RGBA copy of " + imageWhere + " (" + std::to_string(rgbaBytes) + " bytes)");
  ctx.imageTexture[source.source] = index;
  texture.rgba.resize(pixels * 4);
  for (std::size_t i = 0; i < pixels; ++i) {
    std::uint8_t c[4] = {0, 0, 0, 255};
    for (int k = 0; k < channels; ++k) {
      const std::size_t at = (i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(k)) * bytesPerChannel;
      if (bytesPerChannel == 1) {
        c[k] = image.image[at];
      } else {  // 16-bit samples are native uint16: keep the high byte
        std::uint16_t v;
        std::memcpy(&v, &image.image[at], 2);
        c[k] = static_cast<std::uint8_t>(v >> 8);
      }
    }
    if (channels <= 2) {  // grey or grey+alpha
      c[3] = channels == 2 ? c[1] : 255;
      c[1] = c[2] = c[0];
    }
    std::memcpy(&texture.rgba[i * 4], c, 4);
  }
  return texture;
}

}  // namespace quatview
