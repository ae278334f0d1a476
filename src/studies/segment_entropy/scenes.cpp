#include "segment_entropy/scenes.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "recorded/recorded_scenes.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/io/grasp_images.hpp"
#include "tabletop/io/pcd.hpp"
#include "tabletop/io/ycb_video.hpp"
#include "tabletop/segment/hypotheses.hpp"
#include "tabletop/segment/support_plane.hpp"
#include "tabletop/synth/stereo_camera.hpp"

namespace tabletop::studies::segment_entropy {
namespace {

synth::ColouredSceneParams scene_params(const Options& o) {
  synth::ColouredSceneParams p;
  p.min_objects = o.scene.min_objects;
  p.max_objects = o.scene.max_objects;
  p.placements.clear();
  for (const std::string& name : o.scene.placements)
    p.placements.push_back(*placement_from_name(name));
  p.max_gap_m = o.scene.max_gap_m;
  p.similar_colours = o.scene.similar_colours;
  p.similar_hue_deg = o.scene.similar_hue_deg;
  p.texture_deg = o.scene.texture_deg;
  p.hue_noise_deg = o.scene.hue_noise_deg;
  return p;
}

// Points in the camera frame -> the robot's table frame: the support plane fitted to them (z its
// normal, towards the camera), x the camera's x on the plane, the origin below the camera. The
// transform is returned; the points and camera are replaced.
void to_fitted_table_frame(SceneData& s, const std::vector<Eigen::Vector3f>& cam_points,
                           const Eigen::Vector3f& sensor_origin, const Options& o,
                           std::uint64_t seed) {
  segment::PlaneFitParams pf;
  pf.inlier_distance_m = o.segmentation.plane_inlier_m;
  pf.seed = seed;
  const segment::PlaneFit plane = segment::fit_support_plane(cam_points, sensor_origin, pf);
  if (!plane.ok) throw DataError(s.name + ": no table plane found: " + plane.message);
  const Eigen::Isometry3d t = recorded::table_from_camera(plane, sensor_origin.cast<double>());
  s.points.resize(cam_points.size());
  for (std::size_t i = 0; i < cam_points.size(); ++i) {
    s.points[i] = (t * cam_points[i].cast<double>()).cast<float>();
  }
  s.camera = t * sensor_origin.cast<double>();
  s.above = segment::points_above_plane(s.points, Eigen::Vector3d::UnitZ(), 0.0,
                                        o.segmentation.min_height_m, o.segmentation.max_height_m);
}

// Keeps the finite points (and their colours, objects, pixels) only.
void keep_finite(std::vector<Eigen::Vector3f>& pts, SceneData& s) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (!pts[i].allFinite()) continue;
    pts[k] = pts[i];
    s.colours[k] = s.colours[i];
    s.object[k] = s.object[i];
    s.pixel[k] = s.pixel[i];
    ++k;
  }
  pts.resize(k);
  s.colours.resize(k);
  s.object.resize(k);
  s.pixel.resize(k);
}

}  // namespace

synth::ColouredScene synthetic_scene(const Options& o, std::uint64_t seed,
                                     const std::string& stream, std::size_t i) {
  Rng rng = Rng::derive(seed, "segment-entropy/" + stream, i);
  return synth::generate_coloured_scene(scene_params(o), rng);
}

SceneData render_scene(const synth::ColouredScene& scene, const Options& o, std::uint64_t seed,
                       const std::string& name) {
  synth::StereoParams sp;
  sp.intrinsics.width = o.camera.width;
  sp.intrinsics.height = o.camera.height;
  sp.intrinsics.fx = sp.intrinsics.fy = 525.0;  // a Kinect-class lens, the image cropped
  sp.intrinsics.cx = (o.camera.width - 1) / 2.0;
  sp.intrinsics.cy = (o.camera.height - 1) / 2.0;
  sp.disparity_noise_px = o.camera.disparity_noise_px;
  synth::Scene3DParams table;
  table.table_size_x_m = scene.scene.table_size_x_m;
  table.table_size_y_m = scene.scene.table_size_y_m;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  for (const synth::Object3D& obj : scene.scene.objects) {
    const Eigen::Vector2d c = obj.center_xy();
    target += Eigen::Vector3d(c.x(), c.y(), 0.5 * obj.top_height_m());
  }
  target /= static_cast<double>(std::max<std::size_t>(1, scene.scene.objects.size()));
  const synth::CameraPose pose =
      synth::head_pose_fixating(synth::default_head_position(table), target);
  Rng noise(seed);
  const synth::DepthImage depth = synth::render_depth(scene.scene, pose, sp, &noise);
  const synth::Cloud3D cloud = synth::to_table_cloud(depth, pose, sp.intrinsics, 1);
  SceneData s;
  s.name = name;
  s.width = sp.intrinsics.width;
  s.height = sp.intrinsics.height;
  Rng colour_rng(mix64(seed ^ 0xc0105));
  s.colours =
      synth::point_colours(scene, scene_params(o), cloud.points, cloud.object_id, colour_rng);
  s.object.resize(cloud.object_id.size());
  for (std::size_t i = 0; i < cloud.object_id.size(); ++i) {
    s.object[i] = cloud.object_id[i] >= 0 ? cloud.object_id[i] : -1;
  }
  s.pixel = cloud.pixel;
  // The robot does not know the table frame: it fits the plane to the points in its camera frame.
  const Eigen::Isometry3d camera_from_table = pose.table_from_camera.inverse();
  std::vector<Eigen::Vector3f> cam(cloud.points.size());
  for (std::size_t i = 0; i < cam.size(); ++i) {
    cam[i] = (camera_from_table * cloud.points[i].cast<double>()).cast<float>();
  }
  to_fitted_table_frame(s, cam, Eigen::Vector3f::Zero(), o, mix64(seed ^ 0x5e9e17));
  s.touching = segment::touching_objects(s.points, s.object, o.segmentation.touch_distance_m);
  return s;
}

