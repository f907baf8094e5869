// Bitmap decoding (stb_image: PNG, PGM/PPM, JPEG, BMP, GIF, TGA) and Stage's pixel rule.
#include "stage_like_sim/world/bitmap_image.h"

#include <algorithm>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_FAILURE_USERMSG
#include <stb_image.h>

#include "stage_like_sim/world/world_error.h"

namespace stage_like_sim {

BitmapImage loadBitmap(const std::string& path) {
  int w = 0, h = 0, n = 0;
  // From the header, so a huge bitmap is refused before gigabytes are allocated for it.
  if (stbi_info(path.c_str(), &w, &h, &n) && static_cast<long long>(w) * h > kMaxBitmapPixels)
    throw WorldError(path, std::to_string(w) + " x " + std::to_string(h) + " pixels is more than the " +
                               std::to_string(kMaxBitmapPixels / 1000000) + " million this simulator reads");
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 0);
  if (!data) throw WorldError(path, std::string("cannot load bitmap: ") + stbi_failure_reason());
  BitmapImage img;
  img.width = w;
  img.height = h;
  img.channels = n;
  img.pixels.assign(data, data + static_cast<size_t>(w) * h * n);
  stbi_image_free(data);
  if (w <= 0 || h <= 0) throw WorldError(path, "bitmap has zero size");
  return img;
}

std::vector<uint8_t> stageObstacleMask(const BitmapImage& img) {
  // Stage: threshold 127 on pixel[0]; rows y-inverted so row 0 is the bottom.
  std::vector<uint8_t> mask(static_cast<size_t>(img.width) * img.height, 0);
  for (int y = 0; y < img.height; ++y) {
    const int row_up = img.height - 1 - y;
    for (int x = 0; x < img.width; ++x)
      mask[static_cast<size_t>(row_up) * img.width + x] = img.channel(x, y, 0) <= 127 ? 1 : 0;
  }
  return mask;
}

PixelBox obstacleBoundingBox(const std::vector<uint8_t>& mask, int width, int height) {
  PixelBox b;
  b.min_x = width;
  b.min_y = height;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      if (mask[static_cast<size_t>(y) * width + x]) {
        b.empty = false;
        b.min_x = std::min(b.min_x, x);
        b.min_y = std::min(b.min_y, y);
        b.max_x = std::max(b.max_x, x + 1);
        b.max_y = std::max(b.max_y, y + 1);
      }
  if (b.empty) b.min_x = b.min_y = 0;
  return b;
}

}  // namespace stage_like_sim
