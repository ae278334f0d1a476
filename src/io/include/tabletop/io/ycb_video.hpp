#pragma once
// YCB-Video RGB-D frames with ground-truth object poses (../shared/data/ycb_video/): the depth
// and instance-label images of a frame, its camera intrinsics and the 6-DoF pose of every
// labelled object; and the models as surface point samples in the poses' object frame.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tabletop::io {

struct YcbVideoObject {
  int class_index = 0;  // 1-based into the sorted model folder names; the label images' value
  std::string model;    // that folder's name, e.g. 025_mug
  Eigen::Isometry3d camera_from_object = Eigen::Isometry3d::Identity();
};

struct YcbVideoFrame {
  std::string id;  // e.g. 000001
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pinhole intrinsics [px]
  std::vector<float> depth_m;             // row-major; NaN where the sensor gave no depth (0)
  std::vector<std::uint8_t> label;        // row-major class index per pixel (0: background)
  std::vector<YcbVideoObject> objects;    // in the meta file's order
};

/// The model names: the sorted folder names under `models_dir` (the class indices' order).
/// DataError naming the folder when it is missing or empty.
std::vector<std::string> ycb_video_model_names(const std::filesystem::path& models_dir);

/// The frame ids under `frames_dir` (every `<id>-meta.json`), sorted. DataError when none.
std::vector<std::string> ycb_video_frame_ids(const std::filesystem::path& frames_dir);

/// Reads `<id>-depth.png` (uint16, metres = value / factor_depth), `<id>-label.png` and
/// `<id>-meta.json` (cls_indexes, poses as 3 x 4 [R|t] object-to-camera, intrinsic_matrix,
/// factor_depth). DataError naming the file and field for a missing file, an image of another
/// size, a class index outside the model list, a pose that is not a rotation to 1e-4, or a
/// non-positive focal length or depth factor.
YcbVideoFrame read_ycb_video_frame(const std::filesystem::path& frames_dir, const std::string& id,
                                   const std::vector<std::string>& model_names);

/// `x y z` per line [m] (a model's points.xyz). DataError naming the file and line for a line
/// that is not three finite numbers, and for a file without points.
std::vector<Eigen::Vector3d> read_xyz_points(const std::filesystem::path& path);

}  // namespace tabletop::io
