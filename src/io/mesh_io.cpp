#include "tabletop/io/mesh_io.hpp"

#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include "tabletop/core/error.hpp"
#include "tabletop/core/inputs.hpp"
#include "tabletop/core/run_dir.hpp"

namespace tabletop::io {

namespace {

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// assimp's PLY parser can loop forever on a malformed header (seen with Debian's assimp 5.2), so
// a PLY header is checked here first: "ply", one format line, then only comment, obj_info,
// element <name> <count> and property lines up to end_header, within the first 64 KiB.
void check_ply_header(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path.string() + ": cannot open mesh file");
  std::string line;
  int number = 0;
  std::size_t bytes = 0;
  bool format = false;
  const auto fail = [&](const std::string& why) {
    throw DataError(path.string() + ":" + std::to_string(number) + ": invalid PLY header: " + why);
  };
  while (std::getline(in, line)) {
    ++number;
    bytes += line.size() + 1;
    if (bytes > 65536) fail("no end_header in the first 64 KiB");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (number == 1) {
      if (line != "ply") fail("the first line is not 'ply'");
      continue;
    }
    if (word == "end_header") {
      if (!format) fail("no format line before end_header");
      return;
    }
    if (word == "format") {
      std::string kind, version;
      words >> kind >> version;
      if (kind != "ascii" && kind != "binary_little_endian" && kind != "binary_big_endian")
        fail("unknown format '" + kind + "'");
      format = true;
    } else if (word == "element") {
      std::string name;
      long long count = -1;
      if (!(words >> name >> count) || count < 0) fail("malformed element line '" + line + "'");
    } else if (word == "property") {
      std::string type, name;
      if (!(words >> type >> name)) fail("malformed property line '" + line + "'");
    } else if (word != "comment" && word != "obj_info") {
      fail("unexpected line '" + line.substr(0, 40) + "'");
    }
  }
  fail("no end_header");
}

}  // namespace

TriangleMesh read_mesh(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw DataError(path.string() + ": no such mesh file");
  note_input(path);
  if (lower_extension(path) == ".ply") check_ply_header(path);
  Assimp::Importer importer;
  // Points and lines are removed so that only triangles remain after triangulation.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene =
      importer.ReadFile(path.string(), aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (!scene) {
    std::string why = importer.GetErrorString();
    while (!why.empty() && (why.back() == '\n' || why.back() == '\r')) why.pop_back();
    for (char& c : why)
      if (c == '\n' || c == '\r') c = ' ';
    throw DataError(path.string() + ": cannot read mesh: " + why);
  }
  TriangleMesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* in = scene->mMeshes[m];
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned v = 0; v < in->mNumVertices; ++v)
      mesh.vertices.emplace_back(in->mVertices[v].x, in->mVertices[v].y, in->mVertices[v].z);
    for (unsigned f = 0; f < in->mNumFaces; ++f) {
      const aiFace& face = in->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.faces.emplace_back(base + static_cast<int>(face.mIndices[0]),
                              base + static_cast<int>(face.mIndices[1]),
                              base + static_cast<int>(face.mIndices[2]));
    }
  }
  if (mesh.faces.empty())
    throw DataError(path.string() + ": mesh has no triangles (" +
                    std::to_string(mesh.vertices.size()) + " vertices)");
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!mesh.vertices[v].allFinite())
      throw DataError(path.string() + ": vertex " + std::to_string(v) +
                      " has a non-finite coordinate");
  return mesh;
}

std::string ply_bytes(const TriangleMesh& mesh) {
  check_mesh(mesh, "ply_bytes");
  std::string out = "ply\nformat binary_little_endian 1.0\ncomment written by tabletop\n";
  out += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "element face " + std::to_string(mesh.faces.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  const auto put = [&](const auto& value) {
    char bytes[sizeof value];
    std::memcpy(bytes, &value, sizeof value);  // x86-64 and aarch64 are little-endian
    out.append(bytes, sizeof value);
  };
  for (const Eigen::Vector3d& v : mesh.vertices)
    for (int k = 0; k < 3; ++k) put(static_cast<float>(v[k]));
  for (const Eigen::Vector3i& f : mesh.faces) {
    put(std::uint8_t{3});
    for (int k = 0; k < 3; ++k) put(static_cast<std::int32_t>(f[k]));
  }
  return out;
}

void write_ply(const std::filesystem::path& path, const TriangleMesh& mesh) {
  check_mesh(mesh, "write_ply");
  write_file_atomic(path, ply_bytes(mesh));
}

}  // namespace tabletop::io
