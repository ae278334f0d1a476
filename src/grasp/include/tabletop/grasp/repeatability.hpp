#pragma once
// Scoring detected grasping points against labelled grasp regions (thesis sec. 7.4.4): the best
// local maxima of a probability map, and the repeatability term of a point.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/image.hpp"

namespace tabletop::grasp {

/// One grasp label: a connected (8-neighbour) region of a grasp mask, its pixels, and its
/// major-axis length, 4 sqrt(largest eigenvalue of its pixels' covariance) (the full length of an
/// ellipse, about the length of a thin bar), at least 1 px.
struct GraspLabel {
  std::vector<Eigen::Vector2d> pixels;
  double major_px = 0;
};
std::vector<GraspLabel> grasp_labels(const Mask& grasp);

/// exp(-d^2 / 2) for a point at pixel position q: d is 0 inside a label, else the distance to
/// the nearest label pixel (its border) over twice that label's major axis, minimised over the
/// labels; 0 when d > 3 (points beyond 3 sigma ignored) or when there is no label.
double repeat_term(const Eigen::Vector2d& q, const Mask& grasp,
                   const std::vector<GraspLabel>& labels);

/// The `count` best local maxima (8-neighbourhood; on equal values the earlier patch wins) of a
/// patch map of cols x rows values, NaN where a patch is not scored; patch indices, best first.
std::vector<std::size_t> best_maxima(const std::vector<double>& map, int cols, int rows,
                                     std::size_t count);

}  // namespace tabletop::grasp
