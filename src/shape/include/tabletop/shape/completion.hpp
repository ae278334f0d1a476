#pragma once
// One view's completion by symmetry, up to the oriented point set Poisson meshes (thesis ch. 6):
// outlier removal, the symmetry search, mirroring of points and normals, and each point's
// plausibility (originals plaus_max, mirrored ones their eq. 6.3/6.4 value) for the confidence.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/shape/symmetry.hpp"

namespace tabletop::shape {

struct CompletionParams {
  SymmetryParams symmetry;
  int outlier_k = 16;        // neighbours of the statistical outlier removal
  double outlier_std = 2.0;  // its threshold, in standard deviations of the mean distance
  int normal_k = 16;         // neighbours of the plane fit for the normals
};

struct Completion {
  std::string status = "ok";  // ok, or the symmetry search's status (too_few_points, no_mask)
  std::size_t outliers_removed = 0;
  std::vector<Eigen::Vector3d> original;  // the cloud after outlier removal
  SymmetryResult search;
  // original followed by the mirrored points, with their oriented normals (NaN where the plane
  // fit had no plane) and plausibility.
  std::vector<Eigen::Vector3d> points, normals;
  std::vector<double> plausibility;
};

/// Normal n of a point mirrored across the plane: n reflected (its table-plane part across the
/// plane's normal), so an outward normal stays outward.
Eigen::Vector3d mirror_normal(const Eigen::Vector3d& n, const SymmetryPlane& plane);

/// Removes outliers from `cloud`, estimates its normals facing `viewpoint` (the camera centre),
/// searches the symmetry plane in `view`, and returns the original and mirrored points with
/// normals and plausibility. Errors as remove_outliers, estimate_normals and search_symmetry.
Completion complete_by_symmetry(const std::vector<Eigen::Vector3d>& cloud, const ViewGeometry& view,
                                const Eigen::Vector3d& viewpoint, const CompletionParams& params);

}  // namespace tabletop::shape
