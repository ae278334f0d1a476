#pragma once
// Reading triangle meshes from OBJ, PLY, STL, OFF (and whatever else assimp reads) and writing
// them as PLY for inspection in MeshLab. The mesh is returned as a plain TriangleMesh.
#include <filesystem>
#include <string>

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

}  // namespace tabletop::io
