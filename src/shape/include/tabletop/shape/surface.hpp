#pragma once
// From a (completed) point cloud to a closed mesh (thesis ch. 6.3): statistical outlier removal,
// normals by local plane fits oriented to the camera, Poisson surface reconstruction (PCL's, with
// optional per-point confidence), and the thesis's baseline, a Delaunay triangulation of the
// table projection closed into a watertight mesh (CGAL). PCL and CGAL stay inside this module.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/mesh.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::shape {

/// PCL's StatisticalOutlierRemoval: a point is kept when its mean distance to its k nearest
/// neighbours is at most mean + std_mul * std of that distance over the cloud. Returns the kept
/// indices in order; a cloud of at most k points is kept whole. Throws std::invalid_argument for
/// k < 1, std_mul not finite, or a non-finite point.
std::vector<std::size_t> remove_outliers(const std::vector<Eigen::Vector3d>& points, int k,
                                         double std_mul);

/// Unit normals by a plane fit (PCA) over each point's k nearest neighbours (the point included),
/// flipped to face `viewpoint` (the camera centre). A point whose neighbourhood has no plane
/// (fewer than 3 points, or all collinear) gets NaN. Throws std::invalid_argument for k < 3 or a
/// non-finite point.
std::vector<Eigen::Vector3d> estimate_normals(const std::vector<Eigen::Vector3d>& points, int k,
                                              const Eigen::Vector3d& viewpoint);

struct PoissonParams {
  int depth = 7;               // octree depth (the thesis: 5 and 7)
  float samples_per_node = 1;  // PCL's default; >= 1
  float point_weight = 4;      // PCL's default (screening weight); >= 0
  float scale = 1.1f;          // reconstruction cube / bounding cube (PCL's default); >= 1
  int degree = 2;              // B-spline degree: PCL's default and the only one it supports
};

/// Fewer usable points than this (finite point, finite non-zero normal) give an empty mesh.
inline constexpr std::size_t kMinPoissonPoints = 16;

/// PCL's Poisson reconstruction (Kazhdan et al. 2006), one thread (so the output is the same on
/// every run), triangles only, manifold. `normals` are the oriented normals; with `confidence`
/// (one value in [0, 1] per point, or empty for none) each normal is scaled by it and PCL's
/// confidence mode is on, so a point's weight in the indicator function is its confidence
/// (eq. 6.16-6.18); a point of confidence 0 has no weight and is dropped. Points with a
/// non-finite or zero normal are dropped too; fewer than kMinPoissonPoints left give an empty
/// mesh (a documented result, not an error). Throws std::invalid_argument for size mismatches,
/// depth outside [1, 12], a degree other than 2, a parameter outside its range above (PCL
/// itself answers those with an empty or wrong mesh), or a confidence outside [0, 1].
TriangleMesh poisson_mesh(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<Eigen::Vector3d>& normals,
                          const std::vector<double>& confidence, const PoissonParams& params);

/// How the Delaunay baseline is closed behind the seen surface.
enum class DelaunayBack {
  kContourCap,  // each contour loop triangulated again, at its points' heights (the thesis)
  kTable,       // the seen surface extruded down to the table plane (a stronger prior)
};

struct DelaunayParams {
  DelaunayBack back = DelaunayBack::kContourCap;
  std::size_t samples = 500;  // original points drawn uniformly without replacement
  // Edges longer than edge_factor times the median edge of the triangulation (in 2D for the
  // table projection, in 3D for the lifted triangle) are spurious (they bridge gaps, the
  // concave outline, or a depth jump): their triangles are dropped.
  double edge_factor = 3.0;
};

/// The thesis's baseline: a 2D Delaunay triangulation of the table projection (x, y) of the
/// sampled points, triangles with a spurious edge removed, lifted to the points' heights (the
/// front), closed behind by `back`: kContourCap triangulates each loop of the front's contour
/// (the outline and any hole's rim) again as a back side through the contour points; kTable
/// extrudes the front down to the table (its copy on z = 0 facing down, vertical walls along
/// the contour). Either way every directed edge is matched by its reverse (closed and
/// consistently oriented; where the outline touches itself at a vertex the mesh is pinched
/// there, not 2-manifold). Fewer than 3 samples, or samples whose projection is collinear, give
/// an empty mesh (documented, not an error). Throws std::invalid_argument for a non-finite point
/// or edge_factor not > 0.
TriangleMesh delaunay_mesh(const std::vector<Eigen::Vector3d>& points, const DelaunayParams& params,
                           Rng& rng);

}  // namespace tabletop::shape
