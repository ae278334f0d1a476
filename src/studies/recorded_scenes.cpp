#include "recorded_scenes.hpp"

#include <functional>
#include <string>

#include "tabletop/core/error.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::studies {

std::filesystem::path recorded_dir(const Params& p, const RunEnv& env) {
  std::filesystem::path dir = p.get_string("recorded.dir");
  if (dir.is_relative()) {
    if (env.data_root.empty())
      p.fail("recorded.dir", "'" + dir.string() +
                                 "' is relative, and there is no data root (pass --data-root or "
                                 "set TABLETOP_DATA)");
    dir = env.data_root / dir;
  }
  return dir;
}

std::vector<std::filesystem::path> recorded_files(const Params& p, const RunEnv& env) {
  const std::filesystem::path dir = recorded_dir(p, env);
  if (!std::filesystem::is_directory(dir))
    p.fail("recorded.dir", "'" + dir.string() + "' is not a directory");
  if (p.has("recorded.file") && !p.get_string("recorded.file").empty()) {
    const std::string only = p.get_string("recorded.file");
    if (!std::filesystem::exists(dir / only))
      p.fail("recorded.file", "'" + only + "' is not in " + dir.string());
    return {dir / only};
  }
  auto files = io::list_pcd_files(dir);
  const auto max_scenes = static_cast<std::size_t>(p.get_int("recorded.max_scenes"));
  if (max_scenes > 0 && files.size() > max_scenes) files.resize(max_scenes);
  return files;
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

}  // namespace tabletop::studies
