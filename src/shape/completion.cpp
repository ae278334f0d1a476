#include "tabletop/shape/completion.hpp"

#include "tabletop/shape/surface.hpp"

namespace tabletop::shape {

Eigen::Vector3d mirror_normal(const Eigen::Vector3d& n, const SymmetryPlane& plane) {
  const Eigen::Vector3d m(plane.normal.x(), plane.normal.y(), 0.0);
  return n - 2 * n.dot(m) * m;
}

Completion complete_by_symmetry(const std::vector<Eigen::Vector3d>& cloud, const ViewGeometry& view,
                                const Eigen::Vector3d& viewpoint, const CompletionParams& params) {
  Completion c;
  const std::vector<std::size_t> kept =
      remove_outliers(cloud, params.outlier_k, params.outlier_std);
  c.outliers_removed = cloud.size() - kept.size();
  for (const auto i : kept) c.original.push_back(cloud[i]);
  c.search = search_symmetry(c.original, view, params.symmetry);
  c.status = c.search.status;
  if (c.status != "ok") return c;
  const std::vector<Eigen::Vector3d> normals =
      estimate_normals(c.original, params.normal_k, viewpoint);
  const SymmetryPlane& plane = c.search.hypotheses[c.search.best].plane;
  const std::size_t n = c.original.size();
  c.points = c.original;
  c.points.insert(c.points.end(), c.search.mirrored.begin(), c.search.mirrored.end());
  c.normals = normals;
  for (const auto& v : normals) c.normals.push_back(mirror_normal(v, plane));
  c.plausibility.assign(n, params.symmetry.plaus_max);
  c.plausibility.insert(c.plausibility.end(), c.search.plausibility.begin(),
                        c.search.plausibility.end());
  return c;
}

}  // namespace tabletop::shape
