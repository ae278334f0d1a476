#pragma once
// A triangle mesh as plain values: the type ground-truth objects, reconstructions and mesh files
// share. Any triangle soup is allowed (it need not be closed or manifold); functions that need
// more say so.
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace tabletop {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;  // [m]
  std::vector<Eigen::Vector3i> faces;     // vertex indices; counter-clockwise seen from outside
};

/// Throws std::invalid_argument naming `who`, the face and the index for a face index outside
/// [0, vertices), or the vertex for a non-finite coordinate.
void check_mesh(const TriangleMesh& mesh, const std::string& who);

/// Area of face f [m^2].
double face_area(const TriangleMesh& mesh, std::size_t f);
/// Sum of the face areas [m^2].
double surface_area(const TriangleMesh& mesh);
/// Signed volume enclosed (divergence theorem, sum of the faces' signed tetrahedra with the
/// origin) [m^3]: positive for a closed mesh with outward (counter-clockwise) faces; meaningless
/// for an open one.
double signed_volume(const TriangleMesh& mesh);
/// Area-weighted centroid of the surface (the mean of uniform surface samples in expectation).
/// Zero-area meshes give NaN.
Eigen::Vector3d surface_centroid(const TriangleMesh& mesh);
/// Axis-aligned bounding box of the vertices (empty box for no vertices).
Eigen::AlignedBox3d bounding_box(const TriangleMesh& mesh);
/// Axis-aligned bounding box of points (empty box for none).
Eigen::AlignedBox3d bounding_box(const std::vector<Eigen::Vector3d>& points);
/// Edges used by other than exactly two faces (0 for a closed 2-manifold surface), counting each
/// undirected edge once.
std::size_t boundary_or_nonmanifold_edges(const TriangleMesh& mesh);
/// p -> R p + t for every vertex.
TriangleMesh transformed(const TriangleMesh& mesh, const Eigen::Isometry3d& pose);
/// The faces of b appended to a's (b's indices shifted).
TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b);

}  // namespace tabletop
