// Float images (1-4 channels), for the renderer's measuring modes (object-space coordinates 0-1, linear
// depth in scene units); their files are PFM (pfm.h, exact 32-bit floats) and 16-bit PNG (png.h).
#pragma once

#include <vector>

#include "image/image.h"  // ImageError, kMaxImageDimension

namespace quatview {

// Rows top first, tightly packed, `channels` floats per pixel (e.g. 1 = depth, 3 = RGB, 4 = RGBA).
struct FloatImage {
  int width = 0;            // pixels, >= 0
  int height = 0;           // pixels, >= 0
  int channels = 4;         // floats per pixel, 1-4
  std::vector<float> data;  // width*height*channels floats

  FloatImage() = default;
  // A w x h image of c channels, every value 0.0f; throws std::invalid_argument if w or h < 0 or c is not 1-4.
  FloatImage(int w, int h, int c);

  // Pointer to the `channels` floats of pixel (x, y); 0 <= x < width, 0 <= y < height (0 = top row), unchecked.
  float* pixel(int x, int y);
  // Read-only pointer to the floats of pixel (x, y); same ranges as above.
  const float* pixel(int x, int y) const;
};

// Reverses the row order in place (GL reads rows bottom-up).
void flipRows(FloatImage& image);

}  // namespace quatview
