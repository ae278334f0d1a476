#pragma once
// The local-appearance descriptor of Saxena, Driemeyer & Ng (2008) as the thesis uses it
// (sec. 7.4): 17 filters - the nine 3 x 3 Laws' masks and six oriented edge filters on the
// intensity, and a local average on each chroma channel - and per patch the sums of the absolute
// and of the squared responses, over windows of three sizes around it.
#include <string>
#include <vector>

#include "tabletop/core/image.hpp"
#include "tabletop/grasp/patch_features.hpp"

namespace tabletop::grasp {

struct Filter {
  std::string name;
  int channel = 0;           // 0 = Y (intensity), 1 = Cb, 2 = Cr
  int size = 3;              // square, odd
  std::vector<double> taps;  // row-major, size * size
};

/// The 17 filters: Laws' L3/E3/S3 outer products (vertical x horizontal, L3 = [1 2 1],
/// E3 = [-1 0 1], S3 = [-1 2 -1]) on Y; six 5 x 5 oriented edge filters on Y, the first
/// derivative of a Gaussian (sigma 1 px) along directions 0, 30, ..., 150 degrees, normalised to
/// unit absolute sum (Saxena used Nevatia-Babu masks at these orientations; these are their
/// exact analytic counterpart); L3 x L3 on Cb and on Cr.
const std::vector<Filter>& saxena_filters();

struct FilterBankParams {
  int patch_px = 10;
  std::vector<int> window_radii = {0, 1, 2};  // windows of 1x1, 3x3, 5x5 patches
};

/// Y, Cb, Cr (JPEG/BT.601 full range, 0..255) of every pixel, channel-major.
std::vector<GrayImage> ycbcr(const RgbImage& image);

/// The response of one filter: the correlation sum_{u,v} taps(u, v) I(x + u, y + v) with the
/// image's border replicated.
GrayImage filter_response(const GrayImage& channel, const Filter& filter);

/// Per patch and window: for each filter, sum |response| then sum response^2 over the window's
/// pixels; dim = 17 * 2 * window_radii.size(). Throws std::invalid_argument for a malformed
/// image or patch_px < 1.
PatchFeatures filter_bank_patches(const RgbImage& image, const FilterBankParams& params);

}  // namespace tabletop::grasp