SceneData mosd_scene(const std::filesystem::path& file, const Options& o, std::uint64_t seed) {
  const io::PointCloud cloud = io::read_pcd(file);
  SceneData s;
  s.name = file.filename().string();
  if (cloud.labels.empty()) throw DataError(file.string() + ": no label field");
  if (cloud.colours.empty()) throw DataError(file.string() + ": no rgb / rgba field");
  s.width = static_cast<int>(cloud.width);
  s.height = static_cast<int>(cloud.height);
  std::vector<Eigen::Vector3f> cam = cloud.points;
  s.colours = cloud.colours;
  s.object.resize(cam.size());
  s.pixel.resize(cam.size());
  const int stride = o.recorded.stride;
  for (std::size_t i = 0; i < cam.size(); ++i) {
    s.object[i] = recorded::mosd_object(cloud.labels[i]);
    s.pixel[i] = static_cast<int>(i);
    const std::size_t u = i % cloud.width, v = i / cloud.width;
    if (u % stride != 0 || v % stride != 0) cam[i].x() = NAN;  // off the sampling lattice
  }
  keep_finite(cam, s);
  to_fitted_table_frame(s, cam, cloud.sensor_origin, o,
                        Rng::derive(seed, "segment-entropy/plane/" + s.name, 0).next_u64());
  s.touching = segment::touching_objects(s.points, s.object, o.segmentation.touch_distance_m);
  return s;
}

SceneData ycb_video_scene(const std::filesystem::path& dir, const std::string& id, const Options& o,
                          std::uint64_t seed) {
  const std::vector<std::string> models = io::ycb_video_model_names(dir / "models");
  const io::YcbVideoFrame f = io::read_ycb_video_frame(dir / "frames", id, models);
  const RgbImage rgb = io::read_rgb_image(dir / "frames" / (id + "-color.png"));
  if (rgb.width != f.width || rgb.height != f.height) {
    throw DataError((dir / "frames" / (id + "-color.png")).string() + ": " +
                    std::to_string(rgb.width) + " x " + std::to_string(rgb.height) +
                    " pixels, the depth image has " + std::to_string(f.width) + " x " +
                    std::to_string(f.height));
  }
  SceneData s;
  s.name = id;
  s.width = f.width;
  s.height = f.height;
  std::vector<Eigen::Vector3f> cam;
  const int stride = o.recorded.stride;
  for (int v = 0; v < f.height; v += stride) {
    for (int u = 0; u < f.width; u += stride) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      const float z = f.depth_m[i];
      if (!(std::isfinite(z) && z > 0)) continue;
      cam.emplace_back(static_cast<float>((u - f.cx) / f.fx * z),
                       static_cast<float>((v - f.cy) / f.fy * z), z);
      const std::size_t c = rgb.index(u, v);
      s.colours.push_back({rgb.rgb[c], rgb.rgb[c + 1], rgb.rgb[c + 2]});
      s.object.push_back(f.label[i] > 0 ? static_cast<int>(f.label[i]) : -1);
      s.pixel.push_back(static_cast<int>(i));
    }
  }
  to_fitted_table_frame(s, cam, Eigen::Vector3f::Zero(), o,
                        Rng::derive(seed, "segment-entropy/plane/" + s.name, 0).next_u64());
  s.touching = segment::touching_objects(s.points, s.object, o.segmentation.touch_distance_m);
  return s;
}

std::vector<int> seen_objects(const SceneData& s) {
  std::vector<int> seen(s.object.size(), -1);
  for (int i : s.above) seen[static_cast<std::size_t>(i)] = s.object[static_cast<std::size_t>(i)];
  return seen;
}

}  // namespace tabletop::studies::segment_entropy
