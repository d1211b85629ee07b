#pragma once
// Where an image goes, by its path: the one place that decides format, atomicity and standard output for
// every image quatview writes (render's single images, sequences and batches through PngWriteQueue,
// compare's diff, the window's screenshots, the animated WebP). "-" is standard output: the image is encoded whole in
// memory and written complete or not at all. Any other path is a file written through an AtomicFile (core/files.h), its
// format by its extension (imageFormat).
#include <functional>
#include <string>

#include "image/float_image.h"
#include "image/image.h"

namespace quatview {

class WebpAnimationWriter;  // webp_animation.h

enum class ImageFormat { Png, Pfm, Webp };

// Pfm for a name ending in ".pfm", Webp for ".webp" (any case), Png for any other name and for "-".
ImageFormat imageFormat(const std::string& path);

// Writes an 8-bit image as an RGBA8 PNG (writePng, png.h), or a lossless WebP for a .webp path, to `path`
// or standard output (always PNG). Throws SystemError
// "PATH: cannot write: <reason>" (exit 3) for a failed encode or write, InputError for a target that is
// not a regular file or has no folder, SystemError for a temporary that cannot be made or renamed; on
// every failure the previous target is kept as it was.
void writeImage(const std::string& path, const Image& image);

// Writes a float image as its path's format: a PFM (writePfm, pfm.h: 1 or 3 channels) or a 16-bit PNG
// (writePng16, png.h: 1-4 channels), to a file, or a 16-bit PNG to standard output. Throws like the
// writeImage above, and std::invalid_argument for a PFM of 2 or 4 channels or a .webp path.
void writeImage(const std::string& path, const FloatImage& image);

// Writes the animation `writer` holds (its frames encoded as they were added) as the animated WebP file
// `path`, through an AtomicFile. Throws like the writeImage above.
void writeImage(const std::string& path, WebpAnimationWriter& writer);

// Runs `write`, a step of writing the image `path`, and throws an encoder's failure (ImageError) in it as
// the system's (the image was valid, the output refused it): SystemError "PATH: cannot write: <reason>",
// the wording of every writeImage; for the steps done before (an animation's frames encoded as they draw).
void writingImage(const std::string& path, const std::function<void()>& write);

// Why "-" cannot take a sequence of `frames` images (frames > 1), for an InputError on -o.
std::string oneImageOnStandardOutput(int frames);

}  // namespace quatview
