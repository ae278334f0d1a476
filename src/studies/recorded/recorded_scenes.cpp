#include "recorded/recorded_scenes.hpp"

#include <fnmatch.h>

#include <functional>
#include <string>

#include "tabletop/core/error.hpp"

namespace tabletop::studies::recorded {

std::filesystem::path resolve_path(const std::string& dir, const std::string& key,
                                   const harness::RunEnv& env, const Params& p) {
  std::filesystem::path path = dir;
  if (path.is_relative()) {
    if (env.data_root.empty())
      p.fail(key, "'" + path.string() +
                      "' is relative, and there is no data root (pass --data-root or set "
                      "TABLETOP_DATA)");
    path = env.data_root / path;
  }
  return path;
}

std::vector<std::filesystem::path> files(const Folder& folder, const harness::RunEnv& env,
                                         const Params& p) {
  const std::filesystem::path dir = resolve_path(folder.dir, "recorded.dir", env, p);
  if (!std::filesystem::is_directory(dir))
    p.fail("recorded.dir", "'" + dir.string() + "' is not a directory");
  if (!folder.file.empty()) {
    const std::filesystem::path f(folder.file);
    if (f.is_absolute() || f.has_parent_path())
      p.fail("recorded.file", "'" + folder.file + "' is not a plain file name in recorded.dir");
    if (!std::filesystem::exists(dir / folder.file))
      p.fail("recorded.file", "'" + folder.file + "' is not in " + dir.string());
    return {dir / folder.file};
  }
  const std::vector<std::filesystem::path> all = io::list_pcd_files(dir);
  std::vector<std::filesystem::path> chosen;
  if (folder.files.empty()) {
    chosen = all;
  } else {
    std::vector<bool> take(all.size(), false);
    for (const std::string& pattern : folder.files) {
      bool any = false;
      for (std::size_t i = 0; i < all.size(); ++i) {
        if (fnmatch(pattern.c_str(), all[i].filename().c_str(), 0) == 0) take[i] = any = true;
      }
      if (!any)
        p.fail("recorded.files", "'" + pattern + "' matches no .pcd file in " + dir.string());
    }
    for (std::size_t i = 0; i < all.size(); ++i)
      if (take[i]) chosen.push_back(all[i]);
  }
  std::vector<std::filesystem::path> out;
  for (std::size_t i = 0; i < chosen.size(); i += static_cast<std::size_t>(folder.every))
    out.push_back(chosen[i]);
  const auto max_scenes = static_cast<std::size_t>(folder.max_scenes);
  if (max_scenes > 0 && out.size() > max_scenes) out.resize(max_scenes);
  return out;
}

TableScene load_table_scene(const std::filesystem::path& file, double inlier_distance_m,
                            std::uint64_t seed) {
  TableScene s;
  s.cloud = io::read_pcd(file);
  segment::PlaneFitParams pf;
  pf.inlier_distance_m = inlier_distance_m;
  pf.seed = mix64(seed ^ std::hash<std::string>{}(file.filename().string()));
  s.plane = segment::fit_support_plane(s.cloud.points, s.cloud.sensor_origin, pf);
  if (!s.plane.ok) throw DataError(file.string() + ": no table plane found: " + s.plane.message);
  return s;
}

Eigen::Isometry3d table_from_camera(const segment::PlaneFit& plane, const Eigen::Vector3d& point) {
  const Eigen::Vector3d n = plane.normal.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - n.x() * n;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - n.y() * n;
  x.normalize();
  const Eigen::Vector3d y = n.cross(x);
  const Eigen::Vector3d origin = point - (n.dot(point) + plane.offset) * n;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear().row(0) = x.transpose();
  t.linear().row(1) = y.transpose();
  t.linear().row(2) = n.transpose();
  t.translation() = -(t.linear() * origin);
  return t;
}

std::vector<std::vector<std::uint8_t>> shadow_holdouts(const std::vector<double>& top_m, int cols,
                                                       int rows, double cell_m,
                                                       const Eigen::Vector3d& sensor_m,
                                                       const maps::VirtualViews& views) {
  std::vector<std::vector<std::uint8_t>> out;
  for (const Eigen::Vector3d& vp : maps::virtual_viewpoints(cols, rows, cell_m, sensor_m, views))
    out.push_back(maps::virtual_shadow(top_m, cols, rows, cell_m, vp, views.min_blocker_height_m));
  return out;
}

int mosd_object(std::uint32_t label) { return label >= 20 ? static_cast<int>(label / 10) : -1; }

std::vector<int> fold_assignment(std::size_t n, int folds, Rng& rng) {
  std::vector<std::size_t> order(n);
  for (std::size_t j = 0; j < n; ++j) order[j] = j;
  for (std::size_t j = n; j > 1; --j) std::swap(order[j - 1], order[rng.uniform_index(j)]);
  std::vector<int> fold_of(n);
  for (std::size_t j = 0; j < n; ++j) fold_of[order[j]] = static_cast<int>(j % folds);
  return fold_of;
}

}  // namespace tabletop::studies::recorded
