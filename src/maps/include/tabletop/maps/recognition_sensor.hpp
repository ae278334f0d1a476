#pragma once
// Recognition as a virtual height sensor (thesis eq. 4.32-4.33). A fixated object has been
// segmented and recognised, so its identity and dimensions are known from a database (an upright
// cylinder of known radius, or a box of known footprint sides, each with a known height); only its
// pose on the table is unknown. The pose is estimated from the object's points projected onto the
// table plane: RANSAC over pairs of points (fit_cylinder, fit_box), then a refinement that aligns
// the points with a distance map of the ideal shape. The fitted shape becomes a probability
// footprint (the ideal footprint blurred by the expected point and pose errors), and every grid
// cell with p(inside) > 0.5 is measured at the object's known height with variance
// R2 = sqrt(p (1 - p)) * sigma2^2 (recognition_heights), ready for the per-cell Kalman fusion of
// kalman_height.hpp.
//
// Table frame throughout (as height_map.hpp): metres, x and y on the table, z up. A box's yaw is
// the angle of its own x axis (the side of length side_x_m) from the table's +x axis, about +z, as
// synth::Box3D's. The shapes are described by KnownShape rather than synth::Object3D because the
// synth module depends on maps, not the other way round; the two carry the same numbers.
//
// The distance map is analytic: the distance of a point to a circle or a rectangle (outline or
// filled) is evaluated in closed form with its gradient, rather than rasterised, so the
// refinement's residuals are exact and its Gauss-Newton steps use exact derivatives. What the
// thesis's raster cell would have set, the resolution below which a pose change is invisible, is
// RansacParams::distance_map_cell_m, used as the refinement's convergence threshold.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/maps/height_map.hpp"

namespace tabletop::maps {

/// A recognised object's known geometry (from the database). Only the fields of `kind` count:
/// radius_m for a cylinder, side_x_m and side_y_m for a box; height_m for both.
struct KnownShape {
  enum class Kind { kCylinder, kBox };
  Kind kind = Kind::kCylinder;
  double radius_m = 0.05;  // cylinder
  double side_x_m = 0.1;   // box: full side along its own x axis (the yaw direction)
  double side_y_m = 0.1;   // box: full side along its own y axis
  double height_m = 0.1;   // top face above the table

