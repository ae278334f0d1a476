#include "tabletop/grasp/filter_bank.hpp"

#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace tabletop::grasp {
namespace {

std::vector<Filter> make_filters() {
  const double l3[3] = {1, 2, 1}, e3[3] = {-1, 0, 1}, s3[3] = {-1, 2, -1};
  const double* basis[3] = {l3, e3, s3};
  const char* names[3] = {"L3", "E3", "S3"};
  std::vector<Filter> out;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      Filter f{std::string(names[a]) + names[b], 0, 3, std::vector<double>(9)};
      for (int v = 0; v < 3; ++v)
        for (int u = 0; u < 3; ++u)
          f.taps[static_cast<std::size_t>(v * 3 + u)] = basis[a][v] * basis[b][u];
      out.push_back(f);
    }
  for (int k = 0; k < 6; ++k) {
    const double th = k * 3.14159265358979323846 / 6;
    Filter f{"edge" + std::to_string(30 * k), 0, 5, std::vector<double>(25)};
    double abs_sum = 0;
    for (int v = -2; v <= 2; ++v)
      for (int u = -2; u <= 2; ++u) {
        const double d = u * std::cos(th) + v * std::sin(th);
        const double t = d * std::exp(-(u * u + v * v) / 2.0);
        f.taps[static_cast<std::size_t>((v + 2) * 5 + u + 2)] = t;
        abs_sum += std::abs(t);
      }
    for (auto& t : f.taps) t /= abs_sum;
    out.push_back(f);
  }
  for (int ch = 1; ch <= 2; ++ch) {
    Filter f{ch == 1 ? "Cb_L3L3" : "Cr_L3L3", ch, 3, std::vector<double>(9)};
    for (int v = 0; v < 3; ++v)
      for (int u = 0; u < 3; ++u) f.taps[static_cast<std::size_t>(v * 3 + u)] = l3[v] * l3[u];
    out.push_back(f);
  }
  return out;
}

}  // namespace

const std::vector<Filter>& saxena_filters() {
  static const std::vector<Filter> kFilters = make_filters();
  return kFilters;
}

std::vector<GrayImage> ycbcr(const RgbImage& image) {
  check_image(image, "ycbcr");
  std::vector<GrayImage> out(3, GrayImage(image.width, image.height));
  for (std::size_t i = 0; i < out[0].data.size(); ++i) {
    const double r = image.rgb[3 * i], g = image.rgb[3 * i + 1], b = image.rgb[3 * i + 2];
    out[0].data[i] = static_cast<float>(0.299 * r + 0.587 * g + 0.114 * b);
    out[1].data[i] = static_cast<float>(128 - 0.168736 * r - 0.331264 * g + 0.5 * b);
    out[2].data[i] = static_cast<float>(128 + 0.5 * r - 0.418688 * g - 0.081312 * b);
  }
  return out;
}

GrayImage filter_response(const GrayImage& channel, const Filter& filter) {
  if (channel.width <= 0 || channel.height <= 0 ||
      channel.data.size() != static_cast<std::size_t>(channel.width) * channel.height)
    throw std::invalid_argument("filter_response: malformed channel");
  if (filter.size % 2 != 1 ||
      filter.taps.size() != static_cast<std::size_t>(filter.size) * filter.size)
    throw std::invalid_argument("filter_response: filter " + filter.name +
                                " is not square and odd");
  cv::Mat src(channel.height, channel.width, CV_32F, const_cast<float*>(channel.data.data()));
  cv::Mat kernel(filter.size, filter.size, CV_64F, const_cast<double*>(filter.taps.data()));
  GrayImage out(channel.width, channel.height);
  cv::Mat dst(out.height, out.width, CV_32F, out.data.data());
  cv::filter2D(src, dst, CV_32F, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  return out;
}

PatchFeatures filter_bank_patches(const RgbImage& image, const FilterBankParams& params) {
  check_image(image, "filter_bank_patches");
  if (params.patch_px < 1)
    throw std::invalid_argument("filter_bank_patches: patch_px = " +
                                std::to_string(params.patch_px));
  const auto channels = ycbcr(image);
  const auto& filters = saxena_filters();
  const int nf = static_cast<int>(filters.size());
  const int cols = image.width / params.patch_px, rows = image.height / params.patch_px;
  std::vector<double> field(static_cast<std::size_t>(cols) * rows * 2 * nf, 0.0);
  for (int f = 0; f < nf; ++f) {
    const GrayImage resp = filter_response(
        channels[static_cast<std::size_t>(filters[static_cast<std::size_t>(f)].channel)],
        filters[static_cast<std::size_t>(f)]);
    // Patch by patch along each row: every patch's sums take its pixels in the same order as a
    // pixel-by-pixel sweep would, without a division per pixel.
    for (int y = 0; y < rows * params.patch_px; ++y) {
      const float* row = resp.data.data() + static_cast<std::size_t>(y) * resp.width;
      const int r = y / params.patch_px;
      for (int c = 0; c < cols; ++c) {
        double* dst = field.data() + (static_cast<std::size_t>(r) * cols + c) * 2 * nf + 2 * f;
        const float* px = row + static_cast<std::size_t>(c) * params.patch_px;
        for (int x = 0; x < params.patch_px; ++x) {
          const double v = px[x];
          dst[0] += std::abs(v);
          dst[1] += v * v;
        }
      }
    }
  }
  return window_sums(field, cols, rows, 2 * nf, params.patch_px, params.window_radii);
}

}  // namespace tabletop::grasp
