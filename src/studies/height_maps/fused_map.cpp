#include "height_maps/fused_map.hpp"

#include <cmath>

#include "tabletop/core/rng.hpp"
#include "tabletop/maps/cloud_grid.hpp"
#include "tabletop/maps/kalman_height.hpp"
#include "tabletop/maps/recognition_sensor.hpp"
#include "tabletop/synth/scene3d.hpp"

namespace tabletop::studies::height_maps {
namespace {

// The stereo clouds' voxel votes, fused per cell with the stereo variance; the variance floor
// (a quarter of the cell area) also bounds the recognition sensor's.
struct Votes {
  maps::HeightFusion fusion;
  double floor_m2;
};

Votes fuse_votes(const Options& o, const std::vector<maps::Cloud>& clouds,
                 const maps::HeightGridSpec& spec, double cell_m) {
  maps::VoxelVoteParams vp = o.votes;
  vp.resolution_m = cell_m;
  const maps::HeightMeasurement hm = maps::heights_from_clouds(clouds, spec, vp);
  Votes v{maps::HeightFusion(spec.cols, spec.rows), 0.25 * cell_m * cell_m};
  for (std::size_t c = 0; c < hm.measured.size(); ++c)
    if (hm.measured[c])
      v.fusion.update(c, hm.height_m[c],
                      maps::stereo_variance(hm.cost[c], o.fusion.sigma1_m, v.floor_m2));
  return v;
}

FusedMap to_map(const maps::HeightFusion& fusion, int cols, int rows, double cell_m) {
  FusedMap m;
  m.cols = cols;
  m.rows = rows;
  m.cell_m = cell_m;
  m.known = fusion.known_mask();
  m.mean.assign(m.known.size(), NAN);
  m.variance.assign(m.known.size(), NAN);
  for (std::size_t c = 0; c < m.known.size(); ++c)
    if (m.known[c]) m.mean[c] = fusion.mean(c), m.variance[c] = fusion.variance(c);
  m.fusion = fusion;
  return m;
}

}  // namespace

FusedMap sense_and_fuse(const Options& o, std::uint64_t seed, std::size_t scene_index,
                        int resolution, bool recognition) {
  Rng rng = Rng::derive(seed, "height-maps/scene", scene_index);
  synth::Scene3DParams sp;
  sp.table_size_x_m = sp.table_size_y_m = o.scene.table_size_m;
  sp.objects = o.scene.objects;
  sp.p_cylinder = o.scene.p_cylinder;
  const synth::Scene3D scene = synth::generate_scene3d(sp, rng);
  const Eigen::Vector3d head = synth::default_head_position(sp);
  std::vector<maps::Cloud> clouds;
  std::vector<std::pair<const synth::Object3D*, std::vector<Eigen::Vector2d>>> fixated;
  for (int obs = 0; obs < o.camera.observations; ++obs) {
    Eigen::Vector3d target(0.5 * sp.table_size_x_m, 0.5 * sp.table_size_y_m, 0.0);
    const synth::Object3D* looked_at = nullptr;
    if (!scene.objects.empty()) {
      const auto& obj = scene.objects[rng.uniform_index(scene.objects.size())];
      looked_at = &obj;
      const Eigen::Vector2d c =
          obj.kind == synth::Object3D::Kind::kBox ? obj.box.center_xy : obj.cylinder.center_xy;
      target = Eigen::Vector3d(c.x(), c.y(), 0.5 * obj.top_height_m());
    }
    const synth::CameraPose pose = synth::head_pose_fixating(head, target);
    const synth::DepthImage depth = synth::render_depth(scene, pose, o.camera.stereo, &rng);
    const synth::Cloud3D cloud =
        synth::to_table_cloud(depth, pose, o.camera.stereo.intrinsics, o.camera.cloud_stride);
    clouds.push_back({cloud.points, cloud.sensor_origin});
    if (looked_at) {
      // Segmentation and recognition are taken as given (the renderer's object ids and the
      // scene's dimensions stand for the thesis's database); the pose is estimated from the
      // object's points projected onto the table.
      std::vector<Eigen::Vector2d> pts;
      for (std::size_t k = 0; k < cloud.points.size(); ++k)
        if (cloud.object_id[k] == looked_at->id)
          pts.emplace_back(cloud.points[k].x(), cloud.points[k].y());
      fixated.emplace_back(looked_at, std::move(pts));
    }
  }
  maps::HeightGridSpec spec;
  spec.cols = spec.rows = resolution;
  spec.size_x_m = spec.size_y_m = sp.table_size_x_m;
  const double cell_m = sp.table_size_x_m / resolution;
  Votes v = fuse_votes(o, clouds, spec, cell_m);
  if (recognition) {
    maps::FootprintParams fp;
    fp.sigma_along_m = fp.sigma_across_m = o.fusion.footprint_sigma_m;
    for (std::size_t k = 0; k < fixated.size(); ++k) {
      const synth::Object3D& obj = *fixated[k].first;
      const maps::KnownShape shape =
          obj.kind == synth::Object3D::Kind::kBox
              ? maps::KnownShape::box(obj.box.size_m.x(), obj.box.size_m.y(), obj.box.size_m.z())
              : maps::KnownShape::cylinder(obj.cylinder.radius_m, obj.cylinder.height_m);
      maps::RansacParams rp;
      rp.seed = mix64(seed ^ mix64(scene_index * 131 + k));
      const maps::PoseEstimate2D pose = maps::fit_shape(fixated[k].second, shape, rp);
      if (!pose.ok) continue;  // too few of the object's points in view: no measurement
      const maps::RecognitionMeasurement rm =
          maps::recognition_heights(pose, shape, spec, fp, o.fusion.sigma2_m, v.floor_m2);
      for (std::size_t j = 0; j < rm.cells.size(); ++j)
        v.fusion.update(rm.cells[j], rm.height_m[j], rm.variance_m2[j]);
    }
  }
  FusedMap m = to_map(v.fusion, resolution, resolution, cell_m);
  m.truth = synth::height_map(scene, resolution, resolution);
  return m;
}

FusedMap fuse_recorded(const Options& o, const recorded::TableScene& ts) {
  const double cell = o.recorded.cell_size_m;
  maps::CloudGridParams gp;
  gp.cell_size_m = cell;
  gp.max_cells_per_side = 1000;
  const maps::CloudGrid grid =
      maps::project_cloud_to_grid(ts.cloud.points, ts.cloud.sensor_origin, ts.plane.normal,
                                  ts.plane.offset, ts.plane.inliers, gp);
  // The cloud in the table frame of that grid, then votes and fusion as for stereo.
  maps::Cloud table_cloud;
  table_cloud.sensor_origin = grid.table_from_sensor * ts.cloud.sensor_origin.cast<double>();
  for (const auto& q : ts.cloud.points)
    if (q.allFinite())
      table_cloud.points.push_back((grid.table_from_sensor * q.cast<double>()).cast<float>());
  maps::HeightGridSpec spec;
  spec.cols = grid.cols;
  spec.rows = grid.rows;
  spec.size_x_m = grid.cols * cell;
  spec.size_y_m = grid.rows * cell;
  FusedMap m = to_map(fuse_votes(o, {table_cloud}, spec, cell).fusion, grid.cols, grid.rows, cell);
  m.sensor_m = table_cloud.sensor_origin;
  return m;
}

void fuse_measurement(FusedMap& m, std::size_t cell, double z_m, double variance_m2) {
  m.fusion->update(cell, z_m, variance_m2);
  m.known[cell] = 1;
  m.mean[cell] = m.fusion->mean(cell);
  m.variance[cell] = m.fusion->variance(cell);
}

std::vector<std::size_t> known_cells(const FusedMap& m) {
  std::vector<std::size_t> out;
  for (std::size_t c = 0; c < m.known.size(); ++c)
    if (m.known[c]) out.push_back(c);
  return out;
}

Eigen::MatrixXd cell_centres(const FusedMap& m, const std::vector<std::size_t>& cells) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(cells.size()), 2);
  for (std::size_t k = 0; k < cells.size(); ++k)
    x.row(static_cast<Eigen::Index>(k))
        << (static_cast<double>(cells[k] % m.cols) + 0.5) * m.cell_m,
        (static_cast<double>(cells[k] / m.cols) + 0.5) * m.cell_m;
  return x;
}

}  // namespace tabletop::studies::height_maps
