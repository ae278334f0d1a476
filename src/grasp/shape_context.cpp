#include "tabletop/grasp/shape_context.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

namespace tabletop::grasp {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

void check_params(const ShapeContextParams& p) {
  if (p.angle_bins < 1 || p.radius_bins < 1)
    throw std::invalid_argument("shape context: angle_bins = " + std::to_string(p.angle_bins) +
                                ", radius_bins = " + std::to_string(p.radius_bins) +
                                " (both must be >= 1)");
  if (!(p.r_inner > 0 && p.r_inner < p.r_outer))
    throw std::invalid_argument("shape context: r_inner = " + std::to_string(p.r_inner) +
                                ", r_outer = " + std::to_string(p.r_outer) +
                                " (need 0 < r_inner < r_outer)");
}

cv::Mat grey_of(const RgbImage& image) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

}  // namespace

std::vector<std::vector<float>> shape_context_histograms(const std::vector<ContourPoint>& points,
                                                         const ShapeContextParams& params) {
  check_params(params);
  const std::size_t n = points.size();
  const int bins = params.angle_bins * params.radius_bins;
  std::vector<std::vector<float>> hist(n, std::vector<float>(static_cast<std::size_t>(bins), 0.0f));
  if (n < 2) return hist;
  std::vector<double> d;
  d.reserve(n * (n - 1) / 2);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) d.push_back((points[i].p - points[j].p).norm());
  const std::size_t mid = d.size() / 2;
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(mid), d.end());
  double median = d[mid];
  if (d.size() % 2 == 0) {
    const double below = *std::max_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(mid));
    median = 0.5 * (median + below);
  }
  if (!(median > 0)) return hist;  // every point in the same place
  const double log_in = std::log(params.r_inner), log_out = std::log(params.r_outer);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) {
      if (i == j) continue;
      const Eigen::Vector2d v = points[j].p - points[i].p;
      const double r = v.norm() / median;
      int rb = 0;
      if (r > 0) {
        const double t = (std::log(r) - log_in) / (log_out - log_in) * params.radius_bins;
        rb = std::clamp(static_cast<int>(std::floor(t)), 0, params.radius_bins - 1);
      }
      double a = std::atan2(v.y(), v.x()) - points[i].tangent_rad;
      a = std::fmod(a, kTwoPi);
      if (a < 0) a += kTwoPi;
      const int ab =
          std::min(static_cast<int>(a / kTwoPi * params.angle_bins), params.angle_bins - 1);
      hist[i][static_cast<std::size_t>(ab * params.radius_bins + rb)] += 1.0f;
    }
  return hist;
}

std::vector<ContourPoint> object_contour(const RgbImage& image, const Mask& mask,
                                         const ShapeContextParams& params, Rng& rng) {
  check_image(image, "object_contour");
  check_mask(mask, image.width, image.height, "object_contour");
  check_params(params);
  const cv::Mat grey = grey_of(image);
  cv::Mat edges;
  cv::Canny(grey, edges, params.canny_low, params.canny_high, 3, true);
  cv::Mat m(mask.height, mask.width, CV_8U, const_cast<std::uint8_t*>(mask.data.data()));
  cv::Mat inside = m > 0, grown;
  cv::dilate(inside, grown, cv::getStructuringElement(cv::MORPH_RECT, {3, 3}));
  edges &= grown;
  // Fragments: 8-connected components of the edge map.
  cv::Mat labels, stats, centroids;
  const int count = cv::connectedComponentsWithStats(edges, labels, stats, centroids, 8, CV_32S);
  std::vector<char> keep(static_cast<std::size_t>(count), 0);
  for (int k = 1; k < count; ++k) {
    const int px = stats.at<int>(k, cv::CC_STAT_AREA);
    const double diag =
        std::hypot(stats.at<int>(k, cv::CC_STAT_WIDTH), stats.at<int>(k, cv::CC_STAT_HEIGHT));
    keep[static_cast<std::size_t>(k)] =
        px >= params.min_fragment_px && px <= params.max_fragment_curl * diag;
  }
  // Tangents from the gradient of the slightly smoothed image (sigma 1 px, as Canny's own
  // smoothing): a raw 3 x 3 Sobel on an aliased edge is off by up to 20 degrees.
  cv::Mat smooth, gx, gy;
  cv::GaussianBlur(grey, smooth, {5, 5}, 1.0, 1.0, cv::BORDER_REPLICATE);
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3);
  std::vector<ContourPoint> all;
  for (int y = 0; y < labels.rows; ++y)
    for (int x = 0; x < labels.cols; ++x) {
      const int k = labels.at<int>(y, x);
      if (k == 0 || !keep[static_cast<std::size_t>(k)]) continue;
      ContourPoint c;
      c.p = Eigen::Vector2d(x, y);
      c.tangent_rad = std::atan2(gy.at<float>(y, x), gx.at<float>(y, x)) + kTwoPi / 4;
      all.push_back(c);
    }
  const std::size_t n = std::min(all.size(), static_cast<std::size_t>(std::max(0, params.samples)));
  for (std::size_t i = 0; i < n; ++i) std::swap(all[i], all[i + rng.uniform_index(all.size() - i)]);
  all.resize(n);
  return all;
}

PatchFeatures shape_context_patches(const std::vector<ContourPoint>& points,
                                    const std::vector<std::vector<float>>& histograms, int width,
                                    int height, const ShapeContextParams& params) {
  check_params(params);
  if (params.patch_px < 1)
    throw std::invalid_argument("shape_context_patches: patch_px = " +
                                std::to_string(params.patch_px));
  if (histograms.size() != points.size())
    throw std::invalid_argument("shape_context_patches: " + std::to_string(histograms.size()) +
                                " histograms for " + std::to_string(points.size()) + " points");
  const int bins = params.angle_bins * params.radius_bins;
  const int cols = width / params.patch_px, rows = height / params.patch_px;
  std::vector<double> field(static_cast<std::size_t>(cols) * rows * bins, 0.0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const int c = static_cast<int>(std::floor(points[i].p.x() / params.patch_px));
    const int r = static_cast<int>(std::floor(points[i].p.y() / params.patch_px));
    if (c < 0 || r < 0 || c >= cols || r >= rows) continue;
    double* dst = field.data() + (static_cast<std::size_t>(r) * cols + c) * bins;
    for (int b = 0; b < bins; ++b) dst[b] += histograms[i][static_cast<std::size_t>(b)];
  }
  return window_sums(field, cols, rows, bins, params.patch_px, params.window_radii);
}

}  // namespace tabletop::grasp
