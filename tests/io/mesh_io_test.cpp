#include "tabletop/io/mesh_io.hpp"

#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../data_root.hpp"
#include "tabletop/core/error.hpp"
#include "tabletop/io/npy.hpp"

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

// Bodies that crashed assimp or were misread: checked first, one-line errors naming the file.
TEST(MeshIoTest, MalformedPlyBodiesAreErrorsNotCrashes) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tabletop_ply_bodies";
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  };
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";
  EXPECT_EQ(read_mesh(write("ok.ply", head + verts + "3 0 1 2\n")).faces.size(), 1u);
  const fs::path negative = write("negative.ply", head + verts + "3 -6 1 2\n");
  EXPECT_EQ(error_of(negative),
            negative.string() + ": invalid PLY body: face 0 has vertex index -6, outside 0..2");
  const fs::path big = write("big.ply", head + verts + "3 0 1 999\n");
  EXPECT_EQ(error_of(big),
            big.string() + ": invalid PLY body: face 0 has vertex index 999, outside 0..2");
  // More vertices declared than the file holds: the face line would be read as a vertex.
  std::string five = head;
  five.replace(five.find("vertex 3"), 8, "vertex 5");
  const fs::path more = write("more.ply", five + verts + "3 0 1 2\n");
  EXPECT_EQ(error_of(more),
            more.string() + ": invalid PLY body: line 13: more values than vertex has");
  // A binary body cut short.
  std::string bin = head;
  bin.replace(bin.find("ascii"), 5, "binary_little_endian");
  std::string body;
  for (float f : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f})
    body.append(reinterpret_cast<const char*>(&f), 4);
  body.push_back(3);
  for (std::int32_t k : {0, 1, 2}) body.append(reinterpret_cast<const char*>(&k), 4);
  EXPECT_EQ(read_mesh(write("bin.ply", bin + body)).faces.size(), 1u);
  // A binary PLY without y (assimp aborted in its triangulation; found by tests/fuzz).
  std::string no_y = bin;
  no_y.erase(no_y.find("property float y\n"), 17);
  const fs::path xz = write("xz.ply", no_y + body.substr(4));
  EXPECT_EQ(error_of(xz),
            xz.string() + ": invalid PLY header: the vertex element has no scalar property y");
  std::string no_list = head;
  no_list.replace(no_list.find("property list uchar int vertex_indices"), 38, "property int flags");
  const fs::path flags = write("flags.ply", no_list + verts + "7\n");
  EXPECT_EQ(error_of(flags), flags.string() +
                                 ": invalid PLY header: the face element has no list property "
                                 "vertex_indices");
  const fs::path cut = write("cut.ply", bin + body.substr(0, body.size() - 5));
  EXPECT_EQ(error_of(cut),
            cut.string() + ": invalid PLY body: the file ends in face record 0 of 1 (truncated)");
  fs::remove_all(dir);
}

