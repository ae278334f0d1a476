#include "objects/real_views.hpp"

#include <cmath>
#include <filesystem>

#include "recorded/recorded_scenes.hpp"
#include "tabletop/segment/support_plane.hpp"

namespace tabletop::studies::objects {

namespace fs = std::filesystem;

RealViews read_real_views(const RealViewOptions& o, const harness::RunEnv& env, const Params& p) {
  const fs::path dir = recorded::resolve_path(o.dir, "recorded.dir", env, p);
  if (!fs::is_directory(dir / "frames") || !fs::is_directory(dir / "models"))
    p.fail("recorded.dir", "'" + dir.string() + "' has no frames/ and models/ folders");
  RealViews v;
  v.model_names = io::ycb_video_model_names(dir / "models");
  for (const auto& n : v.model_names)
    v.model_points.push_back(io::read_xyz_points(dir / "models" / n / "points.xyz"));
  const auto max_views = static_cast<std::size_t>(o.max_views);
  for (const auto& id : io::ycb_video_frame_ids(dir / "frames")) {
    v.frames.push_back(io::read_ycb_video_frame(dir / "frames", id, v.model_names));
    for (std::size_t k = 0; k < v.frames.back().objects.size(); ++k)
      if (max_views == 0 || v.views.size() < max_views)
        v.views.emplace_back(v.frames.size() - 1, k);
  }
  return v;
}

TrialGrid real_view_grid(const RealViews& v) {
  std::vector<std::vector<Cell>> keys;
  for (const auto& [frame, object] : v.views)
    keys.push_back({v.frames[frame].objects[object].model, v.frames[frame].id});
  return TrialGrid().add_compound({"object", "frame"}, std::move(keys));
}

RealView prepare_real_view(const RealViews& v, std::size_t i, double table_inlier_m,
                           std::uint64_t plane_seed) {
  RealView rv;
  const io::YcbVideoFrame& f = v.frames[v.views[i].first];
  const io::YcbVideoObject& obj = f.objects[v.views[i].second];
  for (std::size_t k = 0; k < v.model_names.size(); ++k)
    if (v.model_names[k] == obj.model) rv.model = k;
  auto back_project = [&](int u, int w) {
    const double z = f.depth_m[static_cast<std::size_t>(w) * f.width + u];
    return Eigen::Vector3d((u - f.cx) * z / f.fx, (w - f.cy) * z / f.fy, z);
  };
  // The table: the dominant plane of the frame (every other pixel).
  std::vector<Eigen::Vector3f> scene;
  for (int w = 0; w < f.height; w += 2)
    for (int u = 0; u < f.width; u += 2)
      if (std::isfinite(f.depth_m[static_cast<std::size_t>(w) * f.width + u]))
        scene.push_back(back_project(u, w).cast<float>());
  segment::PlaneFitParams pp;
  pp.inlier_distance_m = table_inlier_m;
  pp.seed = plane_seed;
  const segment::PlaneFit plane = segment::fit_support_plane(scene, Eigen::Vector3f::Zero(), pp);
  std::vector<Eigen::Vector3d> cam_cloud;
  std::vector<std::uint8_t> mask(f.label.size(), 0);
  for (int w = 0; w < f.height; ++w)
    for (int u = 0; u < f.width; ++u) {
      const std::size_t k = static_cast<std::size_t>(w) * f.width + u;
      if (f.label[k] != obj.class_index) continue;
      mask[k] = 1;
      if (std::isfinite(f.depth_m[k])) cam_cloud.push_back(back_project(u, w));
    }
  if (!plane.ok) {
    rv.status = "no_table";
    rv.error = "no table plane in frame " + f.id + ": " + plane.message;
    return rv;
  }
  if (cam_cloud.size() < 50) {
    rv.status = "too_few_points";
    rv.error = std::to_string(cam_cloud.size()) + " object points with a depth";
    return rv;
  }
  // Table frame: the plane's, its origin the object's centroid dropped onto the plane.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& q : cam_cloud) centroid += q;
  centroid /= static_cast<double>(cam_cloud.size());
  rv.table_from_camera = recorded::table_from_camera(plane, centroid);
  for (const auto& q : cam_cloud) rv.cloud.push_back(rv.table_from_camera * q);
  rv.geom.width = f.width, rv.geom.height = f.height;
  rv.geom.fx = f.fx, rv.geom.fy = f.fy, rv.geom.cx = f.cx, rv.geom.cy = f.cy;
  rv.geom.camera_from_table = rv.table_from_camera.inverse();
  rv.geom.depth_m = f.depth_m;
  rv.geom.mask = std::move(mask);
  rv.truth = rv.table_from_camera * obj.camera_from_object;
  return rv;
}

}  // namespace tabletop::studies::objects
