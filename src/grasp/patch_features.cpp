#include "tabletop/grasp/patch_features.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace tabletop::grasp {

PatchFeatures window_sums(const std::vector<double>& field, int cols, int rows, int channels,
                          int patch_px, const std::vector<int>& radii) {
  if (cols < 0 || rows < 0 || channels < 1 ||
      field.size() != static_cast<std::size_t>(cols) * rows * channels)
    throw std::invalid_argument("window_sums: field of " + std::to_string(field.size()) +
                                " values for " + std::to_string(cols) + " x " +
                                std::to_string(rows) + " patches x " + std::to_string(channels));
  for (int k : radii)
    if (k < 0) throw std::invalid_argument("window_sums: window radius " + std::to_string(k));
  PatchFeatures out;
  out.cols = cols, out.rows = rows, out.patch_px = patch_px;
  out.dim = channels * static_cast<int>(radii.size());
  out.data.assign(static_cast<std::size_t>(cols) * rows * out.dim, 0.0f);
  // Summed-area table per channel: S(c, r) = sum over patches [0, c) x [0, r).
  const int w = cols + 1;
  std::vector<double> sat(static_cast<std::size_t>(w) * (rows + 1) * channels, 0.0);
  auto s = [&](int c, int r, int k) -> double& {
    return sat[(static_cast<std::size_t>(r) * w + c) * channels + k];
  };
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      for (int k = 0; k < channels; ++k)
        s(c + 1, r + 1, k) = field[(static_cast<std::size_t>(r) * cols + c) * channels + k] +
                             s(c, r + 1, k) + s(c + 1, r, k) - s(c, r, k);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c)
      for (std::size_t q = 0; q < radii.size(); ++q) {
        const int k = radii[q];
        const int c0 = std::max(0, c - k), c1 = std::min(cols, c + k + 1);
        const int r0 = std::max(0, r - k), r1 = std::min(rows, r + k + 1);
        float* dst = out.data.data() + (static_cast<std::size_t>(r) * cols + c) * out.dim +
                     q * static_cast<std::size_t>(channels);
        for (int ch = 0; ch < channels; ++ch)
          dst[ch] =
              static_cast<float>(s(c1, r1, ch) - s(c0, r1, ch) - s(c1, r0, ch) + s(c0, r0, ch));
      }
  return out;
}

}  // namespace tabletop::grasp
