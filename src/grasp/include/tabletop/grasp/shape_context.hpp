#pragma once
// Shape context (Belongie, Malik & Puzicha 2002) as a patch descriptor for grasping points
// (thesis sec. 7.4, Bohg & Kragic 2010): the object's contour from Canny edges inside its mask,
// short and tightly curled edge fragments removed, N points sampled on it, a log-polar histogram
// per point of the vectors to all the others (radii over the median pairwise distance, angles
// relative to the point's tangent), and per image patch the sum of the histograms of the
// contour points in windows of three sizes around it.
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/image.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/grasp/patch_features.hpp"

namespace tabletop::grasp {

struct ShapeContextParams {
  int angle_bins = 12;
  int radius_bins = 5;
  double r_inner = 0.125;  // log-radius bin range, in median pairwise distances (Belongie's)
  double r_outer = 2.0;
  int samples = 300;                        // contour points N
  double canny_low = 50, canny_high = 150;  // Canny hysteresis thresholds (8-bit grey levels)
  int min_fragment_px = 15;  // edge fragments (8-connected) with fewer pixels are dropped
  // Fragments with more pixels than this times their bounding-box diagonal are tightly curled
  // (texture, highlights), not contour: dropped.
  double max_fragment_curl = 3.0;
  int patch_px = 10;
  std::vector<int> window_radii = {0, 1, 2};  // windows of 1x1, 3x3, 5x5 patches
};

struct ContourPoint {
  Eigen::Vector2d p = Eigen::Vector2d::Zero();  // [px]
  double tangent_rad = 0;  // direction of the tangent (the image gradient turned by +90 deg)
};

/// One histogram per point, angle-major (bin = a * radius_bins + r). Every other point is
/// counted once: radii below r_inner go to the first ring, beyond r_outer to the last, so each
/// histogram sums to N - 1. Angles are measured from the point's tangent, counter-clockwise in
/// the image's (x, y) coordinates. Fewer than 2 points: histograms of zeros. Throws
/// std::invalid_argument for bins < 1 or radii not 0 < r_inner < r_outer.
std::vector<std::vector<float>> shape_context_histograms(const std::vector<ContourPoint>& points,
                                                         const ShapeContextParams& params);

/// The object's contour points: Canny edges of the grey image that lie in the mask dilated by
/// one pixel, fragments filtered, then `samples` of them drawn uniformly without replacement
/// (all when fewer), tangents from the Sobel gradient. An empty mask gives no points. Throws
/// std::invalid_argument for a malformed image or a mask of another size.
std::vector<ContourPoint> object_contour(const RgbImage& image, const Mask& mask,
                                         const ShapeContextParams& params, Rng& rng);

/// The patch descriptor: per patch and window, the sum of the histograms of the contour points
/// in the window; dim = angle_bins * radius_bins * window_radii.size().
PatchFeatures shape_context_patches(const std::vector<ContourPoint>& points,
                                    const std::vector<std::vector<float>>& histograms, int width,
                                    int height, const ShapeContextParams& params);

}  // namespace tabletop::grasp
