#pragma once
// Reading triangle meshes from OBJ, PLY, STL, OFF (and whatever else assimp reads) and writing
// them as PLY for inspection in MeshLab. The mesh is returned as a plain TriangleMesh.
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "tabletop/core/mesh.hpp"

namespace tabletop::io {

/// Every triangle of every mesh in the file, node transforms applied, polygons triangulated,
/// identical vertices joined; points and lines are dropped. Units as stored (the YCB meshes are in
/// metres). Throws DataError naming the file for a missing or unreadable file, a parse error
/// (assimp's message), or a file with no triangles.
TriangleMesh read_mesh(const std::filesystem::path& path);

/// Binary little-endian PLY (float x y z, int vertex indices), written atomically (temporary
/// name, then rename). Throws IoError naming the file when it cannot be written, and
/// std::invalid_argument for a mesh failing check_mesh.
void write_ply(const std::filesystem::path& path, const TriangleMesh& mesh);
/// The bytes write_ply writes (for a run directory's artifacts).
std::string ply_bytes(const TriangleMesh& mesh);

/// A PLY file as stored: the vertices, their normals (empty unless the vertex element has nx, ny
/// and nz) and the faces (empty for a point cloud; polygons fanned into triangles).
struct PlyContent {
  std::vector<Eigen::Vector3d> vertices, normals;
  std::vector<Eigen::Vector3i> faces;
};

/// Reads a PLY file exactly (ASCII or binary of either byte order, any scalar types; vertices
/// in double precision, none joined or dropped, unlike read_mesh). Throws DataError naming the
/// file for a missing file, everything read_mesh's PLY check refuses (header, truncated body,
/// a face index outside the vertices), and a non-finite coordinate or normal.
PlyContent read_ply(const std::filesystem::path& path);
/// Binary little-endian PLY with double x y z (and nx ny nz when there are normals) and, when
/// there are faces, int vertex indices: read_ply gives back the same doubles; Open3D, plyfile
/// and MeshLab read it. Throws std::invalid_argument for normals of another count or a face
/// index outside the vertices.
std::string exact_ply_bytes(const PlyContent& content);

}  // namespace tabletop::io
