#pragma once
// Reading point clouds stored as PCD files (PCL's Point Cloud Data format, any of the ascii, binary
// and binary_compressed encodings). The cloud is returned as a plain type so that no PCL header
// leaks into the rest of the project.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/image.hpp"  // Rgb

namespace tabletop::io {

/// A point cloud as read from a file. Every point of the file is kept, in file order (row-major for
/// organised clouds), so that index i of `points` is pixel (i % width, i / width) of an organised
/// cloud and matches `labels[i]`.
struct PointCloud {
  /// Positions [m] in the sensor frame. An invalid point (any coordinate not finite, e.g. a Kinect
  /// pixel without depth) is stored with all three coordinates NaN.
  std::vector<Eigen::Vector3f> points;
  /// Per-point label of the file's `label` field; empty when the file has no `label` field.
  std::vector<std::uint32_t> labels;
  /// Per-point colour of the file's packed `rgba` or `rgb` field; empty when it has neither.
  std::vector<Rgb> colours;
  /// Columns and rows; organised (image-like) when height > 1. width * height == points.size().
  std::uint32_t width = 0;
  std::uint32_t height = 1;
  /// Sensor position [m] in the cloud's frame: the translation of the file's VIEWPOINT. The
  /// VIEWPOINT orientation is neither kept nor applied: points stay as stored in the file.
  Eigen::Vector3f sensor_origin = Eigen::Vector3f::Zero();

  /// Number of points whose three coordinates are finite.
  std::size_t count_finite() const;

  bool is_organised() const { return height > 1; }
};

/// Reads a PCD file: its header is checked in full first; ascii and binary bodies are read here
/// (every value of an ascii line parsed as its field's type), binary_compressed ones by PCL's
/// reader. Fields x, y, z (float32 or float64) are required; a field
/// named `label` (any integer type) is read into `labels` and a packed `rgba` / `rgb` field into
/// `colours` when present; other fields are ignored.
/// Throws tabletop::DataError("<path>: ...") when the file is missing, cannot be parsed, has no
/// x/y/z field, holds zero points or a coordinate beyond +-10 km (not metres). PCL's own console
/// messages are silenced: every problem is reported by the error, naming the file.
/// The PCL version this was built with (for run manifests).
std::string pcl_version();

PointCloud read_pcd(const std::filesystem::path& path);

/// The regular files ending in ".pcd" (any letter case) directly inside `dir`, sorted naturally by
/// file name: digit runs compare as numbers, so learn2.pcd comes before learn10.pcd.
/// Throws tabletop::DataError when `dir` is not an existing directory or holds no .pcd file, and
/// naming the link for a .pcd symbolic link whose target is missing.
std::vector<std::filesystem::path> list_pcd_files(const std::filesystem::path& dir);

}  // namespace tabletop::io
