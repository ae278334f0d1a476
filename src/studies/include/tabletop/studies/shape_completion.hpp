#pragma once
// Study 5 (thesis ch. 6, sec. 7.3.1): completing an unknown object's hidden side by a planar
// symmetry, meshing the completed cloud by Poisson reconstruction, and measuring the mesh's
// deviation from the true surface and its centroid error, against a Delaunay baseline.
#include <memory>

#include "tabletop/studies/study.hpp"

namespace tabletop::studies {

std::unique_ptr<Study> make_shape_completion_study();

}  // namespace tabletop::studies
