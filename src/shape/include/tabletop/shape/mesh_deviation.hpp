#pragma once
// Mesh deviation as MeshDev measures it (Roy, Foufou & Truchetet 2004): sample the ground-truth
// surface uniformly (area-weighted), take every sample's exact Euclidean distance to the
// reconstructed triangles (CGAL AABB tree), and summarise the distances per mesh.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/mesh.hpp"
#include "tabletop/core/rng.hpp"

namespace tabletop::shape {

/// n points uniform over the surface: a face with probability area / total area, then a uniform
/// point in it (barycentric (1 - sqrt(u), sqrt(u) (1 - v), sqrt(u) v)). Throws
/// std::invalid_argument for a mesh failing check_mesh or with zero total area (and n > 0).
std::vector<Eigen::Vector3d> sample_surface(const TriangleMesh& mesh, std::size_t n, Rng& rng);

/// Exact distance of every point to the nearest point of the mesh's triangles [m]. Throws
/// std::invalid_argument for a mesh failing check_mesh or without faces; degenerate (zero-area)
/// faces are skipped, and a mesh of only such faces also throws.
std::vector<double> distances_to_mesh(const std::vector<Eigen::Vector3d>& points,
                                      const TriangleMesh& mesh);

/// Order statistics of distances; quartiles and median by linear interpolation between order
/// statistics (numpy's default, "type 7"). NaN for an empty sample.
struct DeviationStats {
  std::size_t samples = 0;
  double min = 0, q1 = 0, median = 0, q3 = 0, max = 0, mean = 0;
};
DeviationStats summarize_distances(std::vector<double> distances);

struct MeshDeviation {
  std::string status = "ok";  // ok | empty_reconstruction (no usable face: no statistics)
  DeviationStats stats;
};

/// Distances from `samples` uniform samples of the truth's surface to the reconstruction.
/// Throws std::invalid_argument for a truth without area; an empty reconstruction is a status.
MeshDeviation mesh_deviation(const TriangleMesh& truth, const TriangleMesh& reconstruction,
                             std::size_t samples, Rng& rng);

}  // namespace tabletop::shape