// read_ply keeps what the file holds, to the bit: exact_ply_bytes' doubles come back unchanged,
// normals included, and no vertex is joined or dropped (read_mesh joins identical ones).
TEST(ReadPly, ExactBytesRoundTripBitForBit) {
  PlyContent c;
  c.vertices = {{0.1, 1.0 / 3, -2e-9},
                {std::nextafter(1.0, 2.0), 5, 7},
                {0.1, 1.0 / 3, -2e-9},
                {-1e300, 4.9e-324, 0}};
  c.normals = {{0, 0, 1}, {1 / std::sqrt(2.0), -1 / std::sqrt(2.0), 0}, {0, 1, 0}, {1, 0, 0}};
  c.faces = {{0, 1, 2}, {3, 2, 1}};
  const fs::path dir = fs::path(::testing::TempDir()) / "tabletop_read_ply";
  fs::create_directories(dir);
  std::ofstream(dir / "exact.ply", std::ios::binary) << exact_ply_bytes(c);
  const PlyContent r = read_ply(dir / "exact.ply");
  ASSERT_EQ(r.vertices.size(), 4u);
  for (std::size_t v = 0; v < 4; ++v)
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(std::memcmp(&r.vertices[v][k], &c.vertices[v][k], 8), 0) << v << " " << k;
      EXPECT_EQ(std::memcmp(&r.normals[v][k], &c.normals[v][k], 8), 0) << v << " " << k;
    }
  EXPECT_EQ(r.faces, c.faces);
  // A point cloud: no face element, no faces.
  PlyContent cloud{c.vertices, {}, {}};
  const std::string bytes = exact_ply_bytes(cloud);
  EXPECT_EQ(bytes.find("element face"), std::string::npos);
  EXPECT_EQ(bytes.find("nx"), std::string::npos);
  std::ofstream(dir / "cloud.ply", std::ios::binary) << bytes;
  const PlyContent rc = read_ply(dir / "cloud.ply");
  EXPECT_EQ(rc.vertices, c.vertices);
  EXPECT_TRUE(rc.normals.empty());
  EXPECT_TRUE(rc.faces.empty());
  EXPECT_THROW(exact_ply_bytes(PlyContent{c.vertices, {{0, 0, 1}}, {}}), std::invalid_argument);
  EXPECT_THROW(exact_ply_bytes(PlyContent{c.vertices, {}, {{0, 1, 4}}}), std::invalid_argument);
  fs::remove_all(dir);
}

