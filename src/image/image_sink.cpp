#include "image/image_sink.h"

#include <cctype>
#include <functional>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "image/pfm.h"
#include "image/png.h"
#include "image/webp_animation.h"

namespace quatview {

void writingImage(const std::string& path, const std::function<void()>& write) {
  try {
    write();
  } catch (const ImageError& e) {
    throw SystemError(path + ": cannot write: " + e.what());
  }
}

ImageFormat imageFormat(const std::string& path) {
  std::string lower = path;
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto endsWith = [&](const std::string& suffix) {
    return lower.size() >= suffix.size() && lower.compare(lower.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (endsWith(".pfm")) return ImageFormat::Pfm;
  if (endsWith(".webp")) return ImageFormat::Webp;
  return ImageFormat::Png;
}

void writeImage(const std::string& path, const Image& image) {
  writingImage(path, [&] {
    if (path == kStandardStream)
      writeStandardOutput(encodePng(image));  // SystemError when the write fails
    else if (imageFormat(path) == ImageFormat::Webp)
      writeFileAtomically(path, encodeWebp(image));
    else
      writePng(path, image);
  });
}

void writeImage(const std::string& path, const FloatImage& image) {
  writingImage(path, [&] {
    if (path == kStandardStream)
      writeStandardOutput(encodePng16(image));
    else if (imageFormat(path) == ImageFormat::Webp)
      throw std::invalid_argument("a float image has no WebP form");
    else if (imageFormat(path) == ImageFormat::Pfm)
      writePfm(path, image);
    else
      writePng16(path, image);
  });
}

void writeImage(const std::string& path, WebpAnimationWriter& writer) {
  writingImage(path, [&] { writeFileAtomically(path, writer.finish()); });
}

std::string oneImageOnStandardOutput(int frames) {
  return "- (standard output) takes one image, and this sequence has " + std::to_string(frames) +
         " frames; give a pattern such as frame_%04d.png";
}

}  // namespace quatview
