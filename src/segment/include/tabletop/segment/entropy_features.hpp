#pragma once
// Entropy features of a segment (thesis ch. 5.2): a single object tends to be homogeneous in
// colour and compact in 3D, so the entropy of its attribute histograms is low; a hypothesis that
// merges two objects spreads over more colours and more space. Each feature is one normalised
// histogram's Shannon entropy H = -sum p ln p divided by its maximum ln(bins), in [0, 1].
//
// Frame: the points are in a table frame (z up, the table the plane z = 0) [m]. The segment's
// oriented box (BB) comes from the points projected onto the table: its x axis is the major
// eigenvector of the projection's covariance, y the minor, z up.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/image.hpp"  // Rgb

namespace tabletop::segment {

/// Hue of an RGB colour in degrees [0, 360), the HSV hexcone's angle (as OpenCV's cvtColor to
/// HSV, before its halving): red 0, green 120, blue 240. A grey (max == min) has no hue; it is
/// given 0 by the same convention as OpenCV.
double hue_degrees(const Rgb& colour);

/// Shannon entropy of the histogram `counts` (non-negative) divided by ln(counts.size()), in
/// [0, 1]: a uniform histogram gives 1, a histogram with one non-empty bin 0. Empty bins
/// contribute 0 (p ln p -> 0). Throws tabletop::DataError when there are fewer than 2 bins, a
/// count is negative or not finite, or every count is 0.
double normalized_entropy(const std::vector<double>& counts);

/// The table-aligned oriented box of a segment.
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  // centre of the box [m]
  // Columns: x (major axis on the table), y (minor axis on the table), z = table up (0, 0, 1).
  // Right-handed. x and y have a deterministic sign: x's first non-zero component of (x0, x1) is
  // made positive, then y = z cross x.
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();  // full side lengths along x, y, z [m]
  /// The point's coordinates in the box frame, relative to the centre [m].
  Eigen::Vector3d to_box(const Eigen::Vector3d& p) const { return axes.transpose() * (p - center); }
};

/// The box of `points` (table frame): the axes from the eigenvectors of the 2D covariance of
/// (x, y), the extent and centre from the points' range along each axis (z from min to max
/// height). Throws tabletop::DataError for an empty set or a non-finite point.
OrientedBox table_aligned_box(const std::vector<Eigen::Vector3f>& points);

/// Histogram resolutions. The BB features divide the box into bb_bins parts per axis, so they
/// are normalised to the box's size; the fixed-grid features use cubes of grid_cell_m on a grid
/// of grid_size_m per side centred on the box and aligned with it, so they measure how much of a
/// fixed volume the segment fills (the thesis tied the grid's size to the visible scene).
struct EntropyParams {
  int hue_bins = 30;          // bins over [0, 360) degrees
  int bb_bins = 10;           // per axis of the box: voxels bb_bins^3, slices bb_bins
  double grid_cell_m = 0.01;  // voxel and slice width of the fixed grid [m]
  double grid_size_m = 0.40;  // side of the fixed grid [m]; points outside are clamped to it
};

/// Throws tabletop::DataError naming the field when a value is invalid (bins < 2, a cell or
/// size not finite and > 0, or grid_size_m / grid_cell_m not an integer count of at least 2 cells
/// within 1e-9, or more than 400 cells per axis).
void validate(const EntropyParams& params);

/// The features, each in [0, 1].
enum class Feature {
  kHue,         // 1. hue histogram
  kBbVoxels,    // 2. 3D voxels over the box
  kGridVoxels,  // 3. 3D voxels of the fixed grid
  kBbX,         // 4. slices along the box's x, y, z
  kBbY,
  kBbZ,
  kGridX,  // 5. fixed-width slices along the grid's x, y, z
  kGridY,
  kGridZ,
};
inline constexpr int kFeatureCount = 9;

/// The feature's name in tables: hue, bb_voxels, grid_voxels, bb_x, bb_y, bb_z, grid_x, grid_y,
/// grid_z.
const char* feature_name(Feature feature);
/// Every feature in enum order.
std::array<Feature, kFeatureCount> all_features();

struct EntropyFeatures {
  std::array<double, kFeatureCount> value{};  // indexed by Feature
  OrientedBox box;
  double operator[](Feature f) const { return value[static_cast<int>(f)]; }
};

/// The entropy features of a segment of points (table frame [m]) and their colours. A box side
/// shorter than 1e-9 m puts every point into that axis's middle bin. Throws tabletop::DataError
/// for mismatched sizes, no point, a non-finite point, or invalid params.
EntropyFeatures entropy_features(const std::vector<Eigen::Vector3f>& points,
                                 const std::vector<Rgb>& colours, const EntropyParams& params);

/// The combined vector of eq. 5.2: hue, fixed-grid voxels, BB voxels, fixed-grid x, y, z slices,
/// BB y slices (7 values, in that order).
std::vector<Feature> combined_features();

}  // namespace tabletop::segment
