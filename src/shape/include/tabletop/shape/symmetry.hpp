#pragma once
// Completing an object seen from one side by a planar symmetry perpendicular to the table (thesis
// ch. 6, eq. 6.1-6.6; Bohg et al. 2011, "Mind the gap"): hypothesise planes around the first
// guess from the footprint's principal axes, mirror the cloud across each, score each by how
// plausible its mirrored points are given what the camera saw, keep the best.
//
// Frames: the table frame (z up, table at z = 0) for points and planes; the camera's optical frame
// (x right, y down, z forward) for projection, given by camera_from_table.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tabletop::shape {

/// What one view recorded: the depth image, the object's segmentation mask and the camera.
struct ViewGeometry {
  int width = 0, height = 0;              // [px]
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pinhole intrinsics [px]; pixel centres at integers
  Eigen::Isometry3d camera_from_table = Eigen::Isometry3d::Identity();
  std::vector<float> depth_m;      // row-major v * width + u, depth along the optical axis, NaN
                                   // where there was no return
  std::vector<std::uint8_t> mask;  // 1 where the pixel shows the object
};

struct SymmetryParams {
  int orientations = 9;  // alpha_i evenly over [-max, max] (1: alpha = 0 only)
  double max_orientation_deg = 20.0;
  int shifts = 21;  // d_j evenly over [-max_shift_m, max_shift_m]
  double max_shift_m = 0.05;
  bool shift_only = false;    // the thesis's shift-only variant: alpha = 0
  double plaus_max = 0.9;     // plausibility of a point exactly where it should be (< 1:
                              // the cloud is noisy)
  double delta_max_m = 0.02;  // depth difference at which the plausibility bottoms out
  // Only planes through the seen footprint: a shift d along the plane normal n is tried only
  // when min_k (p_k - c).n <= d <= max_k (p_k - c).n over the cloud's points p_k (table x, y),
  // so the plane cuts what was seen. Without it a plane can pass beside the object and mirror
  // the seen part out of a narrow image, where nothing contradicts it.
  bool within_footprint = false;
};

/// A plane perpendicular to the table through `point` (table x, y) with unit normal `normal`
/// (in the table plane).
struct SymmetryPlane {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
  double alpha_rad = 0;  // rotation from the first hypothesis
  double shift_m = 0;    // offset along the first hypothesis's rotated normal from the centroid
};

/// q mirrored across the plane (z unchanged).
Eigen::Vector3d mirror(const Eigen::Vector3d& q, const SymmetryPlane& plane);

/// Where a mirrored point falls with respect to what the camera saw (thesis fig. 6.3).
enum class Visibility {
  kOccluded,          // inside the mask, behind the observed surface: the camera could not see it
  kOnSurface,         // inside the mask, at the observed depth (within the noise)
  kInFrontOfSurface,  // inside the mask, in front of the observed surface: seen as free
  kOutsideMask,       // projects outside the object's mask: seen as free (or as another surface)
  kOutsideImage,      // projects outside the image or behind the camera: never observed
};
const char* to_string(Visibility v);

/// For every pixel, the index of the nearest pixel (Euclidean, in pixels) that is in the mask and
/// has a finite depth; -1 everywhere when there is none.
std::vector<int> nearest_mask_pixel(const ViewGeometry& view);

struct Plausibility {
  double value = 0;
  Visibility visibility = Visibility::kOutsideImage;
  double delta_m = 0;  // |depth(q) - depth(p)| with p the nearest masked pixel to q's projection
};

/// Plausibility of one mirrored point q (table frame): project q; p is the masked pixel nearest
/// to its projection (`nearest` from nearest_mask_pixel); delta = |z(q) - depth(p)|.
///   occluded or on the surface (eq. 6.3): plaus_max - (plaus_max - 0.5) min(delta / delta_max, 1)
///   in front of the surface or outside the mask (eq. 6.4): plaus_max (1 - min(delta / delta_max,
///   1)) outside the image: 0.5 (nothing was observed there; the prior of eq. 6.3's floor).
/// "On the surface" is delta within the float rounding of the stored depth (1e-6 relative): eq. 6.3
/// with delta ~ 0, i.e. plaus_max.
Plausibility point_plausibility(const Eigen::Vector3d& q, const ViewGeometry& view,
                                const std::vector<int>& nearest, const SymmetryParams& params);

struct Hypothesis {
  SymmetryPlane plane;
  double score = 0;         // eq. 6.5 as read here (see search_symmetry)
  double mean_inside = 0;   // mean plausibility of the mirrored points inside the mask
  double mean_outside = 0;  // ... outside the mask (or the image)
  std::size_t inside = 0, outside = 0;
  bool outside_footprint = false;  // with within_footprint: not a candidate for the best
};

struct SymmetryResult {
  std::string status = "ok";  // ok | too_few_points | no_mask (no masked pixel with a depth)
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();  // of the footprint
  Eigen::Vector2d major = Eigen::Vector2d::UnitX(), minor = Eigen::Vector2d::UnitY();
  SymmetryPlane first;                    // the first hypothesis (alpha = 0, shift = 0)
  std::vector<Hypothesis> hypotheses;     // every plane tried, alpha outer, shift inner
  std::size_t best = 0;                   // index of the best hypothesis
  std::vector<Eigen::Vector3d> mirrored;  // the cloud mirrored across the best plane
  std::vector<double> plausibility;       // per mirrored point
};

/// The search of eq. 6.1-6.6. The footprint is the cloud projected on the table; c its centroid,
/// major and minor its covariance's eigenvectors. v is the inverse viewing direction (from c to
/// the camera centre) projected on the table. The first plane contains the vertical and the
/// eigenvector most perpendicular to v (smallest |e . v|), so its normal is the other eigenvector,
/// the one closest to the viewing direction, and mirroring carries the seen side to the hidden
/// one. Plane (i, j): the first plane's normal rotated by alpha_i about the vertical, through
/// c + d_j n. Score (our reading of eq. 6.5, whose subscripts are ambiguous): the mean
/// plausibility of the mirrored points outside the mask plus the mean of those inside; a side
/// with no point contributes plaus_max (no evidence against the plane). The best score wins; ties
/// go to the earlier hypothesis. Fewer than 3 points: status too_few_points, no hypotheses.
/// Throws std::invalid_argument for a view whose depth or mask size is not width x height,
/// non-positive focal lengths, or parameters out of range (orientations, shifts < 1, negative
/// ranges, plaus_max not in (0.5, 1], delta_max_m not > 0).
SymmetryResult search_symmetry(const std::vector<Eigen::Vector3d>& cloud, const ViewGeometry& view,
                               const SymmetryParams& params);

}  // namespace tabletop::shape
