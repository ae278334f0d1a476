#pragma once
// Ray casting into one triangle mesh standing on the table (the partial views of the
// shape-completion study): a RayCaster for render_depth.
#include <memory>

#include "tabletop/core/mesh.hpp"
#include "tabletop/synth/scene3d.hpp"

namespace tabletop::synth {

/// Object id of the mesh in the RayHits and depth images of a MeshRayCaster.
inline constexpr int kMeshObjectId = 0;

class MeshRayCaster {
 public:
  /// `object` in the table frame [m] (any triangle soup; degenerate faces are ignored). With
  /// `with_table`, the table is the plane z = 0 over [-table_half_size_m, table_half_size_m]^2,
  /// seen from either side, as in cast_ray. Throws std::invalid_argument for a mesh failing
  /// check_mesh or without a non-degenerate face, or table_half_size_m not finite and > 0.
  MeshRayCaster(const TriangleMesh& object, bool with_table, double table_half_size_m = 1.0);
  // Copies share the (immutable) tree, so a RayCaster can hold one by value.

  /// The nearest hit at t in [0, max_range_m]: the first triangle the ray meets (from either
  /// side; the normal is the face's, flipped to face the ray) or the table. On a tie the mesh
  /// wins. Errors as cast_ray.
  RayHit operator()(const Ray& ray, double max_range_m) const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

}  // namespace tabletop::synth