  static KnownShape cylinder(double radius_m, double height_m);
  static KnownShape box(double side_x_m, double side_y_m, double height_m);
};

struct RansacParams {
  int iterations = 200;    // RANSAC draws of a pair of points (distinct indices), >= 1
  std::uint64_t seed = 1;  // seed of the tabletop::Rng that draws the pairs
  // Box orientation score: the area of the smallest rectangle (see fit_box) that encloses this
  // fraction of all points, in (0, 1]. It must not exceed the fraction of the points that belong
  // to the object: above it the rectangle has to take in outliers, whose spread then dominates the
  // area and hides the orientation.
  double box_enclose_fraction = 0.9;
  int refine_iterations = 30;  // Gauss-Newton steps of the refinement at most, >= 0 (0: none)
  // Resolution of the (analytic) distance map: the refinement stops once a step moves the shape
  // by less than a hundredth of this.
  double distance_map_cell_m = 0.002;
  // A point within this distance of the fitted shape is an inlier: it takes part in the final
  // refinement steps and counts in PoseEstimate2D::inliers. About 2.5 times the point noise.
  double inlier_distance_m = 0.005;
  // The refinement treats the cloud as a filled footprint (see fit_cylinder) when at least this
  // fraction of the points within inlier_distance_m of the outline-refined shape (or inside it)
  // lie deeper than inlier_distance_m inside it, in [0, 1].
  double filled_interior_fraction = 0.25;
};

/// Pose of a recognised object on the table. ok = false (with the reason in message) when no fit
/// was found; the other fields are then meaningless.
struct PoseEstimate2D {
  bool ok = false;
  std::string message;
  Eigen::Vector2d center_xy = Eigen::Vector2d::Zero();  // footprint centre [m]
  double yaw_rad = 0.0;  // box: in [0, pi) (a box is symmetric under a half turn); cylinder: 0
  // Median over all points of the distance to the outline, or to the filled footprint
  // (max(sdf, 0)) when filled_footprint [m].
  double median_residual_m = 0.0;
  // Points whose distance (see median_residual_m) is <= inlier_distance_m.
  int inliers = 0;
  bool filled_footprint = false;  // which distance the refinement used (see fit_cylinder)
};

/// Pose of an upright cylinder of known radius from its table-projected points [m].
/// RANSAC: each of params.iterations draws a pair of distinct points (indices uniform from
/// Rng(params.seed)); pairs farther apart than 2 * radius_m, or coincident, give no candidate;
/// otherwise the two circles of radius radius_m through both points (centres on the perpendicular
/// bisector, at sqrt(r^2 - (l / 2)^2) on either side of the midpoint) are candidates, scored by the
/// median over all points of |‖p - c‖ - r|; the lowest score wins (the first on a tie).
/// Refinement: Gauss-Newton on the centre (the yaw of a cylinder is meaningless: 0 is returned)
/// minimising the sum of squared distances over the points within a gate of the current shape.
/// Which distance depends on the cloud: side points project onto the outline, top-face points
/// inside the footprint, and the mean squared distance to the outline is flat under translation
/// for a uniformly filled footprint (to second order for a disc, and along an axis for a
/// rectangle, away from its corners), so it cannot locate one. The refinement therefore uses
///   - outline clouds: the distance to the outline, |sdf|, gate |sdf| <= gate;
///   - filled clouds: over the points with sdf <= gate, the residual sigma sqrt(-2 log Phi(-sdf /
///     sigma)), sigma = inlier_distance_m / 2.5 the point noise: the negative log likelihood of the
///     point under the footprint blurred by the noise, which tends to max(sdf, 0), the distance to
///     the filled footprint, away from the outline, but also counts the points just inside it
///     (max(sdf, 0) alone left a filled square's yaw with twice the variance); points deep inside
///     cost 0 but stay in the set, so a step that pushes them out is refused,
/// with sdf the signed distance (signed_distance). The mode is chosen after a first refinement of
/// every start as an outline: at the best of those (the smallest truncated score, see fit_box), a
/// cloud is filled when filled_interior_fraction of its points near or inside the shape lie
/// deeper than inlier_distance_m inside (outliers inside the footprint, or a start off by a
/// quarter turn, would fake that at the RANSAC shape); a filled cloud is then refined again from
/// the same starts. The gate starts at max(inlier_distance_m,
/// 2 * the median outline distance at the RANSAC shape) and halves with every step, accepted or
/// not, down to inlier_distance_m: the RANSAC score is flat for a filled disc (for a centre offset
/// d below the median residual t the disc-annulus overlap does not change), so a filled cloud can
/// start more than inlier_distance_m off. A step is the damped Gauss-Newton solution, halved up to
/// 10 times until the gated cost decreases. Once the gate is inlier_distance_m the refinement
/// stops when no halving decreases the cost or when the step moves the shape (centre plus yaw
/// times circumradius) by less than distance_map_cell_m / 100; it never takes more than
/// refine_iterations steps. Fewer than 2 points, or no candidate, give ok = false. Throws
/// std::invalid_argument for a non-finite point, radius_m not finite and > 0, or bad params
/// (iterations < 1, refine_iterations < 0, box_enclose_fraction not in (0, 1], distance_map_cell_m
/// or inlier_distance_m not finite and > 0, filled_interior_fraction not in [0, 1]).
PoseEstimate2D fit_cylinder(const std::vector<Eigen::Vector2d>& points, double radius_m,
                            const RansacParams& params);

/// Pose of a box of known footprint sides from its table-projected points [m].
/// Hypotheses: each draw (as fit_cylinder) of a pair p, q at distance l > 0 and direction angle
/// alpha gives six hypotheses of the box's yaw, reading "six hypotheses (the pair on either side)"
/// as the pair lying on one side or on two opposite sides of the outline:
///   1. p and q on one side of length side_x_m: yaw = alpha;
///   2. p and q on one side of length side_y_m: yaw = alpha - pi / 2;
///   3, 4. p and q on the two sides of length side_x_m (side_y_m apart), if l >= side_y_m:
///      yaw = alpha -+ asin(side_y_m / l) (the two mirror images about the chord);
///   5, 6. p and q on the two sides of length side_y_m (side_x_m apart), if l >= side_x_m:
///      yaw = alpha -+ acos(side_x_m / l).
/// (The narrower reading, "the chord on a long or a short side, the box on either side of it",
/// gives four placements with one orientation modulo pi / 2; the score below depends only on the
/// orientation modulo pi / 2, so those would be one hypothesis, and hypotheses 1 and 2 here share
/// their score.) Score of a yaw: in the frame rotated by yaw, the rectangle enclosing at least
/// k = ceil(box_enclose_fraction * N) of the N points with the smallest area among the centrally
/// trimmed rectangles [u_(m), u_(N-1-m)] x [v_(m), v_(N-1-m)] (u_(i), v_(i) the sorted
/// coordinates, the same number m of points cut from each of the four tails, m the largest with
/// at least k points inside); the smallest area wins (the first on a tie). The box is then placed
/// at the centre of the winning yaw's rectangle with its x side along either rectangle axis (yaw
/// or yaw + pi / 2; a square has one placement). The first placement is the one whose extents
/// match the known sides better (|extent_u - side_x| + |extent_v - side_y| against the swapped
/// sum). Each placement is refined as in fit_cylinder (the mode chosen once, for both), over (x, y,
/// yaw) with the rectangle's signed distance, and the one with the smaller truncated score, the
/// mean over all points of min(e, inlier_distance_m)^2 (e its refinement residual), wins, the
/// first on a tie: the extents alone could pick the wrong placement of a near-square box (or of
/// an outline, whose trimmed extents are short of its sides).
/// yaw_rad is returned in [0, pi); a square is also symmetric under a quarter turn, which the fit
/// cannot tell. Fewer than 2 points, or only coincident pairs, give ok = false. Throws like
/// fit_cylinder (side_x_m and side_y_m finite and > 0).
PoseEstimate2D fit_box(const std::vector<Eigen::Vector2d>& points, double side_x_m, double side_y_m,
                       const RansacParams& params);

/// fit_cylinder or fit_box for the shape's kind (height_m is not used). Throws like those.
PoseEstimate2D fit_shape(const std::vector<Eigen::Vector2d>& points, const KnownShape& shape,
                         const RansacParams& params);

/// Signed distance [m] from `point` to the footprint of `shape` at (center_xy, yaw_rad): negative
/// inside, zero on the outline, positive outside; its absolute value is the distance to the
/// outline. Circle: ‖p - c‖ - r. Rectangle, with q the point in the box frame and h the half
/// sides: ‖max(|q| - h, 0)‖ outside, max(|q_x| - h_x, |q_y| - h_y) inside. Throws
/// std::invalid_argument for a bad shape (dimensions of its kind not finite and > 0).
double signed_distance(const KnownShape& shape, const Eigen::Vector2d& center_xy, double yaw_rad,
                       const Eigen::Vector2d& point);

/// Expected error of the fitted footprint's outline: the point noise and the pose error together,
/// as the standard deviations of a Gaussian blur oriented with the object [m].
struct FootprintParams {
  double sigma_along_m = 0.005;   // box: along its x axis (side_x_m); see footprint_probability
  double sigma_across_m = 0.005;  // box: along its y axis (side_y_m)
};

/// p(point inside the object), the ideal footprint at (center_xy, yaw_rad) blurred by a Gaussian.
/// Box: with q the point in the box frame and h the half sides, the blur N(0, diag(sigma_along^2,
/// sigma_across^2)) in the box frame is separable, so exactly
///   p = [Phi((h_x - |q_x|) / s_a) - Phi((-h_x - |q_x|) / s_a)] *
///       [Phi((h_y - |q_y|) / s_c) - Phi((-h_y - |q_y|) / s_c)].
/// On a side (|q_x| = h_x, say) the first factor is Phi(0) - Phi(-2 h_x / s_a) = 0.5 by the
/// symmetry of the CDF, up to the far side's tail Phi(-2 h_x / s_a); at the middle of the side the
/// second factor is 1 - 2 Phi(-h_y / s_c), so p = 0.5 and, at a corner, 0.25, up to tails of the
/// blur beyond the other sides (below 1e-15 once every half side is 8 sigmas). Cylinder: a cylinder
/// has no axis to orient the blur with (its yaw is arbitrary), so the blur is isotropic with s^2 =
/// (sigma_along^2 + sigma_across^2) / 2, and p = Phi((r - ‖p - c‖) / s), the radial normal CDF: the
/// probability for the half-plane tangent to the circle at the point's nearest outline point. It is
/// 0.5 exactly on the circle; the exact probability of the disc (a Rice CDF) is lower by about 0.2
/// s / r there, so the exact 0.5 contour lies about s^2 / (2 r) inside the circle (0.4 mm for s = 5
/// mm, r = 3 cm). Throws std::invalid_argument for a bad shape, a non-finite centre, yaw or point,
/// or a sigma not finite and > 0.
double footprint_probability(const KnownShape& shape, const Eigen::Vector2d& center_xy,
                             double yaw_rad, const FootprintParams& params,
                             const Eigen::Vector2d& point);

/// Default floor of the recognition variance: the stereo floor, (0.002 m)^2, so that neither
/// sensor's measurements lock a cell against the other's.
inline constexpr double kDefaultMinRecognitionVarianceM2 = kDefaultMinStereoVarianceM2;

/// Recognition measurement variance R2 = sqrt(p (1 - p)) * sigma2_m^2 (thesis eq. 4.33), floored
/// at min_variance_m2. R2 -> 0 as p -> 1 (deep inside the footprint p is 1 in double precision),
/// which would make the Kalman filter treat the height as exact and close the cell to every later
/// measurement; the floor, as for stereo_variance, keeps it open. Throws std::invalid_argument for
/// p not in [0, 1], sigma2_m not finite and > 0, or min_variance_m2 not finite and > 0.
double recognition_variance(double p, double sigma2_m,
                            double min_variance_m2 = kDefaultMinRecognitionVarianceM2);

/// The cells a recognised object measures; parallel vectors in increasing cell index (index
/// v * cols + w).
struct RecognitionMeasurement {
  std::vector<std::size_t> cells;
  std::vector<double> height_m;     // the object's known height
  std::vector<double> variance_m2;  // R2 = recognition_variance(probability, sigma2_m, floor)
  std::vector<double> probability;  // p(cell centre inside), > 0.5
};

/// Measurement of the grid cells by a recognised object (eq. 4.32-4.33): every cell of `spec`
/// whose centre ((w + 0.5) dx, (v + 0.5) dy) has footprint_probability > 0.5 (strictly) gets
/// shape.height_m with variance recognition_variance(p, sigma2_m, min_variance_m2). Only cells
/// within the shape's circumradius plus 10 sigma of its centre are evaluated (beyond, p < 1e-23).
/// Throws std::invalid_argument for pose.ok false (a failed fit is no measurement), a non-finite
/// pose, a bad shape (dimensions or height_m not finite and > 0), a bad spec (cols or rows < 1,
/// sizes not finite and > 0), a sigma not finite and > 0, or a bad sigma2_m or min_variance_m2.
RecognitionMeasurement recognition_heights(
    const PoseEstimate2D& pose, const KnownShape& shape, const HeightGridSpec& spec,
    const FootprintParams& footprint, double sigma2_m,
    double min_variance_m2 = kDefaultMinRecognitionVarianceM2);

}  // namespace tabletop::maps
