#include "tabletop/io/mesh_io.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "../data_root.hpp"
#include "tabletop/core/error.hpp"

namespace tabletop::io {
namespace {

namespace fs = std::filesystem;

// PLY stores float coordinates: half an ulp of a float at 1 m.
constexpr double kFloatTolerance_m = 6e-8;

fs::path data(const std::string& name) { return fs::path(TABLETOP_TEST_DATA_DIR) / name; }

fs::path data_root() { return tabletop::testing::test_data_root(); }

std::string error_of(const fs::path& p) {
  try {
    read_mesh(p);
  } catch (const DataError& e) {
    return e.what();
  }
  return "";
}

TEST(MeshIoTest, PlyRoundTrip) {
  TriangleMesh m;
  m.vertices = {{0, 0, 0}, {0.1, 0, 0}, {0, 0.2, 0}, {0, 0, 0.3}};
  m.faces = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const fs::path dir =
      fs::temp_directory_path() / ("tabletop_mesh_io_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_ply(dir / "tet.ply", m);
  const TriangleMesh r = read_mesh(dir / "tet.ply");
  ASSERT_EQ(r.vertices.size(), 4u);
  ASSERT_EQ(r.faces.size(), 4u);
  for (std::size_t f = 0; f < 4; ++f)
    for (int k = 0; k < 3; ++k)
      EXPECT_LE((r.vertices[static_cast<std::size_t>(r.faces[f][k])] -
                 m.vertices[static_cast<std::size_t>(m.faces[f][k])])
                    .norm(),
                kFloatTolerance_m);
  EXPECT_EQ(boundary_or_nonmanifold_edges(r), 0u);
  EXPECT_NEAR(signed_volume(r), signed_volume(m), 1e-8);
  fs::remove_all(dir);
}

TEST(MeshIoTest, BadFilesNameTheFileAndTheProblem) {
  EXPECT_EQ(error_of(data("no_such_mesh.obj")),
            data("no_such_mesh.obj").string() + ": no such mesh file");
  EXPECT_EQ(error_of(data("mesh_garbage.ply")),
            data("mesh_garbage.ply").string() +
                ":5: invalid PLY header: unexpected line 'this is not a ply file'");
  // Files with vertices but no face: assimp's own diagnosis, on one line after the file name.
  for (const char* name : {"mesh_no_faces.off", "mesh_points_only.obj"}) {
    const std::string e = error_of(data(name));
    EXPECT_EQ(e.rfind(data(name).string() + ": cannot read mesh: ", 0), 0u) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
}

TEST(MeshIoTest, ReadsTheYcbMeshes) {
  const fs::path mesh = data_root() / "ycb_meshes/YcbMustardBottle/mesh.obj";
  if (!fs::exists(mesh)) GTEST_SKIP() << "recorded data absent (" << mesh << "); set TABLETOP_DATA";
  const TriangleMesh m = read_mesh(mesh);
  EXPECT_GT(m.vertices.size(), 1000u);
  EXPECT_GT(m.faces.size(), 1000u);
  // A mustard bottle, in metres: between 5 cm and 30 cm along every axis.
  const Eigen::Vector3d size = bounding_box(m).sizes();
  EXPECT_GT(size.minCoeff(), 0.05);
  EXPECT_LT(size.maxCoeff(), 0.3);
}

}  // namespace
}  // namespace tabletop::io
