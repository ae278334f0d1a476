#pragma once
// Images as plain values: what renderers, dataset readers and feature extractors share.
// Row-major, origin at the top-left pixel, x (column) right, y (row) down.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tabletop {

/// One 8-bit RGB colour (of a point, a pixel).
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
};

/// 8-bit RGB, three bytes per pixel.
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // size 3 * width * height
  std::size_t index(int x, int y) const {
    return 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                static_cast<std::size_t>(x));
  }
};

/// One value per pixel (a mask: 0 / 1; a grey image; a probability map).
template <typename T>
struct Grid2 {
  int width = 0, height = 0;
  std::vector<T> data;  // size width * height
  Grid2() = default;
  Grid2(int w, int h, T fill = T{})
      : width(w),
        height(h),
        data(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), fill) {}
  T& at(int x, int y) { return data[static_cast<std::size_t>(y) * width + x]; }
  const T& at(int x, int y) const { return data[static_cast<std::size_t>(y) * width + x]; }
};
using Mask = Grid2<std::uint8_t>;
using GrayImage = Grid2<float>;

/// Throws std::invalid_argument naming `who` when sizes disagree with width x height (or the
/// image is empty).
void check_image(const RgbImage& image, const std::string& who);
void check_mask(const Mask& mask, int width, int height, const std::string& who);

}  // namespace tabletop
