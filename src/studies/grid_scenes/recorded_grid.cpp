#include "grid_scenes/recorded_grid.hpp"

#include <cmath>
#include <set>

#include "tabletop/core/error.hpp"
#include "tabletop/maps/footprint.hpp"

namespace tabletop::studies::grid_scenes {

std::vector<double> point_log_odds(const maps::CloudGrid& g, double p_point_occupied,
                                   double p_point_free) {
  const auto log_odds = [](double p) { return std::log(p / (1 - p)); };
  const double l_occ = log_odds(p_point_occupied);
  const double l_free = log_odds(p_point_free);
  std::vector<double> l(g.evidence.size(), 0.0);
  for (std::size_t c = 0; c < g.evidence.size(); ++c) {
    if (g.evidence[c] == maps::CellEvidence::kOccupied) l[c] = g.object_points[c] * l_occ;
    if (g.evidence[c] == maps::CellEvidence::kFree) l[c] = g.table_points[c] * l_free;
  }
  return l;
}

RecordedGridScene load_recorded_grid_scene(const std::filesystem::path& file,
                                           const maps::CloudGridParams& params,
                                           double plane_inlier_distance_m, double p_point_occupied,
                                           double p_point_free, std::uint64_t seed) {
  const recorded::TableScene ts = recorded::load_table_scene(file, plane_inlier_distance_m, seed);
  if (ts.cloud.labels.empty())
    throw DataError(file.string() +
                    ": no 'label' field: the exploration's truth needs the "
                    "objects' labels");
  const maps::CloudGrid g =
      maps::project_cloud_to_grid(ts.cloud.points, ts.cloud.sensor_origin, ts.plane.normal,
                                  ts.plane.offset, ts.plane.inliers, params);
  std::vector<int> object(ts.cloud.labels.size());
  std::set<int> objects;
  for (std::size_t i = 0; i < object.size(); ++i) {
    object[i] = recorded::mosd_object(ts.cloud.labels[i]);
    if (object[i] >= 0) objects.insert(object[i]);
  }
  if (objects.empty())
    throw DataError(file.string() + ": no labelled object (labels >= 20, the mOSD scheme)");
  RecordedGridScene r;
  r.name = file.filename().string();
  r.objects = objects.size();
  r.scene.scene.cols = g.cols;
  r.scene.scene.rows = g.rows;
  r.scene.scene.occupied = maps::object_footprints(g, ts.cloud.points, object, params.max_height_m);
  r.scene.camera = maps::OccupancyGrid(g.cols, g.rows);
  r.scene.camera.log_odds = point_log_odds(g, p_point_occupied, p_point_free);
  r.scene.arm_anchor = g.sensor_cell - Eigen::Vector2d(0.5, 0.5);  // cell centres at (w, v)
  return r;
}

}  // namespace tabletop::studies::grid_scenes
