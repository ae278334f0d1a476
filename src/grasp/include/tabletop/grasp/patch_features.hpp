#pragma once
// Features of an image cut into square patches: one vector per patch, the image's patches
// row-major. Shared by the shape-context and filter-bank descriptors.
#include <cstddef>
#include <vector>

namespace tabletop::grasp {

struct PatchFeatures {
  int cols = 0, rows = 0;   // patches across and down (floor of the image size / patch size)
  int patch_px = 0;         // patch edge [px]
  int dim = 0;              // features per patch
  std::vector<float> data;  // (row * cols + col) * dim + k
  const float* at(int col, int row) const {
    return data.data() + (static_cast<std::size_t>(row) * cols + col) * dim;
  }
};

/// Patch sums of a per-patch field over (2k + 1) x (2k + 1) patch windows centred on each patch,
/// one block of `channels` values per k in `radii`, clipped at the image border: the "three
/// scales" of both descriptors. `field` holds cols * rows * channels values.
PatchFeatures window_sums(const std::vector<double>& field, int cols, int rows, int channels,
                          int patch_px, const std::vector<int>& radii);

}  // namespace tabletop::grasp
