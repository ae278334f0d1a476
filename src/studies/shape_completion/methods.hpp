#pragma once
// The meshing methods study 5 compares, in one table: the Delaunay baseline on the seen points
// (the thesis's, search "none"), and Poisson reconstruction of the completed cloud at every
// depth of mesh.poisson_depths, without and with the plausibility as per-point confidence.
#include <functional>
#include <string>
#include <vector>

#include "shape_completion/options.hpp"
#include "tabletop/core/mesh.hpp"
#include "tabletop/core/rng.hpp"
#include "tabletop/shape/completion.hpp"

namespace tabletop::studies::shape_completion {

/// What a mesher sees: the seen points after outlier removal, and the completion (completed
/// meshers only).
struct MeshInput {
  const std::vector<Eigen::Vector3d>& original;
  const shape::Completion* completion;
  Rng& rng;
};

struct Mesher {
  std::string name;  // the `method` column: delaunay, poisson<depth>, poisson<depth>_plaus
  bool completed;    // meshes the completed cloud (once per search), else the seen points
  int depth = 0;     // Poisson's octree depth
  std::function<TriangleMesh(const MeshInput&)> mesh;
};

/// The meshers of a run, Delaunay first, then Poisson by depth and plausibility.
std::vector<Mesher> meshers(const Options& o);

/// The Poisson method's name at `depth`, with or without plausibility.
std::string poisson_name(int depth, bool plausibility);

}  // namespace tabletop::studies::shape_completion