// Other writers' files: ASCII with polygons (fanned into triangles) and extra properties and
// elements, big-endian float; and the refusals beyond read_mesh's PLY check.
TEST(ReadPly, ReadsOtherWritersFilesAndRefusesNonFiniteValues) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tabletop_read_ply_other";
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  };
  const PlyContent quad =
      read_ply(write("quad.ply",
                     "ply\nformat ascii 1.0\ncomment another writer\nelement vertex 4\n"
                     "property float z\nproperty float y\nproperty uchar red\nproperty float x\n"
                     "element face 1\nproperty uchar flags\nproperty list uchar int vertex_index\n"
                     "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
                     "3 2 255 1\n0 0 0 1e-1\n0 1 0 0\n0 1 0 1\n7 4 0 1 2 3\n0 1\n"));
  ASSERT_EQ(quad.vertices.size(), 4u);
  EXPECT_EQ(quad.vertices[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(quad.vertices[1], Eigen::Vector3d(0.1, 0, 0));  // ASCII: the value as written
  EXPECT_EQ(quad.faces, (std::vector<Eigen::Vector3i>{{0, 1, 2}, {0, 2, 3}}));
  std::string big =
      "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  for (float f : {1.5f, -2.0f, 0.25f}) {
    unsigned char b[4];
    std::memcpy(b, &f, 4);
    for (int k = 3; k >= 0; --k) big.push_back(static_cast<char>(b[k]));
  }
  EXPECT_EQ(read_ply(write("big.ply", big)).vertices[0], Eigen::Vector3d(1.5, -2, 0.25));
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
      "property double z\nproperty double nx\nproperty double ny\nproperty double nz\n"
      "end_header\n";
  auto error = [&](const fs::path& p) {
    try {
      read_ply(p);
    } catch (const DataError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const fs::path inf = write("inf.ply", head + "0 0 0 0 0 1\n0 inf 0 0 0 1\n");
  EXPECT_EQ(error(inf), inf.string() + ": vertex 1 has a non-finite coordinate");
  const fs::path nan_normal = write("nan_normal.ply", head + "0 0 0 0 0 1\n0 0 0 nan 0 1\n");
  EXPECT_EQ(error(nan_normal), nan_normal.string() + ": vertex 1 has a non-finite normal");
  const fs::path word = write("word.ply", head + "0 0 0 0 0 1\n0 1.2.3 0 0 0 1\n");
  EXPECT_EQ(error(word), word.string() + ": invalid PLY body: line 12: '1.2.3' is not a number");
  EXPECT_EQ(error(dir / "absent.ply"), (dir / "absent.ply").string() + ": no such PLY file");
  fs::remove_all(dir);
}

TEST(Npy, HeaderIsNumpysVersionOneAlignedTo64Bytes) {
  const std::string f = npy_bytes(std::vector<float>{1.5f, -2.f, 0.f, 3.25f, 7.f, 8.f}, 2, 3);
  ASSERT_GE(f.size(), 10u);
  EXPECT_EQ(f.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header =
      static_cast<unsigned char>(f[8]) + 256u * static_cast<unsigned char>(f[9]);
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_EQ(f[10 + header - 1], '\n');
  const std::string dict = f.substr(10, header);
  EXPECT_EQ(dict.substr(0, dict.find('}') + 1),
            "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }");
  ASSERT_EQ(f.size(), 10 + header + 6 * 4);
  float v[6];
  std::memcpy(v, f.data() + 10 + header, sizeof v);
  EXPECT_EQ(v[0], 1.5f);
  EXPECT_EQ(v[3], 3.25f);
  EXPECT_EQ(v[5], 8.f);
  const std::string m = npy_bytes(std::vector<std::uint8_t>{0, 1, 1, 0}, 1, 4);
  EXPECT_NE(m.find("'descr': '|u1'"), std::string::npos);
  EXPECT_NE(m.find("'shape': (1, 4)"), std::string::npos);
  EXPECT_EQ(m.substr(m.size() - 4), std::string("\x00\x01\x01\x00", 4));
  EXPECT_THROW(npy_bytes(std::vector<float>{1.f}, 2, 3), std::invalid_argument);
}

// Faces of more than 1024 corners are refused before assimp's O(n^2) triangulation (a
// 100,000-corner OBJ face kept it busy for over a minute); up to the bound they load.
TEST(MeshIoTest, HugeFacesAreRefusedAtOnce) {
  const fs::path dir = fs::path(::testing::TempDir()) / "tabletop_huge_faces";
  fs::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name, std::ios::binary) << text;
    return dir / name;
  };
  // A regular n-gon in the plane z = 0 as OBJ (1-based corners) and OFF (0-based).
  auto polygon = [](int n, bool obj) {
    std::ostringstream v, f;
    f << (obj ? "f" : std::to_string(n));
    for (int k = 0; k < n; ++k) {
      v << (obj ? "v " : "") << std::cos(2 * M_PI * k / n) << " " << std::sin(2 * M_PI * k / n)
        << " 0\n";
      f << " " << (obj ? k + 1 : k);
    }
    return obj ? v.str() + f.str() + "\n"
               : "OFF\n" + std::to_string(n) + " 1 0\n" + v.str() + f.str() + "\n";
  };
  const fs::path huge_obj = write("huge.obj", polygon(100000, true));
  EXPECT_EQ(error_of(huge_obj),
            huge_obj.string() + ": line 100001: a face of 100000 corners (at most 1024)");
  const fs::path huge_off = write("huge.off", polygon(2000, false));
  EXPECT_EQ(error_of(huge_off),
            huge_off.string() + ": line 2003: a face of 2000 corners (at most 1024)");
  // assimp's OFF reader drops a face of more than 9 corners, and takes a blank or comment line
  // in the body for a vertex or a face (a face lost without a word): both refused.
  const fs::path decagon = write("decagon.off", polygon(10, false));
  EXPECT_EQ(error_of(decagon), decagon.string() +
                                   ": line 13: a face of 10 corners (at most 9 in OFF: assimp "
                                   "drops larger faces; use OBJ or PLY)");
  const fs::path comment = write("comment.off",
                                 "OFF\n# before the body: skipped\n4 2 0\n\n0 0 0\n1 0 0\n0 1 0\n"
                                 "1 1 0\n# lost\n3 0 1 2\n3 1 3 2\n");
  EXPECT_EQ(error_of(comment), comment.string() +
                                   ": line 9: a blank or comment line among the OFF vertices "
                                   "and faces (assimp reads it as one)");
  EXPECT_EQ(read_mesh(write("ok.obj", polygon(1024, true))).faces.size(), 1022u);
  EXPECT_EQ(read_mesh(write("ok.off", polygon(9, false))).faces.size(), 7u);
  const fs::path nan_vertex = write("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  EXPECT_EQ(error_of(nan_vertex),
            nan_vertex.string() + ": line 3: 'nan' is not a finite coordinate");
  const fs::path short_vertex = write("short.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(error_of(short_vertex), short_vertex.string() + ": line 2: a vertex needs x, y and z");
  const fs::path two = write("two.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n");
  EXPECT_EQ(error_of(two), two.string() + ": line 4: a face of 2 corners (at least 3)");
  const fs::path edge_off = write("edge.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  EXPECT_EQ(error_of(edge_off), edge_off.string() + ": line 6: a face of 2 corners (at least 3)");
  const fs::path counts = write("counts.off", "OFF\n4 111111111111111111112 0\n0 0 0\n");
  EXPECT_EQ(error_of(counts),
            counts.string() + ": line 2: OFF count '111111111111111111112' is not a count");
  // assimp's grammar: counts glued to OFF, after the C/N/4/n prefixes, or with no OFF at all are
  // counts it allocates, and are checked as such (the first made it ask for 11.7 GB; tests/fuzz).
  const fs::path glued = write("glued.off", "OFF4 1111111111111111111\nOFF\n4 2 ");
  EXPECT_EQ(error_of(glued),
            glued.string() + ": line 1: OFF count '1111111111111111111' is not a count");
  const fs::path coff = write("coff.off", "COFF\n3 4000000000 0\n0 0 0 1 1 1 1\n");
  EXPECT_EQ(error_of(coff), coff.string() +
                                ": the OFF header declares 3 vertices and 4000000000 faces; "
                                "the file holds 1 and 0");
  const fs::path bare = write("bare.off", "# no keyword\n3000000000 1 0\n0 0 0\n");
  EXPECT_EQ(error_of(bare), bare.string() +
                                ": the OFF header declares 3000000000 vertices and 1 faces; "
                                "the file holds 1 and 0");
  const fs::path utf16 = write("utf16.off", std::string("\xFF\xFEO\0F\0F\0\n\0", 10));
  EXPECT_EQ(
      error_of(utf16),
      utf16.string() + ": a UTF-16 or UTF-32 byte-order mark; OFF files are read as ASCII text");
  const std::string triangle = "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_EQ(read_mesh(write("glued_ok.off", "OFF" + triangle)).faces.size(), 1u);
  EXPECT_EQ(read_mesh(write("bom.off", "\xEF\xBB\xBFOFF\n" + triangle)).faces.size(), 1u);
  EXPECT_EQ(read_mesh(write("bare_ok.off", triangle)).faces.size(), 1u);
  EXPECT_EQ(
      read_mesh(write("crlf.off", "OFF\r\n3 1 0\r\n\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n"))
          .faces.size(),
      1u);
  const fs::path fewer = write("fewer.off", "OFF\n3 5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(error_of(fewer), fewer.string() +
                                 ": the OFF header declares 3 vertices and 5 faces; "
                                 "the file holds 3 and 1");
  const fs::path huge_ply =
      write("huge.ply",
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float "
            "y\nproperty float z\nelement face 1\nproperty list int int "
            "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n5000 0 1 2\n");
  EXPECT_EQ(error_of(huge_ply), huge_ply.string() +
                                    ": invalid PLY body: line 13: a face of 5000 corners (at "
                                    "most 1024)");
  fs::remove_all(dir);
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
