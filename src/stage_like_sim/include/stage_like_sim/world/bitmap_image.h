// Loading floorplan bitmaps with stb_image and classifying their pixels.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace stage_like_sim {

// A decoded image: 8-bit channels, row 0 at the TOP (file order).
struct BitmapImage {
  int width = 0, height = 0, channels = 0;
  std::vector<uint8_t> pixels;  // width * height * channels
  uint8_t channel(int x, int y, int c) const {
    return pixels[(static_cast<size_t>(y) * width + x) * channels + c];
  }
};

// Beyond this a decoded bitmap alone would take gigabytes; real floor plans are far below it (the
// Python readers of map_formats have the same limit).
constexpr long long kMaxBitmapPixels = 100000000;

// Throws WorldError(file, reason) if the file is missing, cannot be decoded or has more than
// kMaxBitmapPixels pixels. 16-bit images are reduced to 8 bits (stb_image keeps the high byte).
BitmapImage loadBitmap(const std::string& path);

// Stage's rule (stage.cc, pb_pixel_is_set with threshold 127): a pixel is an
// obstacle when its FIRST channel (grey or red) is <= 127; other channels,
// alpha included, are ignored exactly as Stage ignores them.
std::vector<uint8_t> stageObstacleMask(const BitmapImage& img);

// Axis-aligned bounding box of the obstacle pixels, in pixel units with y up
// (Stage y-inverts rows): [min_x, max_x) x [min_y, max_y). empty if no pixel is set.
struct PixelBox {
  int min_x = 0, min_y = 0, max_x = 0, max_y = 0;
  bool empty = true;
  int width() const { return max_x - min_x; }
  int height() const { return max_y - min_y; }
};
PixelBox obstacleBoundingBox(const std::vector<uint8_t>& mask, int width, int height);

}  // namespace stage_like_sim
