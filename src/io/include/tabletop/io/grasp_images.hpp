#pragma once
// Labelled grasp images from disk: PNG images and masks, and the grasp rectangles of the Jacquard
// and Cornell datasets (../shared/data/grasp_images/). A grasp point is a rectangle's centre.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/image.hpp"

namespace tabletop::io {

/// An oriented grasp rectangle in image pixels (x right, y down).
struct GraspRectangle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double angle_rad = 0;   // of the opening direction, counter-clockwise as displayed
  double opening_px = 0;  // along the opening direction (the gripper's stroke)
  double jaw_px = 0;      // across it (the jaws' size)
  std::array<Eigen::Vector2d, 4> corners{};  // in order around the rectangle
};

struct LabelledImage {
  std::string name;  // file stem without the _RGB / r suffix
  RgbImage image;
  Mask mask;  // 1 = object; empty (0 x 0) when the dataset has none (Cornell)
  std::vector<GraspRectangle> grasps;
};

/// An 8-bit PNG (or any format OpenCV reads) as RGB. DataError naming the file when missing or
/// unreadable.
RgbImage read_rgb_image(const std::filesystem::path& path);
/// A grey or colour image as a mask: 1 where any channel is non-zero. DataError as above.
Mask read_mask_image(const std::filesystem::path& path);

/// An image as PNG bytes (8-bit RGB), which read_rgb_image, OpenCV and imageio read back
/// exactly. Throws std::invalid_argument for an image failing check_image.
std::string png_bytes(const RgbImage& image);
/// A mask as an 8-bit grey PNG: 255 where set, 0 elsewhere (read_mask_image reads it back).
std::string png_bytes(const Mask& mask);

/// Jacquard's `*_grasps.txt`: one grasp per line, `x;y;theta_deg;opening;jaw_size` in pixels
/// (theta clockwise as displayed, i.e. counter-clockwise in image coordinates with y down; this
/// puts both jaw ends of 80% of the 3,061 grasps of the shipped sample off the object's mask,
/// against 50% with the opposite sign, and is how GG-CNN's loader reads it). DataError naming the
/// file and line for a line that is not five finite numbers, a negative size, or a file without
/// grasps.
std::vector<GraspRectangle> read_jacquard_grasps(const std::filesystem::path& path);

/// Cornell's `pcdNNNNcpos.txt`: four `x y` corner lines per rectangle. A rectangle with a NaN
/// corner is skipped (the dataset marks unusable ones so). DataError naming the file and line for
/// a line that is not two numbers or a count of lines not a multiple of four.
std::vector<GraspRectangle> read_cornell_grasps(const std::filesystem::path& path);

/// Every view `<k>_<id>_RGB.png` under `dir` (recursively), with its `_mask.png` and
/// `_grasps.txt`, sorted by path. DataError naming the file for a missing companion, a mask of
/// another size than its image, or a mask without an object pixel; and for a folder without views.
std::vector<LabelledImage> load_jacquard(const std::filesystem::path& dir);

/// Cornell's `pcdNNNNr.png` with its `pcdNNNNcpos.txt` (no mask).
LabelledImage load_cornell(const std::filesystem::path& rgb_png);
/// Every `pcd*r.png` under `dir` (recursively, links followed as load_jacquard does), sorted by
/// path, each with its grasps. DataError naming the folder when there is none.
std::vector<LabelledImage> load_cornell_dir(const std::filesystem::path& dir);

}  // namespace tabletop::io
